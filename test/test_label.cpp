// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of label_shape.h: synthetic shapes with known labels, each under random
// rotation, translation, scaling, 1 % noise and irregular sampling; the 2-D tags
// and the trend rules on their own; stability across the levels of one model;
// input validation.
#include <CGAL/Spherical_wavelet/label_shape.h>
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Vector = K::Vector_3;
using SW::Section_shape;
using SW::Trend;

namespace {

// ---------------------------------------------------------------- generators

/// A solid around the local z axis, z in [0, H]: cross-section of "radius" r(z)
/// (an ellipse of semi-axes r, q·r, or a rectangle of half-widths r, q·r), closed
/// by flat caps where r > 0.
struct Solid {
  std::function<double(double)> r;
  double H = 1;
  double q = 1;
  bool rect = false;
  double max_r = 1;

  bool inside(double x, double y, double z) const {
    if (z < 0 || z > H) return false;
    const double rr = r(z);
    if (rect) return std::abs(x) <= rr && std::abs(y) <= q * rr;
    return (x * x) / (rr * rr) + (y * y) / (q * q * rr * rr) <= 1;
  }
  double perimeter(double rr) const {
    if (rect) return 4 * rr * (1 + q);
    const double a = rr, b = q * rr, h = (a - b) * (a - b) / ((a + b) * (a + b)); // Ramanujan
    return CGAL_PI * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
  }
  double diagonal() const { return std::sqrt(H * H + 4 * max_r * max_r * (1 + q * q)); }
};

/// Smooth profile through knots (u in [0,1], radius): smoothstep between knots.
std::function<double(double)> smooth_profile(std::vector<std::pair<double, double>> knots, double H) {
  return [knots, H](double z) {
    const double u = std::clamp(z / H, 0.0, 1.0);
    for (std::size_t i = 0; i + 1 < knots.size(); ++i)
      if (u <= knots[i + 1].first) {
        const double s = (u - knots[i].first) / (knots[i + 1].first - knots[i].first);
        return knots[i].second + (knots[i + 1].second - knots[i].second) * s * s * (3 - 2 * s);
      }
    return knots.back().second;
  };
}

Solid cylinder() { return {[](double) { return 1.0; }, 4, 1, false, 1}; }
Solid cone() { return {[](double z) { return 1 - z / 3.5; }, 3.5, 1, false, 1}; } // apex at z = H
Solid sphere() { return {[](double z) { return std::sqrt(std::max(0.0, 1 - (z - 1) * (z - 1))); }, 2, 1, false, 1}; }
Solid ellipsoid() {
  return {[](double z) { return std::sqrt(std::max(0.0, 1 - (z - 2) * (z - 2) / 4)); }, 4, 0.6, false, 1};
}
// Waist half the ends: a deeper waist is seen from the center only at grazing
// angles, and a dome fitted from there samples its flanks too thinly (DESIGN §8).
Solid hourglass() {
  return {[](double z) { return 0.5 + 0.5 * (z - 2) * (z - 2) / 4; }, 4, 1, false, 1};
}
Solid vase() { return {smooth_profile({{0, 0.55}, {0.3, 1.0}, {0.78, 0.4}, {1, 0.55}}, 3), 3, 1, false, 1}; }
// The paper's amphora: a short foot, then the body narrows over about 2/3 of the axis.
Solid amphora() { return {smooth_profile({{0, 0.3}, {0.15, 1.0}, {0.85, 0.28}, {1, 0.36}}, 4), 4, 1, false, 1}; }
Solid box() { return {[](double) { return 1.0; }, 4, 0.75, true, 1}; }

/// Random similarity: rotation (uniform quaternion), scale in [0.05, 20] (log-uniform),
/// translation in [-50, 50]^3.
struct Pose {
  double R[3][3];
  double s;
  double T[3];
  explicit Pose(std::mt19937& g) {
    std::normal_distribution<double> N01;
    double a = N01(g), b = N01(g), c = N01(g), d = N01(g);
    const double n = std::sqrt(a * a + b * b + c * c + d * d);
    a /= n, b /= n, c /= n, d /= n;
    const double M[3][3] = {{a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
                            {2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)},
                            {2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R[i][j] = M[i][j];
    s = std::exp(std::uniform_real_distribution<double>(std::log(0.05), std::log(20))(g));
    for (double& t : T) t = std::uniform_real_distribution<double>(-50, 50)(g);
  }
  Point apply(double x, double y, double z) const {
    return Point(s * (R[0][0] * x + R[0][1] * y + R[0][2] * z) + T[0],
                 s * (R[1][0] * x + R[1][1] * y + R[1][2] * z) + T[1],
                 s * (R[2][0] * x + R[2][1] * y + R[2][2] * z) + T[2]);
  }
  /// The image of the local axis +z.
  Vector axis() const { return Vector(R[0][2], R[1][2], R[2][2]); }
};

/// n surface points of `S` (caps included), with density varying 1:3 along a
/// random direction (irregular sampling), Gaussian noise of 1 % of the bounding-box
/// diagonal, then posed.
std::vector<Point> sample(const Solid& S, std::size_t n, const Pose& pose, std::mt19937& g) {
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> N01;
  // area-weighted choice among lateral bands and the two caps
  const int M = 400;
  std::vector<double> cdf;
  double total = 0;
  for (int i = 0; i < M; ++i) {
    const double z0 = S.H * i / M, z1 = S.H * (i + 1) / M, r0 = S.r(z0), r1 = S.r(z1);
    total += S.perimeter((r0 + r1) / 2) * std::hypot(z1 - z0, r1 - r0);
    cdf.push_back(total);
  }
  const auto cap_area = [&](double rr) { return S.rect ? 4 * S.q * rr * rr : CGAL_PI * S.q * rr * rr; };
  const double cap0 = cap_area(S.r(0)), cap1 = cap_area(S.r(S.H));
  total += cap0, cdf.push_back(total);
  total += cap1, cdf.push_back(total);
  // irregular sampling: acceptance 1/3..1 along a random direction
  const double gd[3] = {N01(g), N01(g), N01(g)};
  const double gn = std::sqrt(gd[0] * gd[0] + gd[1] * gd[1] + gd[2] * gd[2]);
  const double phase = 2 * CGAL_PI * U(g), freq = 2 * CGAL_PI / S.diagonal() * 1.3;
  const double sigma = 0.01 * S.diagonal();

  std::vector<Point> out;
  while (out.size() < n) {
    const double pick = U(g) * total;
    const std::size_t band = std::size_t(std::lower_bound(cdf.begin(), cdf.end(), pick) - cdf.begin());
    double x, y, z;
    if (band < std::size_t(M)) { // lateral surface
      z = S.H * (band + U(g)) / M;
      const double rr = S.r(z);
      if (S.rect) {
        double t = U(g) * 4 * (1 + S.q) * rr; // walk along the rectangle's boundary
        const double w = 2 * rr, h = 2 * S.q * rr;
        if (t < w) x = -rr + t, y = -S.q * rr;
        else if ((t -= w) < h) x = rr, y = -S.q * rr + t;
        else if ((t -= h) < w) x = rr - t, y = S.q * rr;
        else x = -rr, y = S.q * rr - (t - w);
      } else {
        const double a = 2 * CGAL_PI * U(g);
        x = rr * std::cos(a), y = S.q * rr * std::sin(a);
      }
    } else { // a cap: uniform in the cross-section
      z = band == std::size_t(M) ? 0 : S.H;
      const double rr = S.r(z);
      if (S.rect) x = rr * (2 * U(g) - 1), y = S.q * rr * (2 * U(g) - 1);
      else {
        const double a = 2 * CGAL_PI * U(g), rad = rr * std::sqrt(U(g));
        x = rad * std::cos(a), y = S.q * rad * std::sin(a);
      }
    }
    const double proj = (x * gd[0] + y * gd[1] + z * gd[2]) / gn;
    if (U(g) > 1.0 / 3 + 2.0 / 3 * (0.5 + 0.5 * std::sin(freq * proj + phase))) continue;
    out.push_back(pose.apply(x + sigma * N01(g), y + sigma * N01(g), z + sigma * N01(g)));
  }
  return out;
}

std::string describe(const SW::Shape_label& r) {
  std::ostringstream s;
  s << "label " << SW::to_string(r.label) << " " << r.coverage << " shape " << SW::to_string(r.shape) << "\n";
  for (std::size_t l = 0; l < r.levels.size(); ++l) {
    s << " level " << l << ":";
    for (const auto& run : r.levels[l])
      s << " [" << run.first_slice << "-" << run.last_slice << " " << SW::to_string(run.trend) << " "
        << SW::to_string(run.shape) << "]";
    s << "\n";
  }
  s << " slices:";
  for (const auto& sl : r.slices)
    s << " " << SW::to_string(sl.shape)[0] << int(100 * sl.radius / r.slices[r.slices.size() / 2].radius + 0.5)
      << "/" << int(100 * sl.fit_error + 0.5) << "#" << sl.number_of_points;
  return s.str();
}

struct Expectation {
  const char* name;
  Solid (*make)();
  Trend trend;           // read from local z = 0 to z = H
  Section_shape shape;
  double min_coverage, max_coverage;
};

void check_shape(const Expectation& e, unsigned trials, unsigned seed) {
  std::mt19937 g(seed);
  for (unsigned k = 0; k < trials; ++k) {
    const Pose pose(g);
    const std::size_t n = 3000 + std::size_t(g() % 9000);
    const std::vector<Point> pts = sample(e.make(), n, pose, g);
    const SW::Shape_label r = SW::label_shape(pts, SWP::reference_direction(pose.axis()));
    SCOPED_TRACE(std::string(e.name) + " trial " + std::to_string(k) + " n=" + std::to_string(n) + "\n" +
                 describe(r));
    EXPECT_EQ(r.label, e.trend);
    EXPECT_EQ(r.shape, e.shape);
    EXPECT_GE(r.coverage, e.min_coverage);
    EXPECT_LE(r.coverage, e.max_coverage);
    if (e.shape == Section_shape::polygon) { // a box: mostly 4 corners (noise may cut one)
      std::vector<int> sides(8, 0);
      for (const auto& s : r.slices)
        if (s.shape == Section_shape::polygon) ++sides[std::size_t(s.sides)];
      EXPECT_EQ(std::max_element(sides.begin(), sides.end()) - sides.begin(), 4);
    }
    // the MEA is the local axis (a sphere has none)
    if (e.make == &sphere) continue;
    const Vector a = pose.axis();
    EXPECT_GT(r.axis[0] * a.x() + r.axis[1] * a.y() + r.axis[2] * a.z(), 0.98);
  }
}

} // namespace

// ---------------------------------------------------------------- whole shapes

TEST(LabelShape, Cylinder) {
  check_shape({"cylinder", cylinder, Trend::constant, Section_shape::circle, 0.9, 1}, 4, 11);
}
TEST(LabelShape, ConeTowardsApexIsDecreasing) {
  check_shape({"cone", cone, Trend::decreasing, Section_shape::circle, 0.8, 1}, 4, 12);
}
TEST(LabelShape, Sphere) {
  check_shape({"sphere", sphere, Trend::convex, Section_shape::circle, 0.85, 1}, 4, 13);
}
TEST(LabelShape, Ellipsoid) {
  check_shape({"ellipsoid", ellipsoid, Trend::convex, Section_shape::ellipse, 0.85, 1}, 4, 14);
}
TEST(LabelShape, Hourglass) {
  check_shape({"hourglass", hourglass, Trend::concave, Section_shape::circle, 0.9, 1}, 4, 15);
}
TEST(LabelShape, Vase) {
  check_shape({"vase", vase, Trend::convex, Section_shape::circle, 0.5, 0.9}, 4, 16);
}
TEST(LabelShape, AmphoraDecreasesOverTwoThirds) {
  check_shape({"amphora", amphora, Trend::decreasing, Section_shape::circle, 0.5, 0.9}, 4, 17);
}
TEST(LabelShape, BoxIsPolygonLike) {
  check_shape({"box", box, Trend::constant, Section_shape::polygon, 0.9, 1}, 4, 18);
}

TEST(LabelShape, ConeOrientationConvention) {
  std::mt19937 g(21);
  int default_checked = 0;
  for (int k = 0; k < 6; ++k) {
    const Pose pose(g);
    const std::vector<Point> pts = sample(cone(), 6000, pose, g);
    // read from the base to the apex: decreasing; from the apex: increasing
    EXPECT_EQ(SW::label_shape(pts, SWP::reference_direction(pose.axis())).label, Trend::decreasing);
    const SW::Shape_label up = SW::label_shape(pts, SWP::reference_direction(-pose.axis()));
    EXPECT_EQ(up.label, Trend::increasing);
    EXPECT_LT(up.axis[0] * pose.axis().x() + up.axis[1] * pose.axis().y() + up.axis[2] * pose.axis().z(), -0.98);
    // default: the axis points to +z, so the label says whether the apex is up
    if (std::abs(pose.axis().z()) < 0.2) continue;
    ++default_checked;
    const SW::Shape_label r = SW::label_shape(pts);
    EXPECT_GT(r.axis[2], 0);
    EXPECT_EQ(r.label, pose.axis().z() > 0 ? Trend::decreasing : Trend::increasing);
  }
  EXPECT_GE(default_checked, 3);
}

TEST(LabelShape, InvariantToSimilarity) {
  // The same local samples under two poses differing by translation and scale only.
  std::mt19937 g(22);
  Pose a(g);
  Pose b = a;
  b.s = a.s * 1000;
  b.T[0] += 1e4;
  std::mt19937 ga(5), gb(5);
  const SW::Shape_label ra = SW::label_shape(sample(vase(), 5000, a, ga), SWP::reference_direction(a.axis()));
  const SW::Shape_label rb = SW::label_shape(sample(vase(), 5000, b, gb), SWP::reference_direction(b.axis()));
  ASSERT_EQ(ra.runs().size(), rb.runs().size());
  for (std::size_t i = 0; i < ra.runs().size(); ++i) {
    EXPECT_EQ(ra.runs()[i].first_slice, rb.runs()[i].first_slice);
    EXPECT_EQ(ra.runs()[i].trend, rb.runs()[i].trend);
  }
  EXPECT_NEAR(rb.slice_thickness / ra.slice_thickness, 1000, 1e-6);
}

TEST(LabelShape, GenericKernelAndPointMap) {
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  std::mt19937 g(23);
  const Pose pose(g);
  const std::vector<Point> pts = sample(hourglass(), 4000, pose, g);
  std::vector<std::pair<EK::Point_3, int>> tagged;
  for (const Point& p : pts) tagged.push_back({EK::Point_3(p.x(), p.y(), p.z()), 0});
  const SW::Shape_label a = SW::label_shape(pts, SWP::reference_direction(pose.axis()));
  const EK::Vector_3 ref(pose.axis().x(), pose.axis().y(), pose.axis().z());
  const SW::Shape_label b = SW::label_shape(
      tagged, SWP::reference_direction(ref).point_map(CGAL::First_of_pair_property_map<std::pair<EK::Point_3, int>>()));
  EXPECT_EQ(b.label, Trend::concave);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.runs().size(), b.runs().size());
  EXPECT_DOUBLE_EQ(a.coverage, b.coverage);
}

// ---------------------------------------------------------------- levels of a model

namespace {
/// The nodes of level J of a dome fitted exactly to `S`: the surface point along
/// each facet direction from the middle of the axis (the shapes are star-shaped
/// from there), posed, with 1 % noise.
std::vector<Point> dome_nodes(const Solid& S, int J, const Pose& pose, std::mt19937& g) {
  SW::Icosahedral_hierarchy h(J);
  std::normal_distribution<double> N01;
  const double sigma = 0.01 * S.diagonal(), step = S.diagonal() / 400;
  std::vector<Point> nodes;
  for (std::size_t k = 0; k < SW::number_of_facets(J); ++k) {
    const auto u = h.facet_direction(J, k);
    const auto at = [&](double s) { return S.inside(s * u[0], s * u[1], S.H / 2 + s * u[2]); };
    double lo = 0;
    while (at(lo + step)) lo += step;
    double hi = lo + step;
    for (int it = 0; it < 40; ++it) (at((lo + hi) / 2) ? lo : hi) = (lo + hi) / 2;
    nodes.push_back(pose.apply(lo * u[0] + sigma * N01(g), lo * u[1] + sigma * N01(g),
                               S.H / 2 + lo * u[2] + sigma * N01(g)));
  }
  return nodes;
}
} // namespace

TEST(LabelShape, StableAcrossModelLevels) {
  const Expectation cases[] = {{"cylinder", cylinder, Trend::constant, Section_shape::circle, 0, 1},
                               {"cone", cone, Trend::decreasing, Section_shape::circle, 0, 1},
                               {"ellipsoid", ellipsoid, Trend::convex, Section_shape::ellipse, 0, 1},
                               {"hourglass", hourglass, Trend::concave, Section_shape::circle, 0, 1},
                               {"amphora", amphora, Trend::decreasing, Section_shape::circle, 0, 1},
                               {"box", box, Trend::constant, Section_shape::polygon, 0, 1}};
  std::mt19937 g(24);
  for (const Expectation& e : cases) {
    const Pose pose(g);
    const auto model = SW::make_multiresolution_model(dome_nodes(e.make(), 5, pose, g), "uniform");
    // the default level
    EXPECT_EQ(SW::label_shape(model, SWP::reference_direction(pose.axis())).number_of_points,
              SW::number_of_facets(SW::default_label_level));
    for (int j = 3; j <= 5; ++j) {
      const SW::Shape_label r = SW::label_shape(model, SWP::level(j).reference_direction(pose.axis()));
      SCOPED_TRACE(std::string(e.name) + " level " + std::to_string(j) + "\n" + describe(r));
      EXPECT_EQ(r.label, e.trend);
      EXPECT_EQ(r.shape, e.shape);
    }
  }
}

// ---------------------------------------------------------------- 2-D tags

namespace {
using P2 = SW::internal::Point_2d;
SW::Slice_label tag(const std::vector<P2>& pts) {
  P2 c;
  return SW::internal::classify_section(pts, 10, c);
}
/// n points along a closed polyline (corners in order), with noise.
std::vector<P2> outline(const std::vector<P2>& corners, std::size_t n, double noise, std::mt19937& g) {
  std::vector<double> len{0};
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const P2 &a = corners[i], &b = corners[(i + 1) % corners.size()];
    len.push_back(len.back() + std::hypot(b[0] - a[0], b[1] - a[1]));
  }
  std::uniform_real_distribution<double> U(0, len.back());
  std::normal_distribution<double> N(0, noise);
  std::vector<P2> out;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = U(g);
    std::size_t i = std::size_t(std::upper_bound(len.begin(), len.end(), t) - len.begin()) - 1;
    i = std::min(i, corners.size() - 1);
    const P2 &a = corners[i], &b = corners[(i + 1) % corners.size()];
    const double s = (t - len[i]) / (len[i + 1] - len[i]);
    out.push_back({a[0] + s * (b[0] - a[0]) + N(g), a[1] + s * (b[1] - a[1]) + N(g)});
  }
  return out;
}
std::vector<P2> regular(int sides, double r, double a, double b = 1, double rot = 0.3) {
  std::vector<P2> c;
  for (int k = 0; k < sides; ++k) {
    const double t = 2 * CGAL_PI * k / sides;
    const double x = r * a * std::cos(t), y = r * b * std::sin(t);
    c.push_back({x * std::cos(rot) - y * std::sin(rot) + 7, x * std::sin(rot) + y * std::cos(rot) - 3});
  }
  return c;
}
} // namespace

