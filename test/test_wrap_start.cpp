// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of wrap_start.h and internal/spherical_parameterization.h: the map onto
// the sphere on meshes with known shape, and fits started from the wrap on
// shapes whose gaps a dome shrunk from a sphere closes over.
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/fit_report.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/Spherical_wavelet/wrap_start.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include "cgal_data.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace SY = CGAL::Spherical_wavelet::synthetic;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

// The level-j surface of the hierarchy with every vertex moved by `warp`: a
// closed genus-0 mesh of known shape.
template <class Warp>
SW::internal::Closed_mesh warped_sphere(int j, const Warp& warp) {
  SW::Icosahedral_hierarchy h(j);
  std::vector<std::array<double, 3>> dirs;
  for (std::size_t k = 0; k < SW::number_of_facets(j); ++k) dirs.push_back(h.facet_direction(j, k));
  Mesh m;
  SW::surface_from_facet_values(h, j, dirs, m);
  SW::internal::Closed_mesh c;
  for (auto v : m.vertices()) {
    const Point& p = m.point(v);
    const double l = std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z());
    c.points.push_back(warp(std::array<double, 3>{p.x() / l, p.y() / l, p.z() / l}));
  }
  for (auto f : m.faces()) {
    std::array<std::size_t, 3> t{};
    std::size_t i = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) t[i++] = std::size_t(v);
    c.faces.push_back(t);
  }
  return c;
}

// share of the mesh's area whose share of the sphere is below a quarter of it
double squeezed_area(const SW::internal::Closed_mesh& m, const std::vector<std::array<double, 3>>& S) {
  double t = 0, s = 0;
  std::vector<double> a(m.faces.size()), b(m.faces.size());
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& F = m.faces[f];
    t += a[f] = SW::internal::triangle_area(m.points[F[0]], m.points[F[1]], m.points[F[2]]);
    s += b[f] = SW::internal::triangle_area(S[F[0]], S[F[1]], S[F[2]]);
  }
  double squeezed = 0;
  for (std::size_t f = 0; f < a.size(); ++f)
    if (b[f] / s < 0.25 * a[f] / t) squeezed += a[f];
  return squeezed / t;
}

std::size_t folded_faces(const SW::internal::Closed_mesh& m, const std::vector<std::array<double, 3>>& S) {
  std::size_t n = 0;
  for (const auto& F : m.faces) n += !(SW::internal::det(S[F[0]], S[F[1]], S[F[2]]) > 0);
  return n;
}

std::size_t self_intersections_at(const SW::Icosahedral_hierarchy& h, const SW::Multiresolution_model<K>& model, int j) {
  Mesh m;
  SW::surface_from_facet_values(h, j, model.level_points(j), m);
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(m, std::back_inserter(pairs));
  return pairs.size();
}

struct Fit_result {
  std::size_t self_intersections = 0; // all levels
  double far = 0;                     // share of the finest surface far from every point
  double max_reach = 0;               // truth → finest surface nodes' surface, / bounding radius
  double p99_reach = 0;               // its 99th percentile
};

template <class Shape>
Fit_result fit(const Shape* shape, const std::vector<Point>& pts, int level, bool from_wrap, double release = -1) {
  SW::Fitted_dome<K> dome;
  if (from_wrap) {
    const auto start = SW::compute_wrap_start(pts, level);
    EXPECT_EQ(start.nodes.size(), SW::number_of_facets(level));
    const auto np = SWP::level(level).coarse_level(level).initial_nodes(start.nodes);
    dome = release < 0 ? SW::fit_geodesic_dome(pts, np) : SW::fit_geodesic_dome(pts, np.tangential_release(release));
  } else
    dome = SW::fit_geodesic_dome(pts, SWP::level(level));
  const auto model = SW::make_multiresolution_model(dome, "spherical");
  SW::Icosahedral_hierarchy h(level);
  Fit_result r;
  for (int j = 0; j <= level; ++j) r.self_intersections += self_intersections_at(h, model, j);
  r.far = SW::compute_surface_to_cloud_distance(model, pts).far_area_fraction;
  if (shape) {
    Mesh m;
    SW::surface_from_facet_values(h, level, model.level_points(level), m);
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
    Tree tree(faces(m).first, faces(m).second, m);
    std::vector<double> d;
    for (const auto& p : shape->sample(20000, 99).points)
      d.push_back(std::sqrt(tree.squared_distance(p)) / shape->bounding_radius());
    std::sort(d.begin(), d.end());
    r.max_reach = d.back();
    r.p99_reach = d[d.size() * 99 / 100];
  }
  std::printf("%s start, L%d: far area %.4f, truth -> surface max %.3f R, p99 %.4f R, self-intersections (all "
              "levels) %zu\n",
              from_wrap ? "wrap" : "sphere", level, r.far, r.max_reach, r.p99_reach, r.self_intersections);
  return r;
}

// The vertices of one of CGAL's meshes as bench_fit_suite's `uneven` variant keeps them.
std::vector<Point> unevenly_sampled(const std::vector<Point>& all) {
  std::vector<Point> kept;
  for (std::size_t i : uneven_subset(all)) kept.push_back(all[i]);
  return kept;
}

// five fingers, 6 long, along ±x, ±y and +z, on a subdivided icosahedron of `depth`:
// caps of 2.5 % of the vertices each that hold most of the area
SW::internal::Closed_mesh five_fingers(int depth) {
  return warped_sphere(depth, [](std::array<double, 3> p) {
    for (int i = 0; i < 3; ++i)
      if (std::abs(p[std::size_t(i)]) > 0.95 && (i < 2 || p[2] > 0)) p[std::size_t(i)] *= 1 + 100 * (std::abs(p[std::size_t(i)]) - 0.95);
    return p;
  });
}

// the mesh's faces' shares of its area
std::vector<double> area_shares(const SW::internal::Closed_mesh& m) {
  std::vector<double> t(m.faces.size());
  double total = 0;
  for (std::size_t f = 0; f < t.size(); ++f)
    total += t[f] = SW::internal::triangle_area(m.points[m.faces[f][0]], m.points[m.faces[f][1]], m.points[m.faces[f][2]]);
  for (auto& x : t) x /= total;
  return t;
}
} // namespace

// Bounds: about twice (or, for shares near 0, a little above) the values the
// tests printed when written.
TEST(SphericalParameterization, FoldFreeAndAreaSpreadOnACigarAndALimb) {
  // a 1:6 cigar, and a sphere with a long thin limb: Tutte squeezes both ends
  const auto cigar = warped_sphere(4, [](std::array<double, 3> p) { return std::array<double, 3>{6 * p[0], p[1], p[2]}; });
  // five fingers (one finger a Möbius transform alone would grow)
  const auto limb = five_fingers(4);
  for (const auto* m : {&cigar, &limb}) {
    const auto S = SW::internal::parameterize_on_sphere(*m);
    ASSERT_EQ(S.size(), m->points.size());
    for (const auto& s : S) EXPECT_NEAR(std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]), 1.0, 1e-12);
    EXPECT_EQ(folded_faces(*m, S), 0u);
    // the descent stops on its plateau, before its 600 sweeps
    EXPECT_EQ(S, SW::internal::parameterize_on_sphere(*m, 2000));
    const double squeezed = squeezed_area(*m, S), tutte = squeezed_area(*m, SW::internal::parameterize_on_sphere(*m, 0));
    std::printf("area below a quarter of its share of the sphere: %.4f (Tutte alone: %.4f)\n", squeezed, tutte);
    EXPECT_LT(squeezed, 0.02);
    if (m == &limb) {
      EXPECT_GT(tutte, 0.1);
    }
    // resampled points lie on the mesh: on the cigar, on the ellipsoid x²/36 + y² + z² ≈ 1
    SW::Icosahedral_hierarchy h(3);
    const auto R = SW::internal::resample_on_hierarchy(*m, S, h, 3);
    ASSERT_EQ(R.size(), SW::number_of_facets(3));
    if (m == &cigar) {
      for (const auto& p : R) EXPECT_NEAR(p[0] * p[0] / 36 + p[1] * p[1] + p[2] * p[2], 1.0, 0.05);
    }
  }
}

