// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of denoise.h (paper §6.1): synthetic shapes with known truth plus
// Gaussian noise or sparse spikes, fitted with fixed seeds; the exact
// statements of the zero-level filter; identities; errors.
//
// Gains are asserted at about half of what was measured when the test was
// written (each case prints its figures), so that they mean something and
// survive small changes of the fit.
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/internal/platform.h>
#include <CGAL/Spherical_wavelet/denoise.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/model_io.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>

#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace SY = CGAL::Spherical_wavelet::synthetic;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Model = SW::Multiresolution_model<K>;
using Coefficients = SW::Multiresolution_coefficients<Point>;

namespace {

constexpr int J = 5; // 20480 nodes for 50,000 points: the automatic level's neighborhood

/// A fitted noisy cloud with its truth.
struct Case {
  std::string name;
  std::function<double(const Point&)> distance; // to the true surface
  double R = 1;                                  // bounding radius, for relative errors
  Model model;                                   // of the noisy fit
  std::vector<Point> truth_points;               // color case: the true node positions' colors
};

struct Errors {
  double mean = 0, max = 0; // of the level-J surface vertices, relative to R
  double p99 = 0;           // 99th percentile
  double outliers = 0;      // fraction of the vertices farther than 1 % of R: spike artefacts
};

Errors surface_error(const Case& c, const Model& m, int level = J) {
  static const SW::Icosahedral_hierarchy h(J);
  const auto lambda = m.level_points(level);
  const auto V = SW::surface_vertices_from_facet_values(h, level, lambda);
  Errors e;
  std::vector<double> d(V.size());
  for (std::size_t i = 0; i < V.size(); ++i) {
    d[i] = c.distance(Point(V[i][0], V[i][1], V[i][2])) / c.R;
    e.mean += d[i];
    e.max = std::max(e.max, d[i]);
    e.outliers += d[i] > 0.01;
  }
  e.mean /= double(V.size());
  e.outliers /= double(V.size());
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() * 99 / 100), d.end());
  e.p99 = d[d.size() * 99 / 100];
  return e;
}

template <class Shape>
Case make_case(const std::string& name, const Shape& shape, double noise, double spikes, std::uint64_t seed = 5) {
  auto cloud = shape.sample(50000, seed);
  if (spikes > 0) SY::add_spikes(cloud, spikes, 0.05, seed + 2);
  if (noise > 0) SY::add_gaussian_noise(cloud, noise, seed + 1);
  // Spikes are fitted with the paper's deformable model: the default (surface
  // attraction) drops isolated spikes before fitting, so the damage these cases
  // measure the denoising on would mostly not be there (FitLimbs.SpikesAreMostlyDropped).
  // Noise is fitted with the nearest-node pull from level 3, the fit doc/denoising.md
  // was measured on; on the default's surface pull the automatic rule reads the
  // finest details as curvature, not noise (DenoiseGain.DefaultFitAutomaticLevels).
  // (two calls: a ?: between two named-parameter chains would slice the longer one)
  auto dome = spikes > 0 ? SW::fit_geodesic_dome(cloud.points,
                                                 SWP::level(J).fitting_method(SW::Fitting_method::Deformable_model))
                         : SW::fit_geodesic_dome(cloud.points, SWP::level(J)
                                                                   .data_attraction(SW::Data_attraction::Nearest_node)
                                                                   .coarse_level(3));
  Case c;
  c.name = name;
  auto s = std::make_shared<Shape>(shape);
  c.distance = [s](const Point& p) { return s->distance(p); };
  c.R = shape.bounding_radius();
  c.model = SW::make_multiresolution_model(dome, "spherical");
  return c;
}

// Fitted once per test binary: each fit takes about a second.
const Case& noisy_ellipsoid() {
  static const Case c = make_case("ellipsoid+noise", SY::Ellipsoid<K>(1.0, 0.6, 0.3), 0.005, 0);
  return c;
}
const Case& noisy_vase() {
  static const Case c = make_case("vase+noise", SY::Surface_of_revolution<K>::vase(), 0.005, 0);
  return c;
}
const Case& spiky_ellipsoid() {
  static const Case c = make_case("ellipsoid+spikes", SY::Ellipsoid<K>(1.0, 0.6, 0.3), 0, 0.01);
  return c;
}
const Case& spiky_noisy_vase() {
  static const Case c = make_case("vase+noise+spikes", SY::Surface_of_revolution<K>::vase(), 0.002, 0.01);
  return c;
}

Errors filtered(const Case& c, const std::string& what, const std::function<void(Model&)>& f, int level = J) {
  Model m = c.model;
  f(m);
  const Errors e = surface_error(c, m, level);
  std::printf("  %-18s %-34s vertex error (of R) mean %.3e p99 %.3e max %.3e, > 1%%: %.2f %%\n", c.name.c_str(),
              what.c_str(), e.mean, e.p99, e.max, 100 * e.outliers);
  return e;
}