TEST(LabelSection, CircleRingAndFilledDiskHaveTheSameSize) {
  std::mt19937 g(31);
  const SW::Slice_label ring = tag(outline(regular(256, 2, 1), 300, 0.02, g));
  EXPECT_EQ(ring.shape, Section_shape::circle);
  EXPECT_NEAR(ring.radius, 2, 0.06);
  EXPECT_GT(ring.axis_ratio, 0.95);
  std::vector<P2> disk;
  std::uniform_real_distribution<double> U(0, 1);
  for (int k = 0; k < 600; ++k) {
    const double t = 2 * CGAL_PI * U(g), r = 2 * std::sqrt(U(g));
    disk.push_back({r * std::cos(t), r * std::sin(t)});
  }
  const SW::Slice_label filled = tag(disk);
  EXPECT_EQ(filled.shape, Section_shape::circle);
  EXPECT_NEAR(filled.radius, ring.radius, 0.08);
}

TEST(LabelSection, EllipseWithItsRatio) {
  std::mt19937 g(32);
  for (double ratio : {0.3, 0.5, 0.75}) {
    const SW::Slice_label s = tag(outline(regular(256, 1.5, 1, ratio), 300, 0.01, g));
    EXPECT_EQ(s.shape, Section_shape::ellipse) << ratio;
    EXPECT_NEAR(s.axis_ratio, ratio, 0.03);
  }
}