TEST(SphericalParameterization, AreaFlowLowersTheDistortionWithoutFolds) {
  const auto m = five_fingers(4);
  const auto t = area_shares(m);
  // from the map the descent leaves after 50 sweeps, without flows
  auto S = SW::internal::parameterize_on_sphere(m, 50, 0);
  std::vector<double> q;
  const double start = SW::internal::area_distortion(m.faces, t, S, q);
  double E = start;
  SW::internal::Area_flow flow(m.faces, m.points.size());
  int taken = 0;
  for (int i = 0; i < 10; ++i) {
    const double before = E;
    const auto S0 = S;
    if (!flow.step(t, S, q, E)) {
      EXPECT_EQ(S, S0); // a refused move leaves the map as it was
      EXPECT_EQ(E, before);
      continue;
    }
    ++taken;
    EXPECT_LT(E, before);
    EXPECT_EQ(folded_faces(m, S), 0u);
    std::vector<double> check;
    EXPECT_NEAR(E, SW::internal::area_distortion(m.faces, t, S, check), 1e-9 * E); // E and q kept current
    EXPECT_EQ(q, check);
  }
  // the flow's moves alone soon stop lowering E (the descent's sweeps between
  // them remove the small-scale distortion a move leaves)
  std::printf("area flow: E %.4f -> %.4f in %d moves of 10\n", start, E, taken);
  EXPECT_GE(taken, 1);
  EXPECT_LT(E, start);
  // with flows, the whole map ends with less distortion than the descent alone
  std::vector<double> q1, q2;
  const double with = SW::internal::area_distortion(m.faces, t, SW::internal::parameterize_on_sphere(m), q1);
  const double without = SW::internal::area_distortion(m.faces, t, SW::internal::parameterize_on_sphere(m, 600, 0), q2);
  std::printf("five fingers: E %.4f with flows, %.4f without\n", with, without);
  EXPECT_LT(with, without);
}

TEST(SphericalParameterization, RefusesOpenNonManifoldAndHigherGenusMeshes) {
  auto m = warped_sphere(2, [](std::array<double, 3> p) { return p; });
  auto open = m;
  open.faces.pop_back();
  EXPECT_THROW(SW::internal::parameterize_on_sphere(open), SW::Invalid_input);
  auto twice = m;
  twice.faces.push_back(m.faces[0]);
  EXPECT_THROW(SW::internal::parameterize_on_sphere(twice), SW::Invalid_input);
  // two spheres: closed, but χ = 4
  auto two = m;
  const std::size_t n = m.points.size();
  for (const auto& p : m.points) two.points.push_back({p[0] + 3, p[1], p[2]});
  for (const auto& f : m.faces) two.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
  EXPECT_THROW(SW::internal::parameterize_on_sphere(two), SW::Invalid_input);
  EXPECT_EQ(SW::internal::mesh_components(m).first_vertex.size(), 1u);
  EXPECT_EQ(SW::internal::mesh_components(two).first_vertex.size(), 2u);
}

// The U's two arms: a dome shrunk from a sphere spans the gap between them.
TEST(WrapStart, UShapeIsReachedWithoutAWebAndEmbedded) {
  const auto u = SY::Capsule_union<K>::u_shape();
  const auto cloud = u.sample(20000, 5);
  for (int level = 3; level <= 4; ++level) {
    const Fit_result sphere = fit(&u, cloud.points, level, false);
    const Fit_result wrap = fit(&u, cloud.points, level, true);
    EXPECT_EQ(wrap.self_intersections, 0u) << "level " << level;
    EXPECT_LT(wrap.far, 0.5 * sphere.far + 1e-3) << "level " << level;
    EXPECT_LT(wrap.max_reach, level == 3 ? 0.2 : 0.06) << "level " << level;
  }
}

// The tangential release (fit_geodesic_dome's `tangential_release`): from the wrap
// start the nodes reach the ends of the L's limbs and of the long neck closer than
// with the plain tangential smoothing, and every level stays embedded.
TEST(FitFromWrap, TheTangentialReleaseReachesTheLimbsEnds) {
  for (const auto& shape : {SY::Capsule_union<K>::l_shape(), SY::Capsule_union<K>::long_neck()}) {
    const auto cloud = shape.sample(20000, 5);
    const Fit_result plain = fit(&shape, cloud.points, 4, true, 0.0);
    const Fit_result released = fit(&shape, cloud.points, 4, true);
    EXPECT_EQ(released.self_intersections, 0u);
    EXPECT_LT(released.p99_reach, plain.p99_reach);
    EXPECT_LE(released.max_reach, plain.max_reach);
  }
}

TEST(FitFromWrap, RefusesATangentialReleaseBelowZeroOrNotFinite) {
  const auto cloud = SY::Sphere<K>(1.0).sample(500, 3);
  for (const double bad : {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(SW::fit_geodesic_dome(cloud.points, SWP::level(2).tangential_release(bad)), SW::Invalid_input);
    EXPECT_THROW(SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::level(2).tangential_release(bad)),
                 SW::Invalid_input);
  }
}

TEST(WrapStart, NoisyNeckIsEmbedded) {
  const auto neck = SY::Capsule_union<K>::long_neck();
  auto cloud = neck.sample(20000, 6);
  SY::add_gaussian_noise(cloud, 0.005, 7);
  const Fit_result r = fit(&neck, cloud.points, 4, true);
  EXPECT_EQ(r.self_intersections, 0u);
  EXPECT_LT(r.max_reach, 0.18);
}

TEST(WrapStart, RefusesBadInput) {
  const auto cloud = SY::Sphere<K>(1.0).sample(500, 3);
  EXPECT_THROW(SW::compute_wrap_start(cloud.points, -1), SW::Invalid_input);
  EXPECT_THROW(SW::compute_wrap_start(cloud.points, SW::maximum_supported_level + 1), SW::Invalid_input);
  EXPECT_THROW(SW::compute_wrap_start(std::vector<Point>{}, 2), SW::Invalid_input);
  std::vector<Point> flat;
  for (int i = 0; i < 50; ++i) flat.emplace_back(i % 7, i / 7, 0);
  EXPECT_THROW(SW::compute_wrap_start(flat, 2), SW::Invalid_input);
  // a start of the wrong level, or with a non-finite node
  const auto start = SW::compute_wrap_start(cloud.points, 2);
  EXPECT_EQ(start.level, 2);
  EXPECT_GE(start.attempts, 1);
  EXPECT_THROW(SW::fit_geodesic_dome(cloud.points, SWP::level(3).coarse_level(3).initial_nodes(start.nodes)),
               SW::Invalid_input);
  auto bad = start.nodes;
  bad[5] = Point(std::nan(""), 0, 0);
  EXPECT_THROW(SW::fit_geodesic_dome(cloud.points, SWP::level(2).coarse_level(2).initial_nodes(bad)), SW::Invalid_input);
  const auto dome = SW::fit_geodesic_dome(cloud.points, SWP::level(2).coarse_level(2).initial_nodes(start.nodes));
  for (const auto& p : dome.nodes) EXPECT_NEAR(std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()), 1.0, 0.05);
}