/// Dome-like data without a fit: nodes on an ellipsoid along the facet
/// directions, plus white Gaussian noise σ (per coordinate).
std::vector<Point> synthetic_nodes(const SW::Icosahedral_hierarchy& h, int level, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::vector<Point> v(SW::number_of_facets(level));
  for (std::size_t k = 0; k < v.size(); ++k) {
    const auto d = h.facet_direction(level, k);
    v[k] = Point(1.0 * d[0] + sigma * g(rng), 0.6 * d[1] + sigma * g(rng), 0.3 * d[2] + sigma * g(rng));
  }
  return v;
}

bool same_bits(const Point& a, const Point& b) {
  return std::memcmp(&a, &b, sizeof(Point)) == 0;
}

} // namespace

// ---------------------------------------------------------------------------
// Exact statements

TEST(DenoiseExact, ZeroingNoLevelsIsTheIdentity) {
  SW::Icosahedral_hierarchy h(4);
  Model m = SW::make_multiresolution_model(synthetic_nodes(h, 4, 0.01, 1), "spherical",
                                             {{"color", std::vector<SW::Channel_value>(SW::number_of_facets(4),
                                                                                       {0.25, 0.5, 0.75})}});
  const Model before = m;
  SW::zero_detail_levels(m, {});
  ASSERT_EQ(std::memcmp(m.geometry.data().data(), before.geometry.data().data(), m.geometry.size() * sizeof(Point)), 0);
  auto rep = SW::denoise(m, SWP::zero_levels(std::vector<int>{}));
  ASSERT_EQ(rep.size(), 2u);
  EXPECT_TRUE(rep[0].levels.empty());
  ASSERT_EQ(std::memcmp(m.geometry.data().data(), before.geometry.data().data(), m.geometry.size() * sizeof(Point)), 0);
  ASSERT_EQ(m.channels.at("color").data(), before.channels.at("color").data());
  SW::denoise(m); // nothing asked: nothing done
  ASSERT_EQ(std::memcmp(m.geometry.data().data(), before.geometry.data().data(), m.geometry.size() * sizeof(Point)), 0);
  // a zero threshold (hard or soft) changes nothing either
  for (bool soft : {false, true}) {
    SW::denoise(m, SWP::threshold(0.0).soft_threshold(soft).threshold_levels(std::vector<int>{0, 1, 2, 3}));
    ASSERT_EQ(std::memcmp(m.geometry.data().data(), before.geometry.data().data(), m.geometry.size() * sizeof(Point)),
              0);
  }
  // and the synthesis of every level is bitwise the same
  for (int j = 0; j <= 4; ++j) {
    const auto a = m.level_points(j), b = before.level_points(j);
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(same_bits(a[k], b[k]));
  }
}

// The documented statement (doc/denoising.md): zeroing the details of levels
// j0..J−1 and synthesising gives every facet of level J the value λ_j0 of its
// ancestor, bitwise, under every weighting policy. So two policies whose
// analyses give the same λ_j0 give the same filtered surface, and in general the
// filtered surfaces differ exactly by the difference of their λ_j0.
TEST(DenoiseExact, ZeroLevelsBroadcastsTheAncestorUnderEveryPolicy) {
  const int L = 4;
  SW::Icosahedral_hierarchy h(L);
  const auto x = synthetic_nodes(h, L, 0.02, 2);
  for (const char* policy : {"uniform", "planar", "spherical", "exact"}) {
    const SW::Transform_weights w = SW::make_transform_weights(h, policy);
    const Coefficients m = SW::analyze(x, w);
    for (int j0 = 0; j0 < L; ++j0) {
      Coefficients z = m;
      std::vector<int> levels;
      for (int j = j0; j < L; ++j) levels.push_back(j);
      SW::zero_detail_levels(z, levels);
      const auto ancestor = SW::synthesize(m, j0, w); // from the unfiltered coefficients
      const auto out = SW::synthesize(z, L, w);
      for (std::size_t k = 0; k < out.size(); ++k)
        ASSERT_TRUE(same_bits(out[k], ancestor[k >> (2 * (L - j0))])) << policy << " j0=" << j0 << " k=" << k;
      // the coarse levels are untouched
      const auto coarse = SW::synthesize(z, j0, w);
      for (std::size_t k = 0; k < coarse.size(); ++k) ASSERT_TRUE(same_bits(coarse[k], ancestor[k]));
    }
  }
  // Same λ_{J−1} ⇒ same result: give both policies data whose 4 children of a
  // parent are equal, so that both means are that value (checked), then zero J−1.
  std::vector<Point> y(SW::number_of_facets(L));
  for (std::size_t k = 0; k < y.size(); ++k) y[k] = x[k & ~std::size_t(3)];
  const auto wu = SW::make_transform_weights(h, "uniform"), ws = SW::make_transform_weights(h, "spherical");
  Coefficients mu = SW::analyze(y, wu), ms = SW::analyze(y, ws);
  const auto lu = SW::synthesize(mu, L - 1, wu), ls = SW::synthesize(ms, L - 1, ws);
  std::size_t equal = 0;
  for (std::size_t k = 0; k < lu.size(); ++k) equal += same_bits(lu[k], ls[k]);
  SW::zero_detail_levels(mu, {L - 1});
  SW::zero_detail_levels(ms, {L - 1});
  const auto fu = SW::synthesize(mu, L, wu), fs = SW::synthesize(ms, L, ws);
  for (std::size_t k = 0; k < fu.size(); ++k)
    if (same_bits(lu[k >> 2], ls[k >> 2])) {
      ASSERT_TRUE(same_bits(fu[k], fs[k]));
    }
  std::printf("  equal children: %zu of %zu parents have bitwise equal lambda_%d under both policies\n", equal,
              lu.size(), L - 1);
  EXPECT_GT(equal, lu.size() / 20);
}