TEST(LabelSection, PolygonsWithTheirSides) {
  std::mt19937 g(33);
  EXPECT_EQ(tag(outline(regular(3, 1, 1), 200, 0.01, g)).sides, 3);
  EXPECT_EQ(tag(outline(regular(4, 1, 1), 200, 0.01, g)).sides, 4);
  EXPECT_EQ(tag(outline(regular(5, 1, 1), 300, 0.005, g)).sides, 5);
  const SW::Slice_label rect = tag(outline({{0, 0}, {6, 0}, {6, 1}, {0, 1}}, 300, 0.01, g)); // 6:1, any aspect
  EXPECT_EQ(rect.shape, Section_shape::polygon);
  EXPECT_EQ(rect.sides, 4);
  // a regular hexagon is within the ellipse tolerance of its circle (doc/labelling.md)
  EXPECT_EQ(tag(outline(regular(6, 1, 1), 300, 0.005, g)).shape, Section_shape::circle);
}

TEST(LabelSection, ConcaveOutlineIsIrregular) {
  std::mt19937 g(34);
  // a plus sign: its hull bridges four deep bays
  const std::vector<P2> plus{{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2},
                             {2, 3}, {1, 3}, {1, 2}, {0, 2}, {0, 1}, {1, 1}};
  EXPECT_EQ(tag(outline(plus, 400, 0.01, g)).shape, Section_shape::irregular);
}