// The wrap start with its fallback: the U from the wrap, embedded on every level
// (the report says so); a torus whose hole no wrap closes from the sphere, said.
TEST(FitFromWrap, StartsFromTheWrapOrSaysWhyNot) {
  const auto u = SY::Capsule_union<K>::u_shape();
  const auto cloud = u.sample(20000, 5);
  const auto fit = SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::level(4));
  EXPECT_EQ(fit.start, SW::Fit_start::Wrap);
  EXPECT_TRUE(fit.sphere_reason.empty());
  EXPECT_EQ(fit.wrap.level, SW::wrap_start_level(4));
  EXPECT_EQ(fit.wrap.nodes.size(), SW::number_of_facets(4));
  ASSERT_EQ(fit.dome.level, 4);
  ASSERT_FALSE(fit.dome.history.empty());
  EXPECT_EQ(fit.dome.history.front().level, 4); // the fit starts at the wrap's level
  EXPECT_EQ(fit.dome.history.back().crossing_faces, 0);
  // the same as the two steps by hand
  const auto start = SW::compute_wrap_start(cloud.points, 4);
  const auto dome = SW::fit_geodesic_dome(cloud.points, SWP::level(4).coarse_level(4).initial_nodes(start.nodes));
  EXPECT_EQ(dome.nodes, fit.dome.nodes);
  EXPECT_EQ(SW::wrap_start_level(2), 2);
  EXPECT_EQ(SW::wrap_start_level(7), 4);

  // R = 1, r = 0.2: a hole of radius 0.8, wider than the largest alpha tried
  const auto torus = SY::Torus<K>(1.0, 0.2).sample(6000, 8);
  const auto t = SW::fit_geodesic_dome_from_wrap(torus.points, SWP::level(3));
  EXPECT_EQ(t.start, SW::Fit_start::Sphere);
  EXPECT_TRUE(t.wrap.nodes.empty());
  EXPECT_NE(t.sphere_reason.find("no alpha wrap of genus 0"), std::string::npos) << t.sphere_reason;
  EXPECT_EQ(t.dome.level, 3);
  EXPECT_EQ(t.dome.history.front().level, 0); // coarse to fine from the icosahedron
  EXPECT_EQ(t.dome.history.back().crossing_faces, 0);
  EXPECT_EQ(t.dome.nodes, SW::fit_geodesic_dome(torus.points, SWP::level(3)).nodes);
}

// A scanner's `0 0 0` for missed returns, 40,000 times: the wrap sees each
// position once (alpha_wrap_3 given them all overflows its stack).
TEST(WrapStart, RepeatedPointsAreWrappedOnce) {
  auto cloud = SY::Sphere<K>(1.0).sample(3000, 11).points;
  cloud.insert(cloud.end(), 40000, Point(0, 0, 0));
  const auto start = SW::compute_wrap_start(cloud, 3);
  EXPECT_EQ(start.nodes.size(), SW::number_of_facets(3));
  EXPECT_GT(start.relative_spacing, 0);
  const auto fit = SW::fit_geodesic_dome_from_wrap(cloud, SWP::level(3));
  EXPECT_EQ(fit.start, SW::Fit_start::Wrap);
  EXPECT_EQ(fit.dome.repeated_points, 39999u);
  // the same as the two steps by hand (with repeats the fit runs its own outlier
  // test on the distinct points; without, it reuses the wrap start's: the U above)
  EXPECT_EQ(fit.dome.nodes, SW::fit_geodesic_dome(cloud, SWP::level(3).coarse_level(3).initial_nodes(start.nodes)).nodes);
}

// A scan's stray returns: 8 points scattered around the U, up to a third of its
// size away, and a tight cluster of 30 beside it. Each gets a wrap component of
// its own, which is left out: the wrap of the U holds at the first steps of the
// ladder, as without them (refused, the ladder climbed to its top and the fit
// fell back on the sphere, with its web between the arms).
TEST(WrapStart, StrayPointsApartFromTheObjectAreLeftOut) {
  const auto u = SY::Capsule_union<K>::u_shape();
  const auto clean = u.sample(20000, 5).points;
  auto pts = clean;
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c) lo[c] = hi[c] = clean[0][c];
  for (const auto& p : clean)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
  const double corner[8][3] = {{-0.3, -0.3, -0.3}, {1.3, -0.2, 0.5}, {0.5, 1.3, -0.3}, {-0.2, 0.5, 1.3},
                               {1.3, 1.3, 1.3},    {0.5, -0.3, 1.2}, {1.2, 0.5, -0.3}, {-0.3, 1.2, 0.5}};
  for (const auto& f : corner)
    pts.emplace_back(lo[0] + f[0] * (hi[0] - lo[0]), lo[1] + f[1] * (hi[1] - lo[1]), lo[2] + f[2] * (hi[2] - lo[2]));
  for (int i = 0; i < 30; ++i) // a cluster 1 % of the box wide, a fifth of the box beyond its top
    pts.emplace_back(lo[0] + (0.5 + 0.01 * (i % 3)) * (hi[0] - lo[0]), lo[1] + (0.5 + 0.01 * (i / 3 % 3)) * (hi[1] - lo[1]),
                     hi[2] + (0.2 + 0.01 * (i / 9)) * (hi[2] - lo[2]));
  const auto start_clean = SW::compute_wrap_start(clean, 4);
  const auto start = SW::compute_wrap_start(pts, 4);
  // the same absolute alpha as the clean cloud's, or the next step's (the stray
  // points widen the box the ladder is relative to)
  EXPECT_LE(start.alpha, 1.5 * start_clean.alpha + 1e-12);
  EXPECT_LE(start.attempts, 2);
  EXPECT_EQ(start_clean.components_left_out, 0u);
  EXPECT_GE(start.components_left_out, 5u); // the 8 strays and the cluster, unless some share a component
  const auto fit = SW::fit_geodesic_dome_from_wrap(pts, SWP::level(4));
  EXPECT_EQ(fit.start, SW::Fit_start::Wrap) << fit.sphere_reason;
  EXPECT_EQ(fit.dome.history.back().crossing_faces, 0);
  // the arms reached, as from the clean cloud (UShapeIsReachedWithoutAWebAndEmbedded)
  SW::Icosahedral_hierarchy h(4);
  const auto model = SW::make_multiresolution_model(fit.dome, "spherical");
  EXPECT_EQ(self_intersections_at(h, model, 4), 0u);
  Mesh m;
  SW::surface_from_facet_values(h, 4, model.level_points(4), m);
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
  Tree tree(faces(m).first, faces(m).second, m);
  double reach = 0;
  for (const auto& p : u.sample(20000, 99).points) reach = std::max(reach, std::sqrt(tree.squared_distance(p)) / u.bounding_radius());
  std::printf("stray points: alpha %.4f (clean %.4f), %d attempts, %zu components left out, truth -> surface max %.3f R\n",
              start.alpha, start_clean.alpha, start.attempts, start.components_left_out, reach);
  EXPECT_LT(reach, 0.06);
}