// Thresholding keeps λ_0..λ_j0 bitwise (j0 the lowest filtered level) and is an
// ordinary change of coefficients: analysing the filtered λ_J again with the
// model's own policy returns the filtered coefficients to rounding. The center
// child absorbs −Σ w_l Δγ_l / w_0 (eq. 16), so the filtered surface depends on
// the policy, unlike the zero-level filter's.
TEST(DenoiseExact, ThresholdingKeepsCoarseLevelsAndReanalyses) {
  const int L = 5;
  SW::Icosahedral_hierarchy h(L);
  const auto x = synthetic_nodes(h, L, 0.01, 3);
  const SW::Transform_weights w = SW::make_transform_weights(h, "spherical");
  const Coefficients m = SW::analyze(x, w);
  for (auto gd : {SW::Geometry_details::Normal_component, SW::Geometry_details::Vector}) {
    Coefficients t = m;
    auto rep = SW::threshold_details(t, w, SWP::threshold(SW::Universal_threshold()).geometry_details(gd)
                                               .threshold_levels(std::vector<int>{L - 1, L - 2}));
    ASSERT_EQ(rep.size(), 2u);
    EXPECT_EQ(rep[0].level, L - 2);
    EXPECT_EQ(rep[1].level, L - 1);
    EXPECT_GT(rep[1].zeroed, rep[1].coefficients / 2); // pure noise at the finest level: most go
    for (int j = 0; j <= L - 2; ++j) {
      const auto a = SW::synthesize(t, j, w), b = SW::synthesize(m, j, w);
      for (std::size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(same_bits(a[k], b[k]));
    }
    const auto back = SW::analyze(SW::synthesize(t, w), w);
    double err = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      err = std::max(err, std::sqrt(CGAL::squared_distance(back.data()[i], t.data()[i])));
    EXPECT_LT(err, 1e-14);
  }
}

// For white noise the details' noise halves per coarser level (each parent
// averages 4 children), which is Level_scaling::Halving's model; the fitted
// dome's noise is correlated by the fit and falls more slowly (printed), which
// is why Per_level is the default.
TEST(DenoiseNoiseModel, WhiteNoiseHalvesPerLevelFittedNoiseDoesNot) {
  const int L = 6;
  SW::Icosahedral_hierarchy h(L);
  const auto w = SW::make_transform_weights(h, "uniform");
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g(0, 1);
  std::vector<Point> noise(SW::number_of_facets(L));
  for (auto& p : noise) p = Point(g(rng), g(rng), g(rng));
  const Coefficients m = SW::analyze(noise, w);
  for (int j = L - 1; j > L - 4; --j) {
    const double r = SW::estimate_detail_noise(m, j - 1) / SW::estimate_detail_noise(m, j);
    std::printf("  white noise: sigma_%d / sigma_%d = %.3f\n", j - 1, j, r);
    EXPECT_NEAR(r, 0.5, 0.03);
  }
  // σ of the finest details of white noise σ_0 per coordinate: √(3/4)·σ_0 (uniform weights)
  EXPECT_NEAR(SW::estimate_detail_noise(m, L - 1), std::sqrt(0.75), 0.02);

  Model fitted = noisy_ellipsoid().model;
  auto rep = SW::denoise(fitted, SWP::threshold(SW::Universal_threshold())
                                     .threshold_levels(std::vector<int>{J - 3, J - 2, J - 1}));
  const auto& lv = rep[0].levels;
  ASSERT_EQ(lv.size(), 3u);
  std::printf("  fitted ellipsoid, normal components: sigma_%d/sigma_%d = %.3f, sigma_%d/sigma_%d = %.3f\n", J - 2,
              J - 1, lv[1].sigma / lv[2].sigma, J - 3, J - 2, lv[0].sigma / lv[1].sigma);
  EXPECT_GT(lv[1].sigma / lv[2].sigma, 0.6); // correlated: clearly above white noise's 0.5
}

// ---------------------------------------------------------------------------
// Gains on fitted noisy clouds

TEST(DenoiseGain, GaussianNoiseEllipsoid) {
  const Case& c = noisy_ellipsoid();
  const Errors raw = filtered(c, "none", [](Model&) {});
  const Errors z1 = filtered(c, "zero level 4 (paper, Fig. 10c)", [](Model& m) { SW::zero_detail_levels(m, {4}); });
  const Errors z2 = filtered(c, "zero levels 3,4 (paper, Fig. 11c)", [](Model& m) { SW::zero_detail_levels(m, {3, 4}); });
  const Errors th = filtered(c, "threshold auto hard", [](Model& m) {
    SW::denoise(m, SWP::threshold(SW::Universal_threshold()));
  });
  const Errors ts = filtered(c, "threshold auto soft", [](Model& m) {
    SW::denoise(m, SWP::threshold(SW::Universal_threshold()).soft_threshold(true));
  });
  const Errors tv = filtered(c, "threshold auto soft, vector norm", [](Model& m) {
    SW::denoise(m, SWP::threshold(SW::Universal_threshold()).soft_threshold(true).geometry_details(
                       SW::Geometry_details::Vector));
  });
  // measured −9.5 %, −20 %, −24 %, −24 %; the vector-norm rule −9.5 %
  EXPECT_LT(z1.mean, 0.95 * raw.mean);
  EXPECT_LT(z2.mean, 0.90 * raw.mean);
  EXPECT_LT(th.mean, 0.88 * raw.mean);
  EXPECT_LT(ts.mean, 0.88 * raw.mean);
  EXPECT_LT(ts.mean, tv.mean); // the tangential part is not noise
  // the automatic levels here: 3 and 4 (level 2 carries the shape: bias > 0.1)
  Model m = c.model;
  const auto rep = SW::denoise(m, SWP::threshold(SW::Universal_threshold()));
  ASSERT_EQ(rep[0].levels.size(), 2u);
  EXPECT_EQ(rep[0].levels[0].level, 3);
  EXPECT_EQ(rep[0].levels[1].level, 4);
  for (const auto& l : rep[0].levels)
    std::printf("  level %d: %zu normal components, sigma %.3e, t %.3e, zeroed %zu, shrunk %zu\n", l.level,
                l.coefficients, l.sigma, l.threshold, l.zeroed, l.shrunk);
}

double noisy_ellipsoid_raw_mean() { return surface_error(noisy_ellipsoid(), noisy_ellipsoid().model).mean; }

// The default fit (surface pull, from level 0) of the same noisy ellipsoid: as
// accurate before any filtering (measured 2.94e-3 R against the nearest-node pull's
// 2.82e-3), but its finest details carry the curvature bias
// above the rule's 0.1 σ, so the automatic threshold filters little (measured
// −5 % against −41 % for zeroing levels 3 and 4): explicit levels are the remedy.
TEST(DenoiseGain, DefaultFitAutomaticLevels) {
  auto cloud = SY::Ellipsoid<K>(1.0, 0.6, 0.3).sample(50000, 5);
  SY::add_gaussian_noise(cloud, 0.005, 6);
  const auto dome = SW::fit_geodesic_dome(cloud.points, SWP::level(J));
  Case c;
  c.name = "ellipsoid default";
  auto sh = std::make_shared<SY::Ellipsoid<K>>(1.0, 0.6, 0.3);
  c.distance = [sh](const Point& p) { return sh->distance(p); };
  c.R = sh->bounding_radius();
  c.model = SW::make_multiresolution_model(dome, "spherical");
  const Errors raw = filtered(c, "none", [](Model&) {});
  const Errors z2 = filtered(c, "zero levels 3,4", [](Model& m) { SW::zero_detail_levels(m, {3, 4}); });
  const Errors th = filtered(c, "threshold auto hard", [](Model& m) {
    SW::denoise(m, SWP::threshold(SW::Universal_threshold()));
  });
  EXPECT_LT(raw.mean, 1.1 * noisy_ellipsoid_raw_mean());
  EXPECT_LT(z2.mean, 0.75 * raw.mean);
  EXPECT_LE(th.mean, raw.mean);
  EXPECT_GT(th.mean, z2.mean); // where the rule loses
}

TEST(DenoiseGain, GaussianNoiseVase) {
  const Case& c = noisy_vase();
  const Errors raw = filtered(c, "none", [](Model&) {});
  const Errors z1 = filtered(c, "zero level 4", [](Model& m) { SW::zero_detail_levels(m, {4}); });
  const Errors z2 = filtered(c, "zero levels 3,4", [](Model& m) { SW::zero_detail_levels(m, {3, 4}); });
  const Errors th = filtered(c, "threshold auto hard", [](Model& m) {
    SW::denoise(m, SWP::threshold(SW::Universal_threshold()));
  });
  const Errors ts = filtered(c, "threshold auto soft", [](Model& m) {
    SW::denoise(m, SWP::threshold(SW::Universal_threshold()).soft_threshold(true));
  });
  // measured −9.6 %, −18 %, −22 %, −21 %
  EXPECT_LT(z1.mean, 0.95 * raw.mean);
  EXPECT_LT(z2.mean, 0.92 * raw.mean);
  EXPECT_LT(th.mean, 0.90 * raw.mean);
  EXPECT_LT(ts.mean, 0.90 * raw.mean);
}

TEST(DenoiseGain, SpikesEllipsoid) {
  // Spikes are few and large: thresholding keeps them (they are large details);
  // zeroing the finest levels is the paper's remedy (Fig. 10, 12): the worst
  // vertex error falls, at the price of some detail everywhere (mean error).
  const Case& c = spiky_ellipsoid();
  const Errors raw = filtered(c, "none", [](Model&) {});
  const Errors z1 = filtered(c, "zero level 4", [](Model& m) { SW::zero_detail_levels(m, {4}); });
  const Errors z2 = filtered(c, "zero levels 3,4", [](Model& m) { SW::zero_detail_levels(m, {3, 4}); });
  filtered(c, "threshold auto hard", [](Model& m) { SW::denoise(m, SWP::threshold(SW::Universal_threshold())); });
  filtered(c, "zero levels 2,3,4", [](Model& m) { SW::zero_detail_levels(m, {2, 3, 4}); });
  const Errors zs = filtered(c, "zero 3,4 + threshold soft 2", [](Model& m) {
    SW::denoise(m, SWP::zero_levels(std::vector<int>{3, 4}).threshold(SW::Universal_threshold()).soft_threshold(true).threshold_levels(std::vector<int>{2}));
  });
  // measured: zero 4 leaves the worst vertex as it was (−1 %); zero 3,4 −31 %;
  // zero 3,4 + soft threshold of level 2 −39 %
  EXPECT_LT(z2.max, 0.85 * raw.max);
  EXPECT_LT(zs.max, 0.80 * raw.max);
  EXPECT_LT(z1.max, 1.02 * raw.max);
}

TEST(DenoiseGain, SpikesAndNoiseVase) {
  const Case& c = spiky_noisy_vase();
  const Errors raw = filtered(c, "none", [](Model&) {});
  const Errors z1 = filtered(c, "zero level 4", [](Model& m) { SW::zero_detail_levels(m, {4}); });
  const Errors zt = filtered(c, "zero 4 + threshold 3 soft", [](Model& m) {
    SW::denoise(m, SWP::zero_levels(std::vector<int>{4}).threshold(SW::Universal_threshold()).soft_threshold(true));
  });
  // measured −8 % and −20 %
  EXPECT_LT(z1.mean, 0.96 * raw.mean);
  EXPECT_LT(zt.mean, 0.90 * raw.mean);
}

TEST(DenoiseGain, StopAtACoarserLevel) {
  // Fig. 11d: filtered at levels 2 and 3 of a level-4 model, reconstructed to 3.
  const Case& c = noisy_ellipsoid();
  const Errors raw4 = filtered(c, "none, level 4", [](Model&) {}, J - 1);
  const Errors z4 = filtered(c, "zero levels 2,3, level 4", [](Model& m) { SW::zero_detail_levels(m, {2, 3}); }, J - 1);
  Model m = c.model;
  SW::zero_detail_levels(m, {J - 3, J - 2});
  // with level J−2 zeroed, level J−1 is λ_{J−2} repeated
  const auto l4 = m.level_points(J - 1), l3 = m.level_points(J - 2);
  for (std::size_t k = 0; k < l4.size(); ++k) ASSERT_TRUE(same_bits(l4[k], l3[k / 4]));
  EXPECT_GT(z4.mean, 0.0);
  EXPECT_LT(z4.max, 10 * raw4.max); // coarser, not broken
}

TEST(DenoiseGain, ColorChannel) {
  // A smooth color field on the ellipsoid, per-point color noise σ = 0.05;
  // each node takes its nearest point's color (white noise on the nodes).
  SY::Ellipsoid<K> e(1.0, 0.6, 0.3);
  auto cloud = e.sample(50000, 11);
  auto truth = [](const Point& p) {
    return SW::Channel_value{0.5 + 0.4 * p.x(), 0.5 + 0.5 * p.y(), 0.5 + 0.3 * std::sin(6 * p.x())};
  };
  std::mt19937_64 rng(12);
  std::normal_distribution<double> g(0, 0.05);
  std::vector<SW::Channel_value> colors(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    colors[i] = truth(cloud.points[i]);
    for (double& x : colors[i]) x += g(rng);
  }
  auto dome = SW::fit_geodesic_dome(cloud.points, SWP::level(J));
  Model m = SW::make_multiresolution_model(dome, "spherical", {{"color", SW::node_attributes(dome, colors)}});
  auto color_error = [&](const Model& mm) {
    const auto c = mm.level_channel("color", J);
    const auto p = mm.level_points(J);
    double s = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      const auto t = truth(cloud.points[dome.nearest[k]]);
      s += std::sqrt((c[k][0] - t[0]) * (c[k][0] - t[0]) + (c[k][1] - t[1]) * (c[k][1] - t[1]) +
                     (c[k][2] - t[2]) * (c[k][2] - t[2]));
    }
    return s / double(c.size());
  };
  const double raw = color_error(m);
  Model hard = m, soft = m, zero = m;
  auto rep = SW::denoise(hard, SWP::threshold(SW::Universal_threshold()));
  SW::denoise(soft, SWP::threshold(SW::Universal_threshold()).soft_threshold(true));
  SW::zero_detail_levels(zero, {J - 2, J - 1});
  const double eh = color_error(hard), es = color_error(soft), ez = color_error(zero);
  ASSERT_EQ(rep.size(), 2u);
  EXPECT_EQ(rep[1].channel, "color");
  std::printf("  color noise 0.05: mean color error none %.4f, auto hard %.4f, auto soft %.4f, zero %d,%d %.4f "
              "(sigma_%d estimate %.4f)\n",
              raw, eh, es, J - 2, J - 1, ez, J - 1, rep[1].levels.back().sigma);
  // σ of the finest color details of white noise 0.05: √(3/4)·0.05 ≈ 0.043 (uniform weights)
  EXPECT_NEAR(rep[1].levels.back().sigma, 0.043, 0.01);
  std::printf("  color levels thresholded:");
  for (const auto& l : rep[1].levels) std::printf(" %d (sigma %.4f)", l.level, l.sigma);
  std::printf("\n");
  EXPECT_LT(eh, 0.75 * raw);
  EXPECT_LT(es, 0.75 * raw);
  // with filter_channels(false) the color is left alone
  Model only_geometry = m;
  SW::denoise(only_geometry, SWP::threshold(SW::Universal_threshold()).filter_channels(false));
  EXPECT_EQ(only_geometry.channels.at("color").data(), m.channels.at("color").data());
}