TEST(LabelSection, TooFewOrCollinearPointsAreSparse) {
  std::mt19937 g(35);
  EXPECT_EQ(tag(outline(regular(64, 1, 1), 9, 0.0, g)).shape, Section_shape::sparse);
  std::vector<P2> line;
  for (int k = 0; k < 50; ++k) line.push_back({double(k), 2.0 * k});
  EXPECT_EQ(tag(line).shape, Section_shape::sparse);
}

// ---------------------------------------------------------------- runs

namespace {
std::vector<Trend> trends(const std::vector<double>& size, std::size_t level = 0) {
  std::vector<std::size_t> slice(size.size());
  for (std::size_t i = 0; i < slice.size(); ++i) slice[i] = i;
  const auto levels = SW::internal::describe_profile(slice, size, size.size(), 0.25);
  std::vector<Trend> out;
  for (const auto& r : levels[std::min(level, levels.size() - 1)]) out.push_back(r.trend);
  return out;
}
std::vector<double> profile(std::size_t n, const std::function<double(double)>& f, double noise, unsigned seed) {
  std::mt19937 g(seed);
  std::normal_distribution<double> N(0, noise);
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back(f((i + 0.5) / n) + N(g));
  return v;
}
using V = std::vector<Trend>;
} // namespace

TEST(LabelRuns, NoiseDoesNotFlicker) {
  // 2 % noise and alternating 3 % spikes around a constant
  auto p = profile(60, [](double) { return 1.0; }, 0.02, 41);
  for (std::size_t i = 0; i < p.size(); i += 2) p[i] += 0.03;
  EXPECT_EQ(trends(p), V{Trend::constant});
  EXPECT_EQ(trends(profile(60, [](double u) { return 1 - 0.9 * u; }, 0.02, 42)), V{Trend::decreasing});
}