// Two spheres far apart, of the same size: neither is the object, at any alpha
// of the ladder (its largest is smaller than the gap), so there is no start.
TEST(WrapStart, TwoPartsOfComparableSizeAreNotAStart) {
  auto pts = SY::Sphere<K>(1.0).sample(3000, 21).points;
  const auto other = SY::Sphere<K>(1.0).sample(3000, 22).points;
  for (const auto& p : other) pts.emplace_back(p.x() + 6, p.y(), p.z());
  EXPECT_THROW(SW::compute_wrap_start(pts, 3), SW::Invalid_input);
  const auto fit = SW::fit_geodesic_dome_from_wrap(pts, SWP::level(3));
  EXPECT_EQ(fit.start, SW::Fit_start::Sphere);
  EXPECT_NE(fit.sphere_reason.find("parts apart"), std::string::npos) << fit.sphere_reason;
}

// The components of a mesh with their areas, one of them alone, and the inside
// test that tells a shell nested in the start from a part apart from it: what
// the wrap start keeps of a wrap.
TEST(WrapStart, MeshComponentsAndInside) {
  SW::internal::Closed_mesh tet;
  tet.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const auto one = SW::internal::mesh_components(tet);
  ASSERT_EQ(one.first_vertex.size(), 1u);
  EXPECT_NEAR(one.area[0], 1.5 + std::sqrt(3.0) / 2, 1e-14);
  // the tetrahedron, then an octahedron of 8 faces (√3/2 each) beside it
  auto two = tet;
  const std::array<std::array<double, 3>, 6> oct = {{{5, 0, 0}, {7, 0, 0}, {6, 1, 0}, {6, -1, 0}, {6, 0, 1}, {6, 0, -1}}};
  for (const auto& p : oct) two.points.push_back(p);
  const std::size_t o = 4;
  for (std::size_t a : {2, 3})
    for (std::size_t b : {4, 5}) {
      two.faces.push_back({o + 0, o + a, o + b});
      two.faces.push_back({o + 1, o + b, o + a});
    }
  const auto c = SW::internal::mesh_components(two);
  ASSERT_EQ(c.first_vertex.size(), 2u);
  EXPECT_EQ(c.first_vertex[1], 4u);
  EXPECT_NEAR(c.area[1], 4 * std::sqrt(3.0), 1e-13);
  const auto big = SW::internal::mesh_component(two, c, 1);
  EXPECT_EQ(big.points.size(), 6u);
  EXPECT_EQ(big.faces.size(), 8u);
  EXPECT_EQ(big.points[0], oct[0]);
  EXPECT_TRUE(SW::internal::inside_closed_mesh(big, {6, 0.1, 0.05}));
  EXPECT_FALSE(SW::internal::inside_closed_mesh(big, {0.1, 0.1, 0.1}));
  EXPECT_TRUE(SW::internal::inside_closed_mesh(tet, {0.1, 0.1, 0.1}));
  EXPECT_FALSE(SW::internal::inside_closed_mesh(tet, {0.5, 0.5, 0.5}));
  EXPECT_FALSE(SW::internal::inside_closed_mesh(tet, {-0.1, 0.1, 0.1}));
  EXPECT_EQ(SW::internal::mesh_components(two).first_vertex.size(), 2u);
}

// coarse_level sets the wrap's level only; coarse_to_fine(false) wraps at J itself.
TEST(FitFromWrap, CoarseLevelAndCoarseToFineApplyToTheWrap) {
  const auto u = SY::Capsule_union<K>::u_shape();
  const auto cloud = u.sample(20000, 5);
  const auto at3 = SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::level(4).coarse_level(3));
  EXPECT_EQ(at3.wrap.level, 3);
  EXPECT_EQ(at3.dome.history.front().level, 3);
  const auto flat = SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::level(5).coarse_to_fine(false));
  EXPECT_EQ(flat.wrap.level, 5);
  ASSERT_EQ(flat.dome.history.size(), 1u);
  EXPECT_EQ(flat.dome.history.front().level, 5);
  // the torus's sphere start is coarse to fine from level 0 despite coarse_level(3)
  const auto torus = SY::Torus<K>(1.0, 0.2).sample(6000, 8);
  const auto t = SW::fit_geodesic_dome_from_wrap(torus.points, SWP::level(3).coarse_level(3));
  EXPECT_EQ(t.start, SW::Fit_start::Sphere);
  EXPECT_EQ(t.dome.history.front().level, 0);
}

// From the wrap, level 4 of a level-5 fit is a step to level 5: it runs the same
// iterations as the level-4 fit from the same start and ends when the mean step
// falls below 2 × step_tolerance, the step relative to its edge length that ends
// level 5; with half the step tolerance it ends where the level-4 fit does.
TEST(FitFromWrap, LevelsBelowTheFinestEndAtTheFinestRelativeStep) {
  struct Errors : SW::Fit_visitor_base {
    std::vector<double> at4;
    bool on_iteration(int level, int, double e) {
      if (level == 4) at4.push_back(e);
      return true;
    }
  };
  const auto u = SY::Capsule_union<K>::u_shape();
  const auto cloud = u.sample(8000, 5);
  Errors four, five, five_half;
  const auto f4 = SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::level(4).visitor(std::ref(four)));
  const auto f5 = SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::level(5).visitor(std::ref(five)));
  const auto f5h =
      SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::level(5).step_tolerance(1e-4).visitor(std::ref(five_half)));
  for (const auto* f : {&f4, &f5, &f5h}) {
    ASSERT_EQ(f->start, SW::Fit_start::Wrap);
    EXPECT_EQ(f->dome.history.front().level, 4);
    EXPECT_EQ(f->dome.history.front().reason, SW::Stop_reason::Converged);
  }
  ASSERT_LT(five.at4.size(), four.at4.size());
  EXPECT_GT(five.at4.size(), 1u);
  for (std::size_t i = 0; i < five.at4.size(); ++i) EXPECT_EQ(five.at4[i], four.at4[i]) << "iteration " << i + 1;
  EXPECT_EQ(five_half.at4, four.at4);
  for (const auto& r : f5.dome.history) EXPECT_EQ(r.crossing_faces, 0) << "level " << r.level;
  // every point at both levels here (3 a node at level 4 would be more than the cloud has)
  EXPECT_EQ(f5.dome.history.front().points, f5.dome.history.back().points);
  EXPECT_EQ(f4.dome.history.front().points, f5.dome.history.back().points);
}