TEST(DenoiseGain, LevelScalingRules) {
  // Measured for doc/denoising.md: which σ_j rule works on the fitted noise.
  const Case& c = noisy_ellipsoid();
  const Errors raw = filtered(c, "none", [](Model&) {});
  std::map<std::string, double> e;
  for (auto [name, rule] : {std::pair<const char*, SW::Level_scaling>{"per-level", SW::Level_scaling::Per_level},
                            {"halving", SW::Level_scaling::Halving},
                            {"none", SW::Level_scaling::None}})
    for (bool soft : {false, true}) {
      const SW::Level_scaling sc = rule; // a lambda may not capture a structured binding before C++20
      const std::string what = std::string("auto ") + (soft ? "soft" : "hard") + ", levels 2-4, " + name;
      e[what] = filtered(c, what, [&](Model& m) {
                  SW::denoise(m, SWP::threshold(SW::Universal_threshold())
                                     .soft_threshold(soft)
                                     .level_scaling(sc)
                                     .threshold_levels(std::vector<int>{2, 3, 4}));
                }).mean;
    }
  // every rule helps when only the finest levels are thresholded
  for (const auto& [what, v] : e) EXPECT_LT(v, raw.mean) << what;
}

// ---------------------------------------------------------------------------
// Errors

TEST(DenoiseErrors, BadLevelsAndThresholds) {
  SW::Icosahedral_hierarchy h(3);
  Model m = SW::make_multiresolution_model(synthetic_nodes(h, 3, 0.01, 5), "uniform");
  const Model before = m;
  EXPECT_THROW(SW::zero_detail_levels(m, {3}), SW::Invalid_input);   // J has no details
  EXPECT_THROW(SW::zero_detail_levels(m, {-1}), SW::Invalid_input);
  EXPECT_THROW(SW::zero_detail_levels(m, {1, 7}), SW::Invalid_input); // checked before any change
  EXPECT_EQ(m.geometry.data(), before.geometry.data());
  EXPECT_THROW(SW::denoise(m, SWP::zero_levels(std::vector<int>{3})), SW::Invalid_input);
  EXPECT_THROW(SW::denoise(m, SWP::threshold(-1.0)), SW::Invalid_input);
  EXPECT_THROW(SW::denoise(m, SWP::threshold(std::nan(""))), SW::Invalid_input);
  EXPECT_THROW(SW::denoise(m, SWP::threshold(SW::Universal_threshold(0.0))), SW::Invalid_input);
  EXPECT_THROW(SW::denoise(m, SWP::threshold(SW::Universal_threshold(-2.0))), SW::Invalid_input);
  EXPECT_THROW(SW::denoise(m, SWP::threshold(0.1).threshold_levels(std::vector<int>{5})), SW::Invalid_input);
  EXPECT_THROW(SW::denoise(m, SWP::threshold(0.1).channel_threshold(-3.0)), SW::Invalid_input);
  EXPECT_EQ(m.geometry.data(), before.geometry.data());
  try {
    SW::zero_detail_levels(m, {4});
    FAIL();
  } catch (const SW::Invalid_input& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("level 4"), std::string::npos) << w;
    EXPECT_NE(w.find("0..2"), std::string::npos) << w;
  }
  Model m0 = SW::make_multiresolution_model(synthetic_nodes(h, 0, 0.01, 5), "uniform");
  EXPECT_THROW(SW::zero_detail_levels(m0, {0}), SW::Invalid_input);
  EXPECT_NO_THROW(SW::denoise(m0, SWP::threshold(SW::Universal_threshold()))); // no detail level: nothing to do
  // the automatic levels never go below level 3: a level-3 model is left alone,
  // unless levels are forced
  {
    Model a = m;
    const auto r = SW::denoise(a, SWP::threshold(SW::Universal_threshold()));
    EXPECT_TRUE(r[0].levels.empty());
    EXPECT_EQ(a.geometry.data(), m.geometry.data());
    const auto r2 = SW::denoise(a, SWP::threshold(SW::Universal_threshold()).threshold_levels(std::vector<int>{2}));
    ASSERT_EQ(r2[0].levels.size(), 1u);
    EXPECT_GT(r2[0].levels[0].zeroed, 0u);
  }
  // a fixed threshold, hard: exactly the normal components at or below it go
  Model f = m;
  auto rep = SW::denoise(f, SWP::threshold(1e-3).level_scaling(SW::Level_scaling::None).threshold_levels(
                                std::vector<int>{1, 2}));
  ASSERT_EQ(rep[0].levels.size(), 2u);
  EXPECT_DOUBLE_EQ(rep[0].levels[0].threshold, 1e-3);
  EXPECT_GT(rep[0].levels[1].zeroed, 0u);
}