TEST(LabelRuns, HysteresisKeepsAWeakeningTrend) {
  // slope 1.2 then 0.15: under the 0.25 that starts a trend, above the 0.125 that ends it
  const auto f = [](double u) { return u < 0.5 ? 0.2 + 1.2 * u : 0.8 + 0.15 * (u - 0.5); };
  EXPECT_EQ(trends(profile(80, f, 0.0, 0)), V{Trend::increasing});
  // the same weak slope alone is constant
  EXPECT_EQ(trends(profile(80, [](double u) { return 0.8 + 0.15 * u; }, 0.0, 0)), V{Trend::constant});
}

TEST(LabelRuns, PlateauRampPlateau) {
  const auto f = [](double u) { return u < 0.4 ? 0.5 : u < 0.6 ? 0.5 + 2.5 * (u - 0.4) : 1.0; };
  EXPECT_EQ(trends(profile(50, f, 0.01, 43)), (V{Trend::constant, Trend::increasing, Trend::constant}));
}

TEST(LabelRuns, BalancedPairsMergeUnbalancedDoNot) {
  const auto bump = [](double peak) {
    return [peak](double u) { return u < peak ? 0.2 + 0.8 * u / peak : 1 - 0.8 * (u - peak) / (1 - peak); };
  };
  EXPECT_EQ(trends(profile(60, bump(0.5), 0.01, 44), 9), V{Trend::convex});
  // a short foot: the decrease alone describes the shape (the paper's amphora)
  EXPECT_EQ(trends(profile(60, bump(0.12), 0.01, 45), 9), (V{Trend::increasing, Trend::decreasing}));
  const auto valley = [](double u) { return 0.3 + 1.4 * std::abs(u - 0.5); };
  EXPECT_EQ(trends(profile(60, valley, 0.01, 46), 9), V{Trend::concave});
}