// From the wrap, a level below J sees a random subset of 3 points a node (its
// start has the object's parts, and level J sees them all); from the sphere, 16.
TEST(FitFromWrap, LevelsBelowTheFinestSeeThreePointsPerNode) {
  const auto u = SY::Capsule_union<K>::u_shape();
  const auto cloud = u.sample(30000, 6);
  const auto f5 = SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::level(5));
  ASSERT_EQ(f5.start, SW::Fit_start::Wrap);
  ASSERT_EQ(f5.dome.history.size(), 2u);
  EXPECT_EQ(f5.dome.history[0].points, 3u * 5120u);
  const std::size_t all = f5.dome.history[1].points;
  EXPECT_GT(all, 29000u); // the distinct inliers
  EXPECT_LE(all, 30000u);
  const auto sphere = SW::fit_geodesic_dome(cloud.points, SWP::level(4));
  ASSERT_EQ(sphere.history.size(), 5u);
  for (int j = 0; j < 4; ++j)
    EXPECT_EQ(sphere.history[std::size_t(j)].points, std::min<std::size_t>(16u * SW::number_of_facets(j), all)) << j;
  EXPECT_EQ(sphere.history[4].points, all);
  for (const auto& r : f5.dome.history) EXPECT_EQ(r.crossing_faces, 0) << "level " << r.level;
}

TEST(FitFromWrap, RefusesBadInput) {
  const auto cloud = SY::Sphere<K>(1.0).sample(500, 3);
  EXPECT_THROW(SW::fit_geodesic_dome_from_wrap(std::vector<Point>{}), SW::Invalid_input);
  EXPECT_THROW(SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::level(-1)), SW::Invalid_input);
  EXPECT_THROW(SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::fitting_method(SW::Fitting_method::Deformable_model)),
               SW::Invalid_input);
  EXPECT_THROW(SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::points_per_node(0.0)), SW::Invalid_input);
  EXPECT_THROW(SW::fit_geodesic_dome_from_wrap(cloud.points, SWP::level(9).memory_limit(std::uint64_t(1) << 20)),
               SW::Memory_limit_exceeded);
}

// The paper's model does not check its surfaces: its reports say so (-1).
TEST(FitFromWrap, CrossingFacesAreReportedForSurfaceAttractionOnly) {
  const auto cloud = SY::Sphere<K>(1.0).sample(2000, 4);
  for (const auto& r : SW::fit_geodesic_dome(cloud.points, SWP::level(3)).history) EXPECT_EQ(r.crossing_faces, 0);
  const auto paper = SW::fit_geodesic_dome(cloud.points, SWP::level(3).fitting_method(SW::Fitting_method::Deformable_model));
  for (const auto& r : paper.history) EXPECT_EQ(r.crossing_faces, -1);
}

// The armadillo's raised arms beside its head, from CGAL's data set when it is installed.
TEST(WrapStart, ArmadilloFromCgalDataHasNoWebAndIsEmbedded) {
  std::string file;
  const std::vector<Point> pts = cgal_mesh_vertices("armadillo.off", file);
  if (pts.empty()) GTEST_SKIP() << "no " << file << " (install libcgal-demo and unpack its data.tar.gz there, or set SW_DATA_DIR)";
  const Fit_result sphere = fit<SY::Sphere<K>>(nullptr, pts, 4, false);
  const Fit_result wrap = fit<SY::Sphere<K>>(nullptr, pts, 4, true);
  EXPECT_EQ(wrap.self_intersections, 0u);
  EXPECT_LT(wrap.far, 0.5 * sphere.far);
}

// CGAL's camel: its wrap mapped onto the sphere with the descent cut at 250
// sweeps (before its plateau) resamples a front leg into a fold that one ring of
// smoothing around the crossing faces does not open; the wider rings of
// untangle_level_start do.
TEST(WrapStart, AFoldAcrossAThinLegUntangles) {
  std::string file;
  const std::vector<Point> pts = cgal_mesh_vertices("camel.off", file);
  if (pts.empty()) GTEST_SKIP() << "no " << file << " (install libcgal-demo and unpack its data.tar.gz there, or set SW_DATA_DIR)";
  const auto start = SW::internal::wrap_start_of_validated<false, K>(SW::internal::validated_points(pts, CGAL::Identity_property_map<Point>()), 4, 250);
  const SW::Icosahedral_hierarchy h(4);
  std::vector<std::unique_ptr<SW::internal::Level_surface_check>> checks;
  for (int j = 0; j <= 4; ++j) checks.emplace_back(new SW::internal::Level_surface_check(h, j, false));
  std::vector<SW::internal::Fit_point> P;
  for (const auto& p : start.nodes) P.push_back({p.x(), p.y(), p.z()});
  const std::size_t crossing = SW::internal::Level_crossings(checks, 4, P).counts().first;
  auto one_ring = P;
  const std::size_t left_by_one_ring = SW::internal::untangle(h, 4, checks, one_ring, 50, false).first;
  const std::size_t left = SW::internal::untangle_level_start(h, 4, checks, P, 50).first;
  std::printf("camel's start: %zu crossing faces; one ring leaves %zu, untangle_level_start %zu\n", crossing,
              left_by_one_ring, left);
  EXPECT_GT(crossing, 0u);
  EXPECT_EQ(left, 0u);
  EXPECT_EQ(SW::internal::Level_crossings(checks, 4, P).counts().first, 0u);
}

// CGAL's diplodocus: its wrap start mapped with the descent cut at 246 sweeps,
// fitted to level 5. Level 5's start (the children on their parents' triangles)
// folds at the top of a front leg where no try with one ring of smoothing opens
// it; with wider rings the level ends embedded instead of with 9 crossing faces.
TEST(FitFromWrap, AFoldOfASubdividedLevelAcrossALegUntangles) {
  std::string file;
  const std::vector<Point> pts = cgal_mesh_vertices("diplodocus.off", file);
  if (pts.empty()) GTEST_SKIP() << "no " << file << " (install libcgal-demo and unpack its data.tar.gz there, or set SW_DATA_DIR)";
  const auto start = SW::internal::wrap_start_of_validated<false, K>(SW::internal::validated_points(pts, CGAL::Identity_property_map<Point>()), 4, 246);
  const auto dome = SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(
      pts, SWP::level(5).coarse_level(4).initial_nodes(start.nodes));
  ASSERT_EQ(dome.history.size(), 2u);
  for (const auto& r : dome.history) EXPECT_EQ(r.crossing_faces, 0) << "level " << r.level;
}

// The ladder's search, for every pattern of steps that hold, of steps that look
// at the next step's result to decide (the last one at a step only looked at),
// and every first step: the first step accepted, or -1, each step computed at
// most once; two at a time the same.
TEST(WrapStart, LadderSearchFindsTheFirstAcceptedStep) {
  constexpr int last = 3, reference = 4;
  for (unsigned holds = 0; holds < 32; ++holds)
    for (unsigned peeks = 0; peeks < 16; ++peeks)
      for (int first = 0; first <= last; ++first) {
        // a step that peeks is accepted when the next step holds
        const auto accepted = [&](int i) {
          return (holds >> i & 1u) && (!(peeks >> i & 1u) || (holds >> (i + 1) & 1u));
        };
        int expected = -1;
        for (int i = first; i <= last && expected < 0; ++i)
          if (accepted(i)) expected = i;
        for (bool parallel : {false, true}) {
          std::array<std::atomic<int>, reference + 1> calls{};
          const auto compute = [&](int step, int& result) {
            ++calls[std::size_t(step)];
            result = 100 + step;
          };
          const auto accept = [&](int step, const auto& at) {
            EXPECT_EQ(at(step), 100 + step);
            EXPECT_LE(step, last);
            if (!(holds >> step & 1u)) return false;
            if (!(peeks >> step & 1u)) return true;
            return at(step + 1) == 101 + step && (holds >> (step + 1) & 1u);
          };
          std::vector<int> results;
          const int got = parallel ? SW::internal::first_accepted_step<true, int>(first, last, reference, compute, accept, results)
                                   : SW::internal::first_accepted_step<false, int>(first, last, reference, compute, accept, results);
          EXPECT_EQ(got, expected) << "holds " << holds << " peeks " << peeks << " first " << first << " parallel " << parallel;
          for (int i = 0; i <= reference; ++i) EXPECT_LE(calls[std::size_t(i)].load(), 1) << "step " << i;
        }
      }
}