// ---------------------------------------------------------------------------
// The command line: `spherical_wavelet denoise` gives the API's result, bitwise.

namespace {

struct Tool_run {
  int code = -1;
  std::string err;
};

/// Runs `spherical_wavelet denoise ARGS`: exit code and stderr.
Tool_run run_tool(const std::string& args, const std::string& dir) {
  const std::string err = dir + "/stderr.txt";
  const std::string cmd = std::string(SW_BINARY_DIR) + "/bin/spherical_wavelet denoise " + args + " > /dev/null 2> " + err;
  const int st = std::system(cmd.c_str());
  Tool_run r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream is(err);
  r.err.assign(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
  return r;
}

} // namespace

TEST(DenoiseCli, SameAsTheApiAndOneLineErrors) {
  namespace fs = std::filesystem;
  if (!fs::exists(std::string(SW_BINARY_DIR) + "/bin/spherical_wavelet")) GTEST_SKIP() << "tool not built";
  const fs::path dir = fs::temp_directory_path() / ("sw_test_denoise_" + std::to_string(CGAL::Spherical_wavelet::internal::process_id()));
  fs::create_directories(dir);
  const std::string d = dir.string(), in = d + "/in.swm", out = d + "/out.swm";
  SW::Icosahedral_hierarchy h(4);
  const Model m = SW::make_multiresolution_model(
      synthetic_nodes(h, 4, 0.01, 7), "spherical",
      {{"color", std::vector<SW::Channel_value>(SW::number_of_facets(4), {0.25, 0.5, 0.75})}});
  SW::write_model(in, m);
  auto same = [](const Model& a, const Model& b) {
    return a.geometry.data().size() == b.geometry.data().size() &&
           std::memcmp(a.geometry.data().data(), b.geometry.data().data(), a.geometry.size() * sizeof(Point)) == 0 &&
           a.channels.at("color").data() == b.channels.at("color").data();
  };
  {
    ASSERT_EQ(run_tool(in + " -o " + out + " --zero-levels 2,3", d).code, 0);
    Model api = m;
    SW::zero_detail_levels(api, {2, 3});
    EXPECT_TRUE(same(SW::read_model<K>(out), api));
  }
  {
    ASSERT_EQ(run_tool(in + " -o " + out + " --threshold auto --soft", d).code, 0);
    Model api = m;
    SW::denoise(api, SWP::threshold(SW::Universal_threshold()).soft_threshold(true));
    EXPECT_TRUE(same(SW::read_model<K>(out), api));
  }
  {
    ASSERT_EQ(run_tool(in + " -o " + out + " --threshold 0.002 --levels 1,3 --scaling halving", d).code, 0);
    Model api = m;
    SW::denoise(api, SWP::threshold(0.002).threshold_levels(std::vector<int>{1, 3}).level_scaling(
                         SW::Level_scaling::Halving));
    EXPECT_TRUE(same(SW::read_model<K>(out), api));
  }
  // usage errors (2) and bad input (1), each one line on stderr; the output is left alone
  const auto before = fs::last_write_time(out);
  for (const std::string bad : {"--zero-levels 4", "--zero-levels 1,x", "--threshold -2", "--threshold auto --factor 0",
                                "--soft --zero-levels 1", "", "--threshold 0.1 --factor 2", "--scaling odd --threshold auto"}) {
    const Tool_run r = run_tool(in + " -o " + out + " " + bad, d);
    EXPECT_NE(r.code, 0) << bad;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
  }
  EXPECT_EQ(run_tool(in + " -o " + out + " --zero-levels 4", d).code, 2); // a level the model does not have: usage
  EXPECT_EQ(run_tool(in + " -o " + out + " --zero-levels 1,x", d).code, 2);
  EXPECT_EQ(run_tool(d + "/missing.swm -o " + out + " --zero-levels 1", d).code, 1);
  EXPECT_EQ(fs::last_write_time(out), before);
  EXPECT_EQ(run_tool("--help", d).code, 0);
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------
// The table of doc/denoising.md (15 fits, about a minute; not run by default):
//   ./bin/test_denoise --gtest_also_run_disabled_tests --gtest_filter='*AutomaticLevelsTable*'

namespace {

template <class Shape>
void table_row(const char* name, const Shape& s, double noise, int L, std::size_t n) {
  auto cloud = s.sample(n, 5);
  SY::add_gaussian_noise(cloud, noise, 6);
  const Model model = SW::make_multiresolution_model(SW::fit_geodesic_dome(cloud.points, SWP::level(L)), "spherical");
  const SW::Icosahedral_hierarchy h(L);
  auto err = [&](const Model& m) {
    const auto V = SW::surface_vertices_from_facet_values(h, L, m.level_points(L));
    double t = 0;
    for (const auto& v : V) t += s.distance(Point(v[0], v[1], v[2]));
    return t / double(V.size()) / s.bounding_radius();
  };
  const double raw = err(model);
  auto rel = [&](const std::function<void(Model&)>& f) {
    Model m = model;
    f(m);
    return 100 * (err(m) / raw - 1);
  };
  double best = 1e9;
  int best_k = 0;
  for (int k = 1; k <= std::min(L, 4); ++k) {
    std::vector<int> lv;
    for (int j = L - k; j < L; ++j) lv.push_back(j);
    const double e = rel([&](Model& m) { SW::denoise(m, SWP::threshold(SW::Universal_threshold()).threshold_levels(lv)); });
    if (e < best) best = e, best_k = k;
  }
  Model m = model;
  const auto rep = SW::denoise(m, SWP::threshold(SW::Universal_threshold()));
  std::string lv;
  for (const auto& l : rep[0].levels) lv += (lv.empty() ? "" : ",") + std::to_string(l.level);
  const double hard = 100 * (err(m) / raw - 1);
  const double soft =
      rel([&](Model& mm) { SW::denoise(mm, SWP::threshold(SW::Universal_threshold()).soft_threshold(true)); });
  const double z1 = rel([&](Model& mm) { SW::zero_detail_levels(mm, {L - 1}); });
  const double z2 = rel([&](Model& mm) { SW::zero_detail_levels(mm, {L - 2, L - 1}); });
  std::printf("| %s | %.1f %% | %d | %zu | %.2e | %+.0f %% | %+.0f %% | %s | %+.0f %% | %+.0f %% | %d..%d: %+.0f %% |\n", name,
              noise * 100, L, n, raw, z1, z2, lv.empty() ? "none" : lv.c_str(), hard, soft, L - best_k, L - 1, best);
  std::fflush(stdout);
}

} // namespace

TEST(DenoiseFigures, DISABLED_AutomaticLevelsTable) {
  std::printf("| shape | noise | J | points | error | zero J-1 | zero J-2,J-1 | auto levels | auto hard | auto soft | "
              "best finest levels (hard) |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (auto [L, n] : {std::pair<int, std::size_t>{4, 20000}, {5, 50000}, {6, 100000}}) {
    table_row("ellipsoid", SY::Ellipsoid<K>(1.0, 0.6, 0.3), 0.005, L, n);
    table_row("ellipsoid", SY::Ellipsoid<K>(1.0, 0.6, 0.3), 0.002, L, n);
    table_row("vase", SY::Surface_of_revolution<K>::vase(), 0.005, L, n);
    table_row("vase", SY::Surface_of_revolution<K>::vase(), 0.002, L, n);
    table_row("superquadric", SY::Superquadric<K>(), 0.005, L, n);
  }
}