TEST(LabelRuns, ShortBlipIsAbsorbed) {
  auto p = profile(60, [](double u) { return 1 - 0.8 * u; }, 0.005, 47);
  p[30] += 0.3; // one bad slice in a ramp
  EXPECT_EQ(trends(p), V{Trend::decreasing});
}

// ---------------------------------------------------------------- validation

TEST(LabelShape, RejectsBadInput) {
  std::mt19937 g(51);
  const Pose pose(g);
  const std::vector<Point> good = sample(cylinder(), 2000, pose, g);
  EXPECT_THROW(SW::label_shape(std::vector<Point>()), SW::Invalid_input);
  std::vector<Point> bad = good;
  bad[7] = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_THROW(SW::label_shape(bad), SW::Invalid_input);
  bad[7] = Point(std::numeric_limits<double>::infinity(), 0, 0);
  EXPECT_THROW(SW::label_shape(bad), SW::Invalid_input);
  EXPECT_THROW(SW::label_shape(std::vector<Point>(good.begin(), good.begin() + 59)), SW::Invalid_input);
  EXPECT_THROW(SW::label_shape(std::vector<Point>(500, Point(1, 2, 3))), SW::Invalid_input);
  std::vector<Point> line, plane;
  for (int k = 0; k < 500; ++k) line.push_back(Point(k, 2 * k, 3 * k)), plane.push_back(Point(k % 23, k / 23, 0));
  EXPECT_THROW(SW::label_shape(line), SW::Invalid_input);
  EXPECT_THROW(SW::label_shape(plane), SW::Invalid_input);
  EXPECT_THROW(SW::label_shape(good, SWP::number_of_slices(2)), SW::Invalid_input);
  // about 4 points per slice: fewer than 3 slices reach 40
  EXPECT_THROW(SW::label_shape(good, SWP::number_of_slices(400).min_points_per_slice(40)), SW::Invalid_input);
  EXPECT_THROW(SW::label_shape(good, SWP::trend_tolerance(0.0)), SW::Invalid_input);
  EXPECT_THROW(SW::label_shape(good, SWP::min_points_per_slice(2)), SW::Invalid_input);
  EXPECT_THROW(SW::label_shape(good, SWP::min_points_per_slice(-1)), SW::Invalid_input);
  EXPECT_THROW(SW::label_shape(good, SWP::number_of_slices(-5)), SW::Invalid_input);
  EXPECT_THROW(SW::label_shape(good, SWP::reference_direction(Vector(0, std::nan(""), 1))), SW::Invalid_input);
  const auto model = SW::make_multiresolution_model(dome_nodes(cylinder(), 3, pose, g), "uniform");
  EXPECT_THROW(SW::label_shape(model, SWP::level(4)), SW::Invalid_input);
  EXPECT_NO_THROW(SW::label_shape(good));
  try {
    SW::label_shape(std::vector<Point>(good.begin(), good.begin() + 59));
  } catch (const SW::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()), "label_shape: 59 points, at least 60 needed (6 x min_points_per_slice)");
  }
}