#ifdef CGAL_LINKED_WITH_TBB
// Under a one-thread cap (tbb::global_control, as the tool's --threads 1 sets
// it) the parallel ladder computes no step ahead: with one thread the step
// computed ahead would run after the first, and be thrown away when the first
// is accepted.
TEST(WrapStart, AOneThreadCapComputesNoStepAhead) {
  EXPECT_GE(SW::internal::available_threads(), 1);
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, 1);
  EXPECT_EQ(SW::internal::available_threads(), 1);
  std::array<int, 5> calls{};
  const auto compute = [&](int step, int& result) {
    ++calls[std::size_t(step)];
    result = step;
  };
  const auto accept = [](int step, const auto& at) { return at(step) == 1; };
  std::vector<int> results;
  EXPECT_EQ((SW::internal::first_accepted_step<true, int>(0, 3, 4, compute, accept, results)), 1);
  EXPECT_EQ(calls, (std::array<int, 5>{1, 1, 0, 0, 0}));
}

// Two alphas of the ladder at a time give the sequential ladder's start: on the
// U (its first alpha has genus 0) and on CGAL's bull, whose sparse vertices give
// the first alpha a handle, when the data set is installed.
TEST(WrapStart, TwoAlphasAtATimeGiveTheSequentialStart) {
  const auto same = [](const std::vector<Point>& pts, int level) {
    const auto seq = SW::compute_wrap_start<CGAL::Sequential_tag>(pts, level);
    const auto par = SW::compute_wrap_start<CGAL::Parallel_tag>(pts, level);
    EXPECT_EQ(seq.attempts, par.attempts);
    EXPECT_EQ(seq.alpha, par.alpha);
    EXPECT_EQ(seq.wrap_vertices, par.wrap_vertices);
    EXPECT_EQ(seq.nodes, par.nodes);
    return seq.attempts;
  };
  EXPECT_EQ(same(SY::Capsule_union<K>::u_shape().sample(20000, 5).points, 3), 1);
  std::string file;
  const std::vector<Point> bull = cgal_mesh_vertices("bull.off", file);
  if (bull.empty()) GTEST_SKIP() << "no " << file << ": the bull's case not run";
  EXPECT_GE(same(bull, 4), 2);
}
#endif

// CGAL's hand, a fist of 1,197 vertices, sparse on its back and between its
// fingers: the alpha ball enters it at every alpha of the ladder and carves it
// out, so that each wrap is a shell around both sides of its surface, too thin
// for its alpha and with less than `min_volume_ratio` of the next step's volume
// (the last step has no next). The fit starts from the sphere, says why, and ends
// embedded. Taken, such a start crossed itself between the fingers.
TEST(FitFromWrap, WrapsCarvedFromInsideAreRefusedForTheSphere) {
  std::string file;
  const std::vector<Point> hand = cgal_mesh_vertices("hand.off", file);
  if (hand.empty()) GTEST_SKIP() << "no " << file << " (install libcgal-demo and unpack its data.tar.gz there, or set SW_DATA_DIR)";
  const auto fit = SW::fit_geodesic_dome_from_wrap(hand, SWP::level(4));
  EXPECT_EQ(fit.start, SW::Fit_start::Sphere);
  EXPECT_TRUE(fit.wrap.nodes.empty());
  EXPECT_NE(fit.sphere_reason.find("around the object's inside"), std::string::npos) << fit.sphere_reason;
  EXPECT_NE(fit.sphere_reason.find("0.1012: a shell carved from inside"), std::string::npos) << fit.sphere_reason;
  EXPECT_EQ(fit.dome.history.front().level, 0);
  EXPECT_EQ(fit.dome.history.back().crossing_faces, 0);
  EXPECT_EQ(fit.dome.nodes, SW::fit_geodesic_dome(hand, SWP::level(4)).nodes);
  // evenly sparse: no second ladder with the gaps filled (they would join the thumb to the fist)
  EXPECT_LT(fit.wrap.spacing_spread, SW::internal::min_spacing_spread_to_fill);
  EXPECT_EQ(fit.wrap.gap_points, 0u);
}

// CGAL's dino with one vertex in 10 kept on its upper half: an alpha small
// enough for its legs slips between the sparse half's points into the body, and
// the larger ones are refused (a handle, a shell), so that from the sphere webs
// join the arms and legs to the body (surface -> points p99 10.7 % of the
// diagonal in the suite). With points on the gaps of the sampling the first alpha
// holds, and the fit from it is kept: nearer to the points both ways than the
// fit from the sphere, embedded.
TEST(FitFromWrap, AnUnevenSamplingIsWrappedWithItsGapsFilled) {
  std::string file;
  const std::vector<Point> all = cgal_mesh_vertices("dino.off", file);
  if (all.empty()) GTEST_SKIP() << "no " << file << " (install libcgal-demo and unpack its data.tar.gz there, or set SW_DATA_DIR)";
  const std::vector<Point> dino = unevenly_sampled(all);
  const auto fit = SW::fit_geodesic_dome_from_wrap(dino, SWP::level(4));
  ASSERT_EQ(fit.start, SW::Fit_start::Wrap) << fit.sphere_reason;
  EXPECT_GE(fit.wrap.spacing_spread, SW::internal::min_spacing_spread_to_fill);
  EXPECT_GT(fit.wrap.gap_points, 0u);
  ASSERT_GE(fit.wrap.ladder.size(), 2u);
  for (std::size_t i = 0; i + 1 < fit.wrap.ladder.size(); ++i)
    EXPECT_NE(fit.wrap.ladder[i].verdict, SW::Wrap_verdict::Taken);
  EXPECT_FALSE(fit.wrap.ladder.front().gaps_filled);
  EXPECT_TRUE(fit.wrap.ladder.back().gaps_filled);
  EXPECT_EQ(fit.wrap.ladder.back().verdict, SW::Wrap_verdict::Taken);
  EXPECT_EQ(fit.dome.history.back().crossing_faces, 0);
  std::vector<SW::internal::Fit_point> P;
  std::vector<std::size_t> ids;
  for (const Point& p : dino) ids.push_back(P.size()), P.push_back({p.x(), p.y(), p.z()});
  const auto sphere = SW::fit_geodesic_dome(dino, SWP::level(4));
  const double w = SW::internal::two_sided_p99(fit.dome.nodes, 4, P, ids);
  const double s = SW::internal::two_sided_p99(sphere.nodes, 4, P, ids);
  const auto model = SW::make_multiresolution_model(fit.dome, "spherical");
  const auto model_sphere = SW::make_multiresolution_model(sphere, "spherical");
  const double far = SW::compute_surface_to_cloud_distance(model, dino).far_area_fraction;
  const double far_sphere = SW::compute_surface_to_cloud_distance(model_sphere, dino).far_area_fraction;
  std::printf("uneven dino: %zu points on the gaps, start alpha %.4f; both ways p99 %.4f (sphere %.4f), far area %.4f "
              "(sphere %.4f)\n",
              fit.wrap.gap_points, fit.wrap.relative_alpha, w, s, far, far_sphere);
  EXPECT_LT(w, s);
  EXPECT_LT(far, 0.8 * far_sphere); // 0.31 against 0.51 when written: the sparse half is far from its points either way
}

// The same sampling of CGAL's fist: the points on its gaps join the thumb to the
// fingers, and the fit from that wrap misses the thumb. The fit from the sphere
// is nearer to the points both ways, and is the one kept.
TEST(FitFromWrap, AGapFilledStartFartherFromThePointsGivesWayToTheSphere) {
  std::string file;
  const std::vector<Point> all = cgal_mesh_vertices("hand.off", file);
  if (all.empty()) GTEST_SKIP() << "no " << file << " (install libcgal-demo and unpack its data.tar.gz there, or set SW_DATA_DIR)";
  const std::vector<Point> hand = unevenly_sampled(all);
  const auto fit = SW::fit_geodesic_dome_from_wrap(hand, SWP::level(4));
  EXPECT_GT(fit.wrap.gap_points, 0u);
  ASSERT_EQ(fit.start, SW::Fit_start::Sphere);
  EXPECT_NE(fit.sphere_reason.find("farther from the points"), std::string::npos) << fit.sphere_reason;
  EXPECT_EQ(fit.dome.nodes, SW::fit_geodesic_dome(hand, SWP::level(4)).nodes);
}

// A region without samples: the unit sphere without a cap of half-angle 0.15.
// The wrap at the ladder's first alphas enters through the gap and carves the
// ball out from inside (a genus-0 shell around both sides of the surface: taken,
// its start left nodes 0.026 from the sphere); the ladder climbs to an alpha
// that spans the gap, and the fit from it stays on the sphere.
TEST(WrapStart, AGapInTheSamplingDoesNotLetTheWrapIn) {
  std::vector<Point> pts;
  for (const auto& p : SY::Sphere<K>(1.0).sample(3000, 3).points)
    if (p.z() < std::cos(0.15)) pts.push_back(p);
  const auto start = SW::compute_wrap_start(pts, 4);
  EXPECT_GE(start.attempts, 2);
  // the ladder says why: a shell before the start (or a handle, where the ball
  // that got in also slipped between the points), the start at the last judged
  ASSERT_EQ(start.ladder.size(), std::size_t(start.attempts));
  std::size_t shells = 0;
  for (std::size_t i = 0; i + 1 < start.ladder.size(); ++i) {
    const auto& s = start.ladder[i];
    std::printf("  alpha %.4f: %s, thickness %.3f, next volume ratio %.3f\n", s.relative_alpha,
                SW::wrap_verdict_name(s.verdict), s.thickness, s.next_volume_ratio);
    EXPECT_TRUE(s.verdict == SW::Wrap_verdict::Shell || s.verdict == SW::Wrap_verdict::Handle);
    if (s.verdict == SW::Wrap_verdict::Shell) {
      ++shells;
      EXPECT_LT(s.thickness, SW::internal::solid_thickness);
      EXPECT_LT(s.next_volume_ratio, SW::internal::min_volume_ratio);
    }
  }
  EXPECT_GE(shells, 1u);
  EXPECT_EQ(start.ladder.back().verdict, SW::Wrap_verdict::Taken);
  EXPECT_EQ(start.ladder.back().relative_alpha, start.relative_alpha);
  const auto fit = SW::fit_geodesic_dome_from_wrap(pts, SWP::level(4));
  ASSERT_EQ(fit.start, SW::Fit_start::Wrap) << fit.sphere_reason;
  EXPECT_EQ(fit.wrap.alpha, start.alpha);
  EXPECT_EQ(fit.dome.history.back().crossing_faces, 0);
  const auto model = SW::make_multiresolution_model(fit.dome, "spherical");
  double worst = 0;
  for (const auto& p : model.level_points(4)) worst = std::max(worst, std::abs(std::sqrt(CGAL::to_double(p.x() * p.x() + p.y() * p.y() + p.z() * p.z())) - 1));
  std::printf("sphere with a gap: alpha %.4f of the diagonal after %d attempts, nodes within %.4f of the sphere\n",
              start.relative_alpha, start.attempts, worst);
  EXPECT_LT(worst, 0.015);
}

// ---- internal/sampling_gaps.h ----

// The unit sphere sampled 20 times more sparsely on its lower half, without a cap
// of half-angle 0.3 around its north pole: the points on the gaps fill the sparse
// half, within the chords' sag of the sphere, and leave the cap empty (its border
// points' umbrellas have a wider gap there). Two sheets 0.15 apart, about 5 times
// their points' mean distance to their 6th nearest (a few points have one twice
// that far), get no point between them; 0.03 apart, about one such distance, they
// do (the umbrellas cannot tell them from one sheet).
TEST(SamplingGaps, FillASparsePartNotAHoleNorAWideGap) {
  namespace I = SW::internal;
  std::vector<I::Fit_point> pts;
  std::mt19937 rng(11);
  for (const auto& p : SY::Sphere<K>(1.0).sample(20000, 3).points)
    if (p.z() < std::cos(0.3) && (p.z() > 0 || rng() % 20 == 0)) pts.push_back({p.x(), p.y(), p.z()});
  std::size_t lower = 0, cap = 0;
  double off = 0;
  I::sampling_gap_points(I::Cloud_searcher::make(pts), 0.02, [&](const I::Fit_point& p) {
    lower += p[2] < -0.05;
    cap += p[2] > std::cos(0.2);
    off = std::max(off, std::abs(I::norm(p) - 1));
  });
  std::printf("sphere: %zu points, %zu samples below, %zu in the cap, %.4f off the sphere\n", pts.size(), lower, cap, off);
  EXPECT_GT(lower, 100000u);
  EXPECT_EQ(cap, 0u);
  EXPECT_LT(off, 0.05);
  for (const double g : {0.15, 0.03}) {
    std::vector<I::Fit_point> sheets;
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 5000; ++i) sheets.push_back({u(rng), u(rng), i < 2500 ? 0.0 : g});
    std::size_t between = 0;
    I::sampling_gap_points(I::Cloud_searcher::make(sheets), 0.005,
                           [&](const I::Fit_point& p) { between += p[2] > 0.2 * g && p[2] < 0.8 * g; });
    std::printf("two sheets %.2f apart: %zu samples between\n", g, between);
    if (g > 0.05) EXPECT_EQ(between, 0u);
    else EXPECT_GT(between, 0u);
  }
}

// ---- internal/alpha_wrap_points.h ----