TEST(LabelShape, ExplicitSliceCountAndSparseSlicesAreMarked) {
  std::mt19937 g(52);
  const Pose pose(g);
  const SW::Shape_label r = SW::label_shape(sample(cone(), 3000, pose, g), SWP::number_of_slices(20));
  ASSERT_EQ(r.slices.size(), 20u);
  std::size_t covered = 0;
  for (const auto& run : r.runs()) covered += run.length();
  EXPECT_LE(covered, 20u);
  for (const auto& s : r.slices) {
    if (s.number_of_points < 10) {
      EXPECT_EQ(s.shape, Section_shape::sparse);
    }
  }
  // runs tile the slices between the first and the last non-sparse one
  for (std::size_t i = 1; i < r.runs().size(); ++i) EXPECT_EQ(r.runs()[i].first_slice, r.runs()[i - 1].last_slice + 1);
}

TEST(LabelShape, SliceOfPutsEveryPointInTheSliceThatCountedIt) {
  // Shape_label::slice_of reproduces the cut: counting the points by it gives every
  // slice's number_of_points, the points beyond the sliced extent included.
  std::mt19937 g(53);
  const Pose pose(g);
  const std::vector<Point> pts = sample(cone(), 3000, pose, g);
  const SW::Shape_label r = SW::label_shape(pts, SWP::number_of_slices(25));
  std::vector<std::size_t> count(r.slices.size(), 0);
  for (const Point& p : pts) {
    const std::size_t s = r.slice_of({p.x(), p.y(), p.z()});
    ASSERT_LT(s, r.slices.size());
    ++count[s];
  }
  for (std::size_t k = 0; k < r.slices.size(); ++k) EXPECT_EQ(count[k], r.slices[k].number_of_points) << k;
  // far beyond either end: the end slices
  const std::array<double, 3> a = r.axis, o = r.axis_point;
  EXPECT_EQ(r.slice_of({o[0] - 1e3 * a[0], o[1] - 1e3 * a[1], o[2] - 1e3 * a[2]}), 0u);
  EXPECT_EQ(r.slice_of({o[0] + 1e3 * a[0], o[1] + 1e3 * a[1], o[2] + 1e3 * a[2]}), r.slices.size() - 1);
  // positions no slice index can hold, and no position at all: the end slices, no overflow
  const double big = 1e300, nan = std::nan("");
  EXPECT_EQ(r.slice_of({o[0] + big * a[0], o[1] + big * a[1], o[2] + big * a[2]}), r.slices.size() - 1);
  EXPECT_EQ(r.slice_of({o[0] - big * a[0], o[1] - big * a[1], o[2] - big * a[2]}), 0u);
  EXPECT_EQ(r.slice_of({nan, 0, 0}), 0u);
  EXPECT_THROW(SW::Shape_label().slice_of({0, 0, 0}), SW::Invalid_input);
}