#ifdef CGAL_SPHERICAL_WAVELET_GRID_WRAP_ORACLE
namespace {
using EPoint = CGAL::Epick::Point_3;

// Clouds on which the grid could answer otherwise than CGAL's tree: a sphere,
// the same snapped to a lattice (coordinates shared by many points, points on
// the queries' boundaries), far from the origin (the margins' rounding), flat
// (a grid one cell thick) and a single point.
std::vector<std::pair<std::string, std::vector<EPoint>>> oracle_clouds() {
  std::vector<std::pair<std::string, std::vector<EPoint>>> out;
  const auto sphere = SY::Sphere<CGAL::Epick>(1.0).sample(1500, 41).points;
  out.push_back({"sphere", sphere});
  std::vector<EPoint> snapped, far, farther, flat;
  for (const auto& p : sphere) {
    snapped.emplace_back(std::round(16 * p.x()) / 16, std::round(16 * p.y()) / 16, std::round(16 * p.z()) / 16);
    far.emplace_back(p.x() + 1e6, p.y() - 2e6, p.z() + 3e6);
    farther.emplace_back(p.x() - 3e8, p.y() + 1e8, p.z() + 2e8); // coordinates to about 1e-8
    flat.emplace_back(p.x(), p.y(), 0.25);
  }
  out.push_back({"lattice", snapped});
  out.push_back({"far", far});
  out.push_back({"farther", farther});
  out.push_back({"flat", flat});
  out.push_back({"one point", {EPoint(0.5, -0.25, 2)}});
  return out;
}

// What Tetrahedron_with_outside_info reads of a Delaunay cell.
struct Fake_vertex {
  EPoint p;
  const EPoint& point() const { return p; }
};
struct Fake_info {
  bool is_outside = false;
};
struct Fake_neighbor {
  Fake_info i;
  const Fake_info& info() const { return i; }
};
struct Fake_cell {
  Fake_vertex v[4];
  Fake_neighbor n[4];
  const Fake_vertex* vertex(int i) const { return &v[i]; }
  const Fake_neighbor* neighbor(int i) const { return &n[i]; }
};
} // namespace

// The grid oracle's two queries against CGAL's point set oracle (its AABB tree),
// on balls and tetrahedra of every size, many of them through points of the set
// (a ball's boundary through a point, a point on a face or at a corner).
TEST(AlphaWrapPoints, GridOracleAnswersAsCgalsTree) {
  namespace AW = CGAL::Alpha_wraps_3::internal;
  using Traits = AW::Alpha_wrap_AABB_traits<CGAL::Epick>;
  for (const auto& cloud : oracle_clouds()) {
    const std::string& name = cloud.first;
    const std::vector<EPoint>& pts = cloud.second; // a reference the lambdas below may capture
    AW::Point_set_oracle<CGAL::Epick> tree;
    tree.add_point_set(pts);
    const auto box = CGAL::bbox_3(pts.begin(), pts.end());
    const double cx = (box.xmin() + box.xmax()) / 2, cy = (box.ymin() + box.ymax()) / 2, cz = (box.zmin() + box.zmax()) / 2;
    for (double cell : {0.3, 0.05}) {
      const SW::internal::Grid_point_set_oracle grid(pts, cell);
      std::mt19937 rng(77);
      std::uniform_real_distribution<double> U(-1.4, 1.4), S(0, 1);
      const auto random_point = [&](double scale) {
        return EPoint(cx + scale * U(rng), cy + scale * U(rng), cz + scale * U(rng));
      };
      const auto data_point = [&] { return pts[rng() % pts.size()]; };
      std::size_t balls_in = 0, balls = 0, tets_in = 0, tets = 0;
      for (int i = 0; i < 4000; ++i) {
        const EPoint c = i % 3 == 0 ? random_point(1.0) : CGAL::midpoint(data_point(), random_point(0.05 + 0.1 * S(rng)));
        const double r2 = i % 2 == 0 ? CGAL::squared_distance(c, data_point()) // through a point
                                     : std::pow(0.2 * S(rng), 2);
        const AW::Ball_3<CGAL::Epick> ball(CGAL::Epick::Sphere_3(c, r2));
        const bool expected = tree.do_intersect(ball);
        ASSERT_EQ(grid.do_intersect(ball), expected) << name << " cell " << cell << " ball " << i;
        balls_in += expected, ++balls;
      }
      for (int i = 0; i < 4000; ++i) {
        Fake_cell ch;
        const double scale = i % 4 == 0 ? 2.0 : 0.02 + 0.3 * S(rng);
        const EPoint o = i % 5 == 0 ? random_point(1.0) : data_point();
        for (int k = 0; k < 4; ++k) {
          // corners at points of the set (a face through three of them), or around o
          const bool on_data = (i % 3 == 0 && k < 3) || (i % 7 == 0 && k == 0);
          ch.v[k].p = on_data ? data_point()
                              : EPoint(o.x() + scale * U(rng), o.y() + scale * U(rng), o.z() + scale * U(rng));
          ch.n[k].i.is_outside = (rng() & 1) != 0;
        }
        if (i % 11 == 0) ch.v[3].p = CGAL::midpoint(ch.v[0].p, ch.v[1].p); // flat
        const AW::Tetrahedron_with_outside_info<Traits> tet(&ch, Traits());
        const bool expected = tree.do_intersect(tet);
        ASSERT_EQ(grid.do_intersect(tet), expected) << name << " cell " << cell << " tetrahedron " << i;
        tets_in += expected, ++tets;
      }
      // both answers are frequent, so that the comparison tests something
      if (pts.size() > 1) {
        EXPECT_GT(balls_in, balls / 10) << name;
        EXPECT_LT(balls_in, balls * 9 / 10) << name;
        EXPECT_GT(tets_in, tets / 10) << name;
        EXPECT_LT(tets_in, tets * 9 / 10) << name;
      }
    }
  }
}

// The wrap with the grid oracle is CGAL's alpha_wrap_3's, vertex for vertex and
// face for face.
TEST(AlphaWrapPoints, SameWrapAsCgalsAlphaWrap) {
  for (const auto& [name, pts] : oracle_clouds()) {
    if (pts.size() < 4) continue;
    for (double alpha : {0.15, 0.3}) {
      CGAL::Surface_mesh<EPoint> a, b;
      CGAL::alpha_wrap_3(pts, alpha, alpha / 15, a);
      SW::internal::alpha_wrap_points(pts, alpha, alpha / 15, b);
      ASSERT_GT(a.number_of_faces(), 0u) << name;
      ASSERT_EQ(a.number_of_vertices(), b.number_of_vertices()) << name << " alpha " << alpha;
      ASSERT_EQ(a.number_of_faces(), b.number_of_faces()) << name << " alpha " << alpha;
      auto vb = b.vertices().begin();
      for (auto v : a.vertices()) ASSERT_EQ(a.point(v), b.point(*vb++)) << name << " alpha " << alpha;
      auto fb = b.faces().begin();
      for (auto f : a.faces()) {
        const auto g = *fb++;
        auto ha = a.halfedge(f), hb = b.halfedge(g);
        for (int k = 0; k < 3; ++k, ha = a.next(ha), hb = b.next(hb)) ASSERT_EQ(std::size_t(a.target(ha)), std::size_t(b.target(hb)));
      }
    }
  }
}
#endif
