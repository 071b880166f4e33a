// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of fit_geodesic_dome.h (and internal/directional_distance.h) and of
// estimate_genus.h: synthetic shapes with known truth, fixed seeds.
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/estimate_genus.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include "cgal_data.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

namespace SW = CGAL::Spherical_wavelet;
namespace SY = CGAL::Spherical_wavelet::synthetic;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;

namespace {

struct Errors {
  double node_mean, node_max, vert_mean, vert_max; // relative to the bounding radius
};

template <class Shape>
Errors errors_to_truth(const Shape& shape, const SW::Fitted_dome<K>& dome) {
  SW::Icosahedral_hierarchy h(dome.level);
  const auto V = SW::surface_vertices_from_facet_values(h, dome.level, dome.nodes);
  const double R = shape.bounding_radius();
  Errors e{0, 0, 0, 0};
  for (const auto& p : dome.nodes) {
    const double d = shape.distance(p);
    e.node_mean += d;
    e.node_max = std::max(e.node_max, d);
  }
  for (const auto& v : V) {
    const double d = shape.distance(Point(v[0], v[1], v[2]));
    e.vert_mean += d;
    e.vert_max = std::max(e.vert_max, d);
  }
  e.node_mean /= double(dome.nodes.size()) * R;
  e.vert_mean /= double(V.size()) * R;
  e.node_max /= R;
  e.vert_max /= R;
  return e;
}

template <class Shape>
Errors fit_and_measure(const Shape& shape, std::size_t n, double noise, bool half, int level = -1,
                       SW::Matching m = SW::Matching::Directional) {
  auto cloud = shape.sample(n, 5);
  if (noise > 0) SY::add_gaussian_noise(cloud, noise, 6);
  if (half) SY::subsample_half(cloud);
  auto dome = level < 0 ? SW::fit_geodesic_dome(cloud.points, SWP::matching(m))
                        : SW::fit_geodesic_dome(cloud.points, SWP::matching(m).level(level));
  Errors e = errors_to_truth(shape, dome);
  std::printf("%-12s n=%zu L%d noise %.3f half %d: node mean %.2e max %.2e | surface vertices mean %.2e max %.2e\n",
              shape.name().c_str(), cloud.size(), dome.level, noise, int(half), e.node_mean, e.node_max, e.vert_mean,
              e.vert_max);
  return e;
}

template <class Shape>
Errors fit_and_measure_paper(const Shape& shape, std::size_t n) {
  auto cloud = shape.sample(n, 5);
  auto dome = SW::fit_geodesic_dome(cloud.points, SWP::fitting_method(SW::Fitting_method::Deformable_model));
  Errors e = errors_to_truth(shape, dome);
  std::printf("%-12s n=%zu L%d paper's model: node mean %.2e max %.2e | surface vertices mean %.2e max %.2e\n",
              shape.name().c_str(), cloud.size(), dome.level, e.node_mean, e.node_max, e.vert_mean, e.vert_max);
  return e;
}

} // namespace

// Bounds: about twice the values measured when the test was written (printed above
// each check by the test itself), all relative to the shape's bounding radius.
// The node bounds of 2e-4 are for the paper's model, whose nodes sit on matched
// points. The default puts the surface (each vertex the mean of the nodes around
// it) on the data, so its nodes sit outside a convex part by the sagitta of that
// mean (sphere: 1.2e-3) and its surface is 4-10x closer than the paper's; its
// bounds are on the surface first.
TEST(FitShapes, Sphere) {
  auto p = fit_and_measure_paper(SY::Sphere<K>(1.0), 20000);
  EXPECT_LT(p.node_mean, 2e-4);
  auto e = fit_and_measure(SY::Sphere<K>(1.0), 20000, 0, false);
  EXPECT_LT(e.node_mean, 2.5e-3);
  EXPECT_LT(e.vert_mean, 6e-4);
  EXPECT_LT(e.vert_max, 1.5e-3);
}

TEST(FitShapes, Ellipsoid) {
  auto p = fit_and_measure_paper(SY::Ellipsoid<K>(1.0, 0.6, 0.3), 20000);
  EXPECT_LT(p.node_mean, 2e-4);
  auto e = fit_and_measure(SY::Ellipsoid<K>(1.0, 0.6, 0.3), 20000, 0, false);
  EXPECT_LT(e.node_mean, 1.7e-3);
  EXPECT_LT(e.vert_mean, 6e-4);
  EXPECT_LT(e.vert_max, 4e-3);
}

TEST(FitShapes, Superquadric) {
  auto e = fit_and_measure(SY::Superquadric<K>(), 20000, 0, false);
  EXPECT_LT(e.node_mean, 1.5e-3);
  EXPECT_LT(e.vert_mean, 4e-4);
  EXPECT_LT(e.vert_max, 1.6e-3);
}

TEST(FitShapes, VaseAndAmphora) {
  auto v = fit_and_measure(SY::Surface_of_revolution<K>::vase(), 20000, 0, false);
  EXPECT_LT(v.node_mean, 2.2e-3);
  EXPECT_LT(v.vert_mean, 8e-4);
  auto a = fit_and_measure(SY::Surface_of_revolution<K>::amphora(), 20000, 0, false);
  EXPECT_LT(a.node_mean, 1.5e-3);
  EXPECT_LT(a.vert_mean, 8e-4);
}

TEST(FitShapes, HalfSubsampledTenTimesLikeFig7) {
  auto e = fit_and_measure(SY::Ellipsoid<K>(1.0, 0.6, 0.3), 40000, 0, true);
  EXPECT_LT(e.node_mean, 5e-4);
  EXPECT_LT(e.vert_mean, 3e-3);
  EXPECT_LT(e.vert_max, 3e-2);
}

TEST(FitShapes, NoisyCloudStaysWithinNoiseLevel) {
  // σ = 0.5 % of the bounding-box diagonal (≈ 0.0115 for this ellipsoid, ≈ 1.1 % of R)
  auto e = fit_and_measure(SY::Ellipsoid<K>(1.0, 0.6, 0.3), 50000, 0.005, true);
  EXPECT_LT(e.vert_mean, 1e-2);
  EXPECT_LT(e.vert_max, 5e-2);
}

TEST(FitShapes, TorusIsApproximatedNotCrashed) {
  // genus 1: the dome (genus 0) cannot follow the hole; it must still be finite and near.
  SY::Torus<K> t(1.0, 0.35);
  auto cloud = t.sample(10000, 3);
  auto dome = SW::fit_geodesic_dome(cloud.points);
  for (const auto& p : dome.nodes) ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
  auto e = errors_to_truth(t, dome);
  std::printf("torus: node mean %.2e max %.2e\n", e.node_mean, e.node_max);
  EXPECT_LT(e.node_mean, 0.05);
}

TEST(FitMatching, DirectionalSpreadsNodesOnTheArrowTipBetterThanEuclidean) {
  // Paper Fig. 4. Measures: (a) the coefficient of variation of the dome's edge
  // lengths (node spacing; Euclidean matching piles nodes near the tip, making many
  // very short edges), (b) the mean node distance to the true surface.
  SY::Arrow_tip<K> tip;
  auto cloud = tip.sample(20000, 5);
  double cv[2], truth[2];
  for (int m = 0; m < 2; ++m) {
    auto dome = SW::fit_geodesic_dome(cloud.points, SWP::level(4)
                                                        .fitting_method(SW::Fitting_method::Deformable_model)
                                                        .matching(m == 0 ? SW::Matching::Directional : SW::Matching::Euclidean));
    SW::Icosahedral_hierarchy h(4);
    double s1 = 0, s2 = 0;
    std::size_t ne = 0;
    for (std::size_t k = 0; k < dome.nodes.size(); ++k)
      for (int e = 0; e < 3; ++e) {
        const std::size_t g = h.neighbors(4, k)[e];
        if (g < k) continue;
        const double l = std::sqrt(CGAL::squared_distance(dome.nodes[k], dome.nodes[g]));
        s1 += l;
        s2 += l * l;
        ++ne;
      }
    const double mu = s1 / double(ne);
    cv[m] = std::sqrt(s2 / double(ne) - mu * mu) / mu;
    truth[m] = errors_to_truth(tip, dome).node_mean;
  }
  std::printf("arrow tip: edge-length CV directional %.3f euclidean %.3f; node-truth mean %.2e vs %.2e\n", cv[0],
              cv[1], truth[0], truth[1]);
  EXPECT_LT(cv[0], 0.85 * cv[1]);
  EXPECT_LT(truth[0], 0.5 * truth[1]);
}

TEST(FitMatching, DirectionalSearchIsExact) {
  // the kd-tree minimum of eq. 11 equals brute force on random queries
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<SW::internal::Fit_point> pts(3000);
  for (auto& p : pts) p = {u(rng), u(rng), 0.3 * u(rng)};
  auto search = SW::internal::Cloud_searcher::make(pts);
  SW::internal::Directional_distance<std::vector<SW::internal::Fit_point>> dist(&pts);
  int checked = 0;
  for (int t = 0; t < 300; ++t) {
    SW::internal::Directional_query q;
    q.p = {2 * u(rng), 2 * u(rng), 2 * u(rng)};
    double n[3] = {u(rng), u(rng), u(rng)}, l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    q.n = {n[0] / l, n[1] / l, n[2] / l};
    q.w = 0.2;
    q.range = 1.0 + std::abs(u(rng));
    double best = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < pts.size(); ++i) best = std::min(best, dist.transformed_distance(q, i));
    const std::size_t m = search.directional(q);
    if (best == dist.infinity()) {
      EXPECT_EQ(m, std::size_t(-1));
    } else {
      ASSERT_NE(m, std::size_t(-1));
      EXPECT_EQ(dist.transformed_distance(q, m), best);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(FitConvergence, ReportsAndStoppingRules) {
  SY::Sphere<K> s(2.0);
  auto cloud = s.sample(8000, 1);
  std::vector<double> errs;
  struct V : SW::Fit_visitor_base {
    std::vector<double>* e;
    int levels = 0;
    void on_level_started(int, std::size_t) { ++levels; }
    bool on_iteration(int, int, double err) {
      e->push_back(err);
      return true;
    }
  } vis;
  vis.e = &errs;
  // the paper's model: its error is the node-to-match distance of eq. 11
  auto dome = SW::fit_geodesic_dome(
      cloud.points,
      SWP::level(4).coarse_level(2).fitting_method(SW::Fitting_method::Deformable_model).visitor(std::ref(vis)));
  ASSERT_EQ(dome.history.size(), 3u); // levels 2, 3, 4
  EXPECT_EQ(vis.levels, 3);
  EXPECT_EQ(dome.history.front().level, 2);
  EXPECT_EQ(dome.history.back().level, 4);
  EXPECT_GT(errs.front(), 10 * errs.back()); // starts on the enclosing sphere, ends on the cloud
  EXPECT_NE(dome.history.back().reason, SW::Stop_reason::Max_iterations);
  EXPECT_EQ(dome.nodes.size(), SW::number_of_facets(4));
  // max_iterations is honoured
  auto d1 = SW::fit_geodesic_dome(cloud.points, SWP::level(3).max_iterations(2).coarse_to_fine(false));
  ASSERT_EQ(d1.history.size(), 1u);
  EXPECT_EQ(d1.history[0].iterations, 2);
  EXPECT_EQ(d1.history[0].reason, SW::Stop_reason::Max_iterations);
  // the default (surface attraction): the distance to the nearest point, which
  // ends at the sampling's own spacing, falls from the enclosing sphere's
  // (measured 4.7x: the nodes end off the points, the surface on them)
  errs.clear();
  auto d2 = SW::fit_geodesic_dome(cloud.points, SWP::level(4).coarse_level(2).visitor(std::ref(vis)));
  ASSERT_EQ(d2.history.size(), 3u);
  EXPECT_GT(errs.front(), 4 * errs.back());
  EXPECT_NE(d2.history.back().reason, SW::Stop_reason::Max_iterations);
  auto d3 = SW::fit_geodesic_dome(cloud.points, SWP::level(3).max_iterations(2).coarse_to_fine(false));
  EXPECT_EQ(d3.history[0].iterations, 2);
}

TEST(FitConvergence, CancellationThrows) {
  SY::Sphere<K> s(1.0);
  auto cloud = s.sample(2000, 1);
  struct Stop : SW::Fit_visitor_base {
    bool on_iteration(int, int it, double) { return it < 3; }
  } stop;
  EXPECT_THROW(SW::fit_geodesic_dome(cloud.points, SWP::level(3).visitor(std::ref(stop))), SW::Cancelled);
}

TEST(FitDeterminism, SameBytesAnyThreadCount) {
  SY::Surface_of_revolution<K> vase = SY::Surface_of_revolution<K>::vase();
  auto cloud = vase.sample(20000, 8);
  auto a = SW::fit_geodesic_dome(cloud.points, SWP::level(4));
  auto b = SW::fit_geodesic_dome(cloud.points, SWP::level(4));
  auto c = SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(cloud.points, SWP::level(4));
  ASSERT_EQ(a.nodes.size(), c.nodes.size());
  for (std::size_t k = 0; k < a.nodes.size(); ++k) {
    EXPECT_EQ(a.nodes[k], b.nodes[k]);
    EXPECT_EQ(a.nodes[k], c.nodes[k]);
  }
  EXPECT_EQ(a.matches, c.matches);
}

TEST(FitInput, RejectsBadCloudsAndParameters) {
  std::vector<Point> empty;
  EXPECT_THROW(SW::fit_geodesic_dome(empty), SW::Invalid_input);
  std::vector<Point> planar;
  for (int i = 0; i < 100; ++i) planar.emplace_back(i % 10, i / 10, 0.0);
  EXPECT_THROW(SW::fit_geodesic_dome(planar), SW::Invalid_input);
  auto cloud = SY::Sphere<K>(1.0).sample(500, 2).points;
  cloud[10] = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_THROW(SW::fit_geodesic_dome(cloud), SW::Invalid_input);
  auto ok = SY::Sphere<K>(1.0).sample(500, 2).points;
  EXPECT_THROW(SW::fit_geodesic_dome(ok, SWP::damping(1.5)), SW::Invalid_input);
  EXPECT_THROW(SW::fit_geodesic_dome(ok, SWP::level(14)), SW::Invalid_input);
  EXPECT_THROW(SW::fit_geodesic_dome(ok, SWP::level(9).memory_limit(std::uint64_t(1) << 20)),
               SW::Memory_limit_exceeded);
  for (double t : {0.0, -1e-4, 1.0, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(SW::fit_geodesic_dome(ok, SWP::step_tolerance(t)), SW::Invalid_input) << t;
}

// step_tolerance ends level J of the surface attraction: its default is 2e-4, a
// larger one ends it in fewer iterations, and the coarser levels do not change.
TEST(FitInput, StepToleranceEndsTheFinestLevel) {
  const auto pts = SY::Capsule_union<K>::u_shape().sample(3000, 5).points;
  const auto base = SW::fit_geodesic_dome(pts, SWP::level(3));
  const auto same = SW::fit_geodesic_dome(pts, SWP::level(3).step_tolerance(2e-4));
  const auto loose = SW::fit_geodesic_dome(pts, SWP::level(3).step_tolerance(2e-3));
  EXPECT_EQ(base.nodes, same.nodes);
  ASSERT_EQ(base.history.size(), loose.history.size());
  for (std::size_t l = 0; l + 1 < base.history.size(); ++l)
    EXPECT_EQ(base.history[l].iterations, loose.history[l].iterations) << "level " << l;
  EXPECT_LT(loose.history.back().iterations, base.history.back().iterations);
  EXPECT_EQ(loose.history.back().reason, SW::Stop_reason::Converged);
}

TEST(FitLevel, AutomaticLevelFollowsPointsPerNode) {
  EXPECT_EQ(SW::automatic_level(10), 1);
  EXPECT_EQ(SW::automatic_level(20 * 4 * 256), 4);    // 81920 / 4 = 20·4^4 ... exactly F_4
  EXPECT_EQ(SW::automatic_level(20 * 16 * 256, 16), 4);
  EXPECT_EQ(SW::automatic_level(std::size_t(1) << 40), 9);
  EXPECT_THROW(SW::automatic_level(100, 0.0), SW::Invalid_input);
  // the fit's choice: surface attraction 2 points per node, level 4 at least from 250 points
  EXPECT_EQ(SW::automatic_fit_level(249, SW::Fitting_method::Surface_attraction), 1);
  EXPECT_EQ(SW::automatic_fit_level(250, SW::Fitting_method::Surface_attraction), 4);
  EXPECT_EQ(SW::automatic_fit_level(620, SW::Fitting_method::Surface_attraction), 4); // CGAL's cactus
  EXPECT_EQ(SW::automatic_fit_level(37706, SW::Fitting_method::Surface_attraction), 5); // bunny00
  EXPECT_EQ(SW::automatic_fit_level(37706, SW::Fitting_method::Deformable_model), 4);
  EXPECT_EQ(SW::automatic_fit_level(2000, SW::Fitting_method::Deformable_model), 2);
  auto few = SY::Sphere<K>(1.0).sample(1200, 3).points;
  EXPECT_EQ(SW::fit_geodesic_dome(few, SWP::max_iterations(2)).level, 4);
  EXPECT_THROW(SW::fit_geodesic_dome(few, SWP::points_per_node(0.0)), SW::Invalid_input);
}

TEST(FitModel, ModelOfADomeReconstructsItsNodes) {
  using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
  auto c = SY::Ellipsoid<EK>(1.0, 0.8, 0.6).sample(5000, 4);
  std::vector<SW::Channel_value> color(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) color[i] = {c.points[i].x() > 0 ? 1.0 : 0.0, 0.5, 0.25};
  auto dome = SW::fit_geodesic_dome(c.points, SWP::level(3));
  auto model = SW::make_multiresolution_model(dome, "spherical", {{"color", SW::node_attributes(dome, color)}});
  EXPECT_EQ(model.finest_level(), 3);
  EXPECT_EQ(model.input_points, c.size());
  auto back = model.level_points(3);
  for (std::size_t k = 0; k < back.size(); ++k) EXPECT_LT(std::sqrt(CGAL::squared_distance(back[k], dome.nodes[k])), 1e-12);
  auto col = model.level_channel("color", 3);
  for (std::size_t k = 0; k < col.size(); ++k) {
    const double expect = dome.nodes[k].x() > 0.05 ? 1.0 : dome.nodes[k].x() < -0.05 ? 0.0 : col[k][0];
    EXPECT_NEAR(col[k][0], expect, 1e-9);
  }
  EXPECT_THROW(model.level_channel("normal", 3), SW::Invalid_input);
}

// ---------------------------------------------------------------------------
// Shapes that are not star-shaped: limbs, bends, a neck. Each must be reached
// (truth → surface) and every level's closed surface embedded.

namespace {

using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
using EMesh = CGAL::Surface_mesh<EK::Point_3>;
using KMesh = CGAL::Surface_mesh<Point>;

/// Self-intersecting face pairs of the level-j surface of `model` (exact predicates).
std::size_t self_intersections_at(const SW::Icosahedral_hierarchy& h, const SW::Multiresolution_model<K>& model, int j) {
  std::vector<EK::Point_3> lp;
  for (const auto& q : model.level_points(j)) lp.emplace_back(q.x(), q.y(), q.z());
  EMesh m;
  SW::surface_from_facet_values(h, j, lp, m);
  std::vector<std::pair<EMesh::Face_index, EMesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(m, std::back_inserter(pairs));
  return pairs.size();
}

struct Reach {
  double mean = 0, max = 0; // truth → finest surface, relative to the bounding radius
  std::size_t self_intersections = 0; // summed over every level
};

template <class Shape>
Reach fit_and_reach(const Shape& shape, const SW::Point_cloud<K>& cloud, int level) {
  auto dome = SW::fit_geodesic_dome(cloud.points, SWP::level(level));
  auto model = SW::make_multiresolution_model(dome, "spherical");
  SW::Icosahedral_hierarchy h(level);
  Reach r;
  for (int j = 0; j <= level; ++j) r.self_intersections += self_intersections_at(h, model, j);
  KMesh m;
  SW::surface_from_facet_values(h, level, model.level_points(level), m);
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<KMesh>>>;
  Tree tree(faces(m).first, faces(m).second, m);
  const auto truth = shape.sample(20000, 99); // other samples than the cloud's
  for (const auto& p : truth.points) {
    const double d = std::sqrt(tree.squared_distance(p));
    r.mean += d;
    r.max = std::max(r.max, d);
  }
  r.mean /= double(truth.size()) * shape.bounding_radius();
  r.max /= shape.bounding_radius();
  std::printf("%-5s L%d: truth -> surface mean %.2e max %.2e of R, self-intersections (all levels) %zu\n",
              shape.name().c_str(), level, r.mean, r.max, r.self_intersections);
  return r;
}

} // namespace

// Bounds: about twice the values the test printed when written (levels 3..5, 20,000 points).
TEST(FitLimbs, BentLimbUAndNeckAreReachedAndEmbedded) {
  using CU = SY::Capsule_union<K>;
  const CU shapes[3] = {CU::l_shape(), CU::u_shape(), CU::long_neck()};
  // the neck's head is where the method loses: it is reached only in part
  const double max_bound[3][3] = {{0.12, 0.09, 0.06}, {0.12, 0.09, 0.06}, {0.25, 0.20, 0.18}};
  for (int s = 0; s < 3; ++s) {
    const auto cloud = shapes[s].sample(20000, 5);
    for (int level = 3; level <= 5; ++level) {
      const Reach r = fit_and_reach(shapes[s], cloud, level);
      EXPECT_EQ(r.self_intersections, 0u) << shapes[s].name() << " level " << level;
      EXPECT_LT(r.max, max_bound[s][level - 3]) << shapes[s].name() << " level " << level;
    }
  }
}

TEST(FitLimbs, NoisyNeckStaysEmbedded) {
  // σ = 0.5 % of the bounding-box diagonal (the paper's conditions: noise)
  const auto neck = SY::Capsule_union<K>::long_neck();
  auto cloud = neck.sample(20000, 6);
  SY::add_gaussian_noise(cloud, 0.005, 7);
  const Reach r = fit_and_reach(neck, cloud, 4);
  EXPECT_EQ(r.self_intersections, 0u);
  EXPECT_LT(r.max, 0.18);
}

// Fits the vertices of CGAL's mesh `name` at `level` and checks that no level of
// the model self-intersects; skipped without the data set.
void expect_cgal_mesh_fit_embedded(const std::string& name, int level) {
  std::string file;
  const auto pts = cgal_mesh_vertices(name, file);
  if (pts.empty()) GTEST_SKIP() << "no " << file << " (install libcgal-demo and unpack its data.tar.gz there, or set SW_DATA_DIR)";
  auto dome = SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(pts, SWP::level(level));
  auto model = SW::make_multiresolution_model(dome, "spherical");
  SW::Icosahedral_hierarchy h(level);
  for (int j = 0; j <= level; ++j) EXPECT_EQ(self_intersections_at(h, model, j), 0u) << "level " << j;
}

TEST(FitLimbs, Bunny00FromCgalDataIsEmbedded) { expect_cgal_mesh_fit_embedded("bunny00.off", 4); }

// The bull at level 5: legs, horns and tail in a dome of 20,480 nodes, where the
// take-back of tangling moves runs over many rounds and every level (a level
// tested early in a round must be tested again after each later take-back).
TEST(FitLimbs, BullFromCgalDataIsEmbeddedAtLevel5) { expect_cgal_mesh_fit_embedded("bull.off", 5); }

// The armadillo at its automatic level (5): at the start of level 5, smoothing
// the finest level's crossings leaves a narrow place of level 3 tangled in all
// three starting candidates; untangling coarsest level first clears it.
TEST(FitLimbs, ArmadilloFromCgalDataIsEmbeddedAtItsAutomaticLevel) {
  expect_cgal_mesh_fit_embedded("armadillo.off", SW::automatic_fit_level(26002, SW::Fitting_method::Surface_attraction));
}

TEST(FitLimbs, SpikesAreMostlyDropped) {
  // 1 % spikes of 2.5-5 % of the diagonal along the normal (add_spikes): isolated
  // ones (86 %) are dropped before the fit; those that land near each other
  // (inward spikes meeting inside the thin rim) are kept and dent the rim.
  // Measured: mean vertex error 2.3e-4 of R without spikes, 6.6e-3 with them; the
  // paper's model, whose directional matching looks only ahead of each node,
  // 3.5e-4: a case where the default loses (doc/fitting.md §0).
  const SY::Ellipsoid<K> e(1.0, 0.6, 0.3);
  auto cloud = e.sample(50000, 5);
  SY::add_spikes(cloud, 0.01, 0.05, 7);
  auto mean_error = [&](SW::Fitting_method m) {
    auto dome = SW::fit_geodesic_dome(cloud.points, SWP::level(5).fitting_method(m));
    SW::Icosahedral_hierarchy h(5);
    const auto V = SW::surface_vertices_from_facet_values(h, 5, dome.nodes);
    double s = 0;
    for (const auto& v : V) s += e.distance(Point(v[0], v[1], v[2]));
    return s / double(V.size()) / e.bounding_radius();
  };
  const double ours = mean_error(SW::Fitting_method::Surface_attraction);
  const double paper = mean_error(SW::Fitting_method::Deformable_model);
  std::printf("ellipsoid + 1 %% spikes, level 5: mean vertex error %.2e (paper's model %.2e) of R\n", ours, paper);
  EXPECT_LT(ours, 1.3e-2);
  EXPECT_LT(paper, 7e-4);
}

TEST(FitLimbs, TorusGivesOneEmbeddedGenusZeroSurface) {
  // genus 1 (like CGAL's kitten): the handle is spanned, and every level stays embedded
  SY::Torus<K> t(1.0, 0.35);
  auto cloud = t.sample(10000, 3);
  auto dome = SW::fit_geodesic_dome(cloud.points, SWP::level(4));
  auto model = SW::make_multiresolution_model(dome, "spherical");
  SW::Icosahedral_hierarchy h(4);
  for (int j = 0; j <= 4; ++j) EXPECT_EQ(self_intersections_at(h, model, j), 0u) << "level " << j;
}

TEST(FitInput, TensOfThousandsOfRepeatedPoints) {
  // A scanner's `0 0 0` for missed returns: 40,000 repeats of one position.
  // They once built a Kd-tree of that depth (a stack overflow); each repeated
  // position is now indexed once, and as one isolated point it is dropped as
  // an outlier, so the sphere is fitted as without it.
  const SY::Sphere<K> sphere(1.0);
  auto cloud = SY::Sphere<K>(1.0).sample(3000, 4).points;
  const auto clean = SW::fit_geodesic_dome(cloud, SWP::level(3));
  for (int i = 0; i < 40000; ++i) cloud.emplace_back(0.0, 0.0, 2.0);
  const auto dome = SW::fit_geodesic_dome(cloud, SWP::level(3));
  double worst = 0;
  for (std::size_t k = 0; k < dome.nodes.size(); ++k) worst = std::max(worst, sphere.distance(dome.nodes[k]));
  EXPECT_LT(worst, 0.02);
  // The paper's model sees every point (no outlier removal) and must not crash either.
  EXPECT_NO_THROW(SW::fit_geodesic_dome(cloud, SWP::level(3).fitting_method(SW::Fitting_method::Deformable_model)));
  // Only 4 distinct positions, each repeated 10,000 times: a tetrahedron.
  std::vector<Point> tetra;
  for (int i = 0; i < 40000; ++i) tetra.push_back(i % 4 == 0 ? Point(0, 0, 0) : i % 4 == 1 ? Point(1, 0, 0) : i % 4 == 2 ? Point(0, 1, 0) : Point(0, 0, 1));
  EXPECT_NO_THROW(SW::fit_geodesic_dome(tetra, SWP::level(2)));
  (void)clean;
}

TEST(FitInput, MemoryGuardCoversTheWholeFit) {
  // The hierarchy of level 9 takes ~250 MB, the whole fit ~2.9 GB: a 1 GB limit
  // must refuse the fit before it starts, naming what it needed.
  const auto cloud = SY::Sphere<K>(1.0).sample(500, 2).points;
  EXPECT_GT(SW::fit_memory_needed(9, cloud.size()), std::uint64_t(1) << 30);
  EXPECT_LT(SW::Icosahedral_hierarchy::memory_needed(9), std::uint64_t(1) << 30);
  try {
    SW::fit_geodesic_dome(cloud, SWP::level(9).memory_limit(std::uint64_t(1) << 30));
    ADD_FAILURE() << "no exception";
  } catch (const SW::Memory_limit_exceeded& e) {
    EXPECT_NE(std::string(e.what()).find("fitting level 9 (5242880 nodes) to 500 points"), std::string::npos) << e.what();
  }
  // Five points at level 12 (335 million nodes): refused at once with the
  // machine's own limit (a machine with 170 GB free would try it).
  const std::vector<Point> five = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(1, 1, 1)};
  if (SW::internal::available_memory_bytes() < SW::fit_memory_needed(12, 5)) {
    EXPECT_THROW(SW::fit_geodesic_dome(five, SWP::level(12)), SW::Memory_limit_exceeded);
  }
}

// ---------------------------------------------------------------- estimate_genus.h

namespace {
/// The cubical complex of a hand-made grid (one empty layer around it).
SW::internal::Voxel_grid grid_of(int n) {
  SW::internal::Voxel_grid g;
  g.nx = g.ny = g.nz = n;
  g.cell.assign(std::size_t(n) * std::size_t(n) * std::size_t(n), 0);
  return g;
}
} // namespace

TEST(EstimateGenus, BettiNumbersOfHandMadeGrids) {
  std::vector<std::uint32_t> label;
  {
    auto g = grid_of(5); // one cube: contractible, encloses nothing
    g.cell[g.index(2, 2, 2)] = 1;
    const auto t = SW::internal::voxel_topology(g, label);
    EXPECT_EQ(t.b2, 0);
    EXPECT_EQ(t.b1_outside, -1); // no inside
  }
  {
    auto g = grid_of(9); // a hollow 7³ box (χ = 2) around a 5³ cavity
    for (int k = 1; k < 8; ++k)
      for (int j = 1; j < 8; ++j)
        for (int i = 1; i < 8; ++i)
          if (i == 1 || i == 7 || j == 1 || j == 7 || k == 1 || k == 7) g.cell[g.index(i, j, k)] = 1;
    const auto t = SW::internal::voxel_topology(g, label);
    EXPECT_EQ(t.b2, 1);
    EXPECT_EQ(t.inside_cells, 125u);
    EXPECT_EQ(t.b1_outside, 0);
    EXPECT_EQ(t.b1_inside, 0);
  }
  {
    auto g = grid_of(13); // a hollow box pierced by a hollow square tube: a torus shell
    for (int k = 1; k < 12; ++k)
      for (int j = 1; j < 12; ++j)
        for (int i = 1; i < 12; ++i) {
          const bool wall = i == 1 || i == 11 || j == 1 || j == 11 || k == 1 || k == 11;
          const bool hole = i >= 5 && i <= 7 && j >= 5 && j <= 7;
          const bool tube = hole && (i == 5 || i == 7 || j == 5 || j == 7);
          if ((wall && !hole) || tube) g.cell[g.index(i, j, k)] = 1;
        }
    const auto t = SW::internal::voxel_topology(g, label);
    EXPECT_EQ(t.b2, 1);
    EXPECT_EQ(t.b1_outside, 1);
    EXPECT_EQ(t.b1_inside, 1);
  }
  {
    // an octahedral shell of cells |i−6| + |j−6| + |k−6| = 5, which touch only along
    // edges: their closed cubes still enclose the 129 cells inside (empty cells are
    // 6-connected), a sphere
    auto g = grid_of(13);
    for (int k = 0; k < 13; ++k)
      for (int j = 0; j < 13; ++j)
        for (int i = 0; i < 13; ++i)
          if (std::abs(i - 6) + std::abs(j - 6) + std::abs(k - 6) == 5) g.cell[g.index(i, j, k)] = 1;
    const auto t = SW::internal::voxel_topology(g, label);
    EXPECT_EQ(t.b2, 1);
    EXPECT_EQ(t.inside_cells, 129u);
    EXPECT_EQ(t.b1_outside, 0);
    EXPECT_EQ(t.b1_inside, 0);
  }
}

TEST(EstimateGenus, DistanceTransformIsExact) {
  const int n = 11;
  std::vector<float> d(std::size_t(n * n * n), SW::internal::edt_infinity);
  const int seeds[3][3] = {{5, 5, 5}, {1, 2, 3}, {9, 0, 10}};
  for (const auto& s : seeds) d[std::size_t(s[0] + n * (s[1] + n * s[2]))] = 0;
  SW::internal::squared_distance_transform(d, n, n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        float best = SW::internal::edt_infinity;
        for (const auto& s : seeds)
          best = std::min(best, float((i - s[0]) * (i - s[0]) + (j - s[1]) * (j - s[1]) + (k - s[2]) * (k - s[2])));
        ASSERT_EQ(d[std::size_t(i + n * (j + n * k))], best) << i << " " << j << " " << k;
      }
}

TEST(EstimateGenus, SyntheticShapesCleanNoisyAndIrregular) {
  // genus 1: a torus, clean, with σ = 0.5 % of the diagonal, and sampled 10× more
  // sparsely on one half; genus 0: an ellipsoid and the non-star-shaped capsule bodies
  SY::Torus<K> torus(1.0, 0.35);
  for (int variant = 0; variant < 3; ++variant) {
    auto c = torus.sample(20000, 11);
    if (variant == 1) SY::add_gaussian_noise(c, 0.005, 12);
    if (variant == 2) SY::subsample_half(c, 10, K::Vector_3(1, 0.3, 0));
    const SW::Genus_estimate g = SW::estimate_genus(c.points);
    EXPECT_EQ(g.genus, 1) << "torus, variant " << variant;
    EXPECT_GT(g.radius, 0);
    EXPECT_LT(g.radius, 0.35) << "read at a radius below the tube's";
  }
  // a genus-0 shape is never given a handle: 0, or −1 when its first closed shell is ambiguous
  SY::Ellipsoid<K> e(1.0, 0.7, 0.4);
  auto ce = e.sample(20000, 13);
  EXPECT_EQ(SW::estimate_genus(ce.points).genus, 0);
  SY::add_gaussian_noise(ce, 0.005, 14);
  EXPECT_LE(SW::estimate_genus(ce.points).genus, 0);
  using CU = SY::Capsule_union<K>;
  for (const CU& shape : {CU::l_shape(), CU::u_shape(), CU::long_neck()}) {
    for (const bool noisy : {false, true}) {
      auto c = shape.sample(20000, 15);
      if (noisy) SY::add_gaussian_noise(c, 0.005, 16);
      EXPECT_LE(SW::estimate_genus(c.points).genus, 0) << shape.name() << (noisy ? " noisy" : "");
    }
  }
  // repeated points change nothing
  auto ct = torus.sample(5000, 17);
  const int before = SW::estimate_genus(ct.points).genus;
  ct.points.insert(ct.points.end(), 20000, ct.points.front());
  EXPECT_EQ(SW::estimate_genus(ct.points).genus, before);
}

TEST(EstimateGenus, OpenSamplingIsNotClosedAndBadInputIsRefused) {
  // a sphere with a cap of 60° unsampled: no radius below the grid's limit closes it
  SY::Sphere<K> sphere;
  auto c = sphere.sample(10000, 18);
  SY::cut_hole(c, K::Vector_3(0, 0, 1), 1.05);
  const SW::Genus_estimate g = SW::estimate_genus(c.points);
  EXPECT_EQ(g.genus, -1);
  EXPECT_EQ(g.radius, 0);
  std::vector<Point> none;
  EXPECT_THROW(SW::estimate_genus(none), SW::Invalid_input);
  std::vector<Point> nan_cloud = sphere.sample(100, 1).points;
  nan_cloud[7] = Point(std::nan(""), 0, 0);
  EXPECT_THROW(SW::estimate_genus(nan_cloud), SW::Invalid_input);
  const auto ok = sphere.sample(1000, 2).points;
  EXPECT_THROW(SW::estimate_genus(ok, SWP::maximum_grid_cells(8)), SW::Invalid_input);
  EXPECT_THROW(SW::estimate_genus(ok, SWP::maximum_grid_cells(257)), SW::Invalid_input);
  EXPECT_EQ(SW::estimate_genus(ok, SWP::maximum_grid_cells(256)).genus, 0);
  EXPECT_EQ(SW::estimate_genus(ok, SWP::maximum_grid_cells(16)).genus, 0);
}

TEST(EstimateGenus, HostileCloudsClaimNothingFalse) {
  SY::Torus<K> torus(1.0, 0.35);
  const auto base = torus.sample(8000, 21).points;
  // a far outlier shrinks the torus into a few cells: no reading, no crash
  auto outlier = base;
  outlier.emplace_back(1e6, -1e6, 1e6);
  EXPECT_LE(SW::estimate_genus(outlier).genus, 1);
  // extreme scales: the same reading at 1e-100 and 1e100 as at 1
  const int g1 = SW::estimate_genus(base).genus;
  EXPECT_EQ(g1, 1);
  for (const double scale : {1e-100, 1e100}) {
    std::vector<Point> scaled;
    for (const auto& p : base) scaled.emplace_back(p.x() * scale, p.y() * scale, p.z() * scale);
    EXPECT_EQ(SW::estimate_genus(scaled).genus, g1) << scale;
  }
  // a thin slab (flat to 1e-4 of its size) and a few hundred points: nothing claimed
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point> slab;
  for (int i = 0; i < 300; ++i) slab.emplace_back(u(rng), u(rng), 1e-4 * u(rng));
  EXPECT_LE(SW::estimate_genus(slab).genus, 0);
  // coplanar and coincident clouds are refused, as the fit refuses them
  std::vector<Point> flat;
  for (int i = 0; i < 100; ++i) flat.emplace_back(i % 10, i / 10, 0);
  EXPECT_THROW(SW::estimate_genus(flat), SW::Invalid_input);
  EXPECT_THROW(SW::estimate_genus(std::vector<Point>(50, Point(1, 2, 3))), SW::Invalid_input);
}

TEST(EstimateGenus, KittenFromCgalDataHasOneHandle) {
  // CGAL's kitten (points_3/kitten.xyz): genus 1, the handle its fit spans
  const char* env = std::getenv("SW_DATA_DIR");
  const std::string file = std::string(env ? env : SW_BINARY_DIR "/data/data") + "/points_3/kitten.xyz";
  std::ifstream in(file);
  if (!in) GTEST_SKIP() << "no " << file << " (install libcgal-demo and unpack its data.tar.gz there, or set SW_DATA_DIR)";
  std::vector<Point> pts; // x y z nx ny nz a line
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    double x, y, z;
    if (ls >> x >> y >> z) pts.emplace_back(x, y, z);
  }
  ASSERT_EQ(pts.size(), 5210u);
  EXPECT_EQ(SW::estimate_genus(pts).genus, 1);
}

// ---- internal/dome_embedding.h and internal/nearest_surface_pull.h ----

namespace {

// A level-L dome around the unit sphere with its nodes moved at random by
// sigma (large sigma: a tangled surface); every 3rd case snapped on a z grid
// so that coplanar and flat-folded pairs occur.
std::vector<std::array<double, 3>> random_dome(const SW::Icosahedral_hierarchy& h, int L, double sigma,
                                               unsigned seed, bool snap) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, sigma);
  std::vector<std::array<double, 3>> P(SW::number_of_facets(L));
  for (std::size_t k = 0; k < P.size(); ++k) {
    const auto d = h.facet_direction(L, k);
    for (int i = 0; i < 3; ++i) P[k][i] = d[i] + g(rng);
    if (snap) P[k][2] = std::round(P[k][2] * 4) / 4;
  }
  return P;
}

std::vector<std::uint32_t> pmp_crossing_faces(const SW::Icosahedral_hierarchy& h, int L,
                                              const std::vector<std::array<double, 3>>& P) {
  using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
  CGAL::Surface_mesh<EK::Point_3> m;
  SW::surface_from_facet_values(h, L, P, m);
  std::vector<std::pair<CGAL::Surface_mesh<EK::Point_3>::Face_index, CGAL::Surface_mesh<EK::Point_3>::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(m, std::back_inserter(pairs));
  std::vector<std::uint32_t> r;
  for (const auto& p : pairs) r.push_back(std::uint32_t(p.first)), r.push_back(std::uint32_t(p.second));
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  return r;
}

} // namespace

// The plane filter of the crossing test gives CGAL's orientation whenever it
// decides, and leaves to CGAL (0) the coplanar cases: points snapped on a grid
// (exactly coplanar quadruples), nearly coplanar ones (a point moved off the
// plane by a few ulps), and points far from the origin.
TEST(DomeEmbedding, PlaneFilterAgreesWithCgalOrientation) {
  using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  long decided = 0, zero = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const int kind = trial % 4;
    const double shift = kind == 3 ? 1e6 : 0.0, scale = trial % 7 == 0 ? 1e-3 : 1.0;
    const auto pt = [&] {
      double c[3];
      for (double& x : c) x = shift + scale * (kind == 0 ? std::round(u(rng) * 4) / 4 : u(rng));
      return EK::Point_3(c[0], c[1], c[2]);
    };
    const EK::Point_3 a = pt(), b = pt(), c = pt();
    EK::Point_3 s = pt();
    if (kind == 1 || kind == 2) { // on the plane (a, b, c), then a few ulps off it
      const double l = u(rng), m = u(rng);
      s = EK::Point_3(a.x() + l * (b.x() - a.x()) + m * (c.x() - a.x()), a.y() + l * (b.y() - a.y()) + m * (c.y() - a.y()),
                      a.z() + l * (b.z() - a.z()) + m * (c.z() - a.z()));
      if (kind == 2) s = EK::Point_3(std::nextafter(s.x(), 2.0), s.y(), std::nextafter(s.z(), -2.0));
    }
    const int f = SW::internal::Plane_sign(a, b, c)(s);
    const int exact = int(CGAL::orientation(a, b, c, s));
    if (f != 0) {
      ++decided;
      ASSERT_EQ(f, exact) << "trial " << trial;
    } else
      zero += exact == 0;
  }
  EXPECT_GT(decided, 80000); // 98,341 measured (half the cases are near-coplanar): the comparison is not vacuous
  EXPECT_GT(zero, 1000);      // and coplanar ones reach CGAL
}

// The fit's own crossing test (hierarchy topology, no halfedge mesh) reports the
// faces CGAL's self_intersections reports, on tangled, flat-folded and clean domes.
TEST(DomeEmbedding, SameFacesAsPolygonMeshProcessing) {
  int tangled = 0;
  for (unsigned trial = 0; trial < 120; ++trial) {
    const int L = int(trial % 4);
    SW::Icosahedral_hierarchy h(L);
    const auto P = random_dome(h, L, 0.06 * (1 + trial % 7), trial, trial % 3 == 0);
    SW::internal::Level_surface_check chk(h, L);
    chk.place(P);
    const auto ref = pmp_crossing_faces(h, L, P);
    tangled += !ref.empty();
    ASSERT_EQ(chk.intersecting_faces(), ref) << "trial " << trial;
  }
  EXPECT_GE(tangled, 30) << tangled; // a third of the cases cross (40 measured): the comparison is not vacuous
}

// The incremental test (pairs with a face in a subset) reports exactly the
// crossing pairs that have a face in the subset.
TEST(DomeEmbedding, SubsetTestReportsThePairsOfTheSubset) {
  using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<EK::Point_3>;
  for (unsigned trial = 0; trial < 40; ++trial) {
    const int L = 2 + int(trial % 2);
    SW::Icosahedral_hierarchy h(L);
    const auto P = random_dome(h, L, 0.03, 100 + trial, false);
    SW::internal::Level_surface_check chk(h, L);
    chk.place(P);
    std::mt19937 rng(trial);
    std::vector<std::uint32_t> subset;
    for (std::uint32_t f = 0; f < SW::number_of_facets(L); ++f)
      if (rng() % 5 == 0) subset.push_back(f);
    Mesh m;
    SW::surface_from_facet_values(h, L, P, m);
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    CGAL::Polygon_mesh_processing::self_intersections(m, std::back_inserter(pairs));
    std::vector<char> in(SW::number_of_facets(L), 0);
    for (auto f : subset) in[f] = 1;
    std::vector<SW::internal::Face_pair> expected;
    for (const auto& p : pairs) {
      const std::uint32_t f = std::uint32_t(p.first), g = std::uint32_t(p.second);
      if (in[f] || in[g]) expected.emplace_back(std::min(f, g), std::max(f, g));
    }
    std::sort(expected.begin(), expected.end());
    expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
    ASSERT_EQ(chk.intersecting_pairs_among(subset), expected) << "trial " << trial;
  }
}

// Kept up to date after local moves, the crossing pairs of every level are
// those a full test finds; the parallel narrow phase finds the same pairs.
TEST(DomeEmbedding, IncrementalCrossingsMatchAFullTest) {
  const int L = 3;
  SW::Icosahedral_hierarchy h(L);
  std::vector<std::unique_ptr<SW::internal::Level_surface_check>> checks, parallel;
  for (int j = 0; j <= L; ++j) {
    checks.emplace_back(new SW::internal::Level_surface_check(h, j));
    parallel.emplace_back(new SW::internal::Level_surface_check(h, j, true));
  }
  auto P = random_dome(h, L, 0.04, 7, false);
  SW::internal::Level_crossings crossings(checks, L, P);
  std::mt19937 rng(8);
  std::normal_distribution<double> g(0, 0.25);
  std::vector<std::vector<std::array<double, 3>>> coarse;
  std::size_t seen = 0;
  for (int round = 0; round < 40; ++round) {
    // a patch of nodes (one level-1 facet's descendants, or a few nodes) moves
    std::vector<char> moved(P.size(), 0);
    const std::size_t patch = rng() % SW::number_of_facets(1), span = P.size() / SW::number_of_facets(1);
    for (std::size_t k = 0; k < P.size(); ++k)
      if ((round % 2 == 0 && k / span == patch) || rng() % 50 == 0) {
        moved[k] = 1;
        for (int i = 0; i < 3; ++i) P[k][i] += g(rng);
      }
    crossings.update(P, moved);
    const auto full = SW::internal::tangled_pairs(checks, L, P, coarse);
    ASSERT_EQ(crossings.pairs(), full) << "round " << round;
    ASSERT_EQ(SW::internal::tangled_pairs(parallel, L, P, coarse), full) << "round " << round;
    for (const auto& p : full) seen += p.size();
  }
  EXPECT_GT(seen, 1000u) << seen; // the moves tangle the levels (11,127 measured): the comparison is not vacuous
}

// Closest point on a triangle: never farther than a dense sampling of the
// triangle finds, weights inside the triangle, and degenerate triangles
// (a point, a segment) answered without NaN.
TEST(NearestSurfacePull, ClosestPointOnTriangleAgainstSampling) {
  using SW::internal::closest_point_on_triangle;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  const auto rnd = [&] { return std::array<double, 3>{U(rng), U(rng), U(rng)}; };
  for (int trial = 0; trial < 400; ++trial) {
    std::array<double, 3> a = rnd(), b = rnd(), c = rnd();
    if (trial % 10 == 1) c = b;                                                          // a segment
    if (trial % 10 == 2) b = c = a;                                                      // a point
    if (trial % 10 == 3) for (int i = 0; i < 3; ++i) c[i] = 0.25 * a[i] + 0.75 * b[i];   // collinear
    const auto p = rnd();
    double b1 = -1, b2 = -1;
    const double e = closest_point_on_triangle(p, a, b, c, b1, b2);
    ASSERT_TRUE(std::isfinite(e) && std::isfinite(b1) && std::isfinite(b2));
    EXPECT_GE(b1, -1e-12);
    EXPECT_GE(b2, -1e-12);
    EXPECT_LE(b1 + b2, 1 + 1e-12);
    double y[3], d = 0;
    for (int i = 0; i < 3; ++i) y[i] = a[i] + b1 * (b[i] - a[i]) + b2 * (c[i] - a[i]), d += (p[i] - y[i]) * (p[i] - y[i]);
    EXPECT_NEAR(d, e, 1e-12);
    double best = std::numeric_limits<double>::max();
    const int n = 60;
    for (int u = 0; u <= n; ++u)
      for (int v = 0; u + v <= n; ++v) {
        double s = 0;
        for (int i = 0; i < 3; ++i) {
          const double q = a[i] + (b[i] - a[i]) * u / double(n) + (c[i] - a[i]) * v / double(n);
          s += (p[i] - q) * (p[i] - q);
        }
        best = std::min(best, s);
      }
    EXPECT_LE(e, best + 1e-12) << "trial " << trial;
  }
}

// The hierarchy's triangle tree finds the nearest triangle a scan of all of them
// finds, with or without a hint (a good one, a wrong one), on a tangled dome.
TEST(NearestSurfacePull, HierarchyTreeAgainstBruteForce) {
  const int L = 3;
  SW::Icosahedral_hierarchy h(L);
  const auto P = random_dome(h, L, 0.05, 9, false);
  const auto V = SW::surface_vertices_from_facet_values(h, L, P);
  const auto& F = h.facets(L);
  const SW::internal::Hierarchy_triangle_tree tree(h, L, V);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (int i = 0; i < 2000; ++i) {
    const std::array<double, 3> x = {U(rng), U(rng), U(rng)};
    double best = std::numeric_limits<double>::max();
    for (std::uint32_t f = 0; f < F.size(); ++f) {
      double b1, b2;
      best = std::min(best, SW::internal::closest_point_on_triangle(x, V[F[f][0]], V[F[f][1]], V[F[f][2]], b1, b2));
    }
    for (std::int64_t hint : {std::int64_t(-1), std::int64_t(rng() % F.size())}) {
      std::uint32_t f = 0;
      double b1 = 0, b2 = 0;
      const double e = tree.nearest(x, hint, f, b1, b2);
      ASSERT_EQ(e, best) << "point " << i << " hint " << hint;
      double u, v;
      EXPECT_EQ(SW::internal::closest_point_on_triangle(x, V[F[f][0]], V[F[f][1]], V[F[f][2]], u, v), e);
    }
  }
}

// The triangle grid finds what a scan of every triangle finds, from a hint (a
// good one, a wrong one) or from the point's cell, on a smooth and on a tangled
// dome, near the origin and far from it (coordinates of 1e6 and 3e8, where the
// cells' bounds round); it declines only searches that would need more than
// `max_cells` cells (a point far from the surface), and takes most of those near
// it. The points a cell or two from the surface are searched in blocks of up to
// 3 × 3 × 3 cells, of which the cells farther than the nearest facet found are
// skipped.
TEST(NearestSurfacePull, TriangleGridAgainstBruteForce) {
  const int L = 3;
  SW::Icosahedral_hierarchy h(L);
  const auto& F = h.facets(L);
  for (double offset : {0.0, 1e6, 3e8})
    for (double noise : {0.0, 0.05}) {
      auto P = random_dome(h, L, noise, 9, false);
      for (auto& p : P)
        for (double& c : p) c += offset;
      const auto V = SW::surface_vertices_from_facet_values(h, L, P);
      const SW::internal::Triangle_grid grid(F, V);
      std::mt19937 rng(12);
      std::uniform_real_distribution<double> U(-1.5, 1.5), W(-0.01, 0.01), C(-0.1, 0.1);
      std::size_t near_taken = 0, near_tried = 0;
      for (int i = 0; i < 3000; ++i) {
        std::array<double, 3> x = {offset + U(rng), offset + U(rng), offset + U(rng)};
        // a third of them within 0.01 of a vertex of the surface, a third within 0.1
        const int kind = i % 3;
        if (kind < 2) {
          const auto& v = V[rng() % V.size()];
          std::uniform_real_distribution<double>& D = kind == 0 ? W : C;
          x = {v[0] + D(rng), v[1] + D(rng), v[2] + D(rng)};
        }
        double best = std::numeric_limits<double>::max();
        std::uint32_t nearest = 0;
        for (std::uint32_t f = 0; f < F.size(); ++f) {
          double b1, b2;
          const double e = SW::internal::closest_point_on_triangle(x, V[F[f][0]], V[F[f][1]], V[F[f][2]], b1, b2);
          if (e < best) best = e, nearest = f;
        }
        for (std::int64_t cells : {8, 27, 64})
          for (std::int64_t hint : {std::int64_t(-1), std::int64_t(nearest), std::int64_t(rng() % F.size())}) {
            std::uint32_t f = 0;
            double e = 0, b1 = 0, b2 = 0;
            const bool taken = grid.nearest(x, hint, e, f, b1, b2, cells);
            if (kind == 0 && cells == 27 && hint == std::int64_t(nearest)) near_tried += 1, near_taken += taken;
            if (!taken) continue;
            ASSERT_EQ(e, best) << "offset " << offset << " noise " << noise << " point " << i << " hint " << hint
                               << " cells " << cells;
            double u, v;
            EXPECT_EQ(SW::internal::closest_point_on_triangle(x, V[F[f][0]], V[F[f][1]], V[F[f][2]], u, v), e);
          }
      }
      EXPECT_GT(near_taken, near_tried * 9 / 10) << "offset " << offset << " noise " << noise;
    }
}

// A surface whose triangles all lie across the box's diagonal (every vertex near
// the line x = y = z: each triangle's box spans a cube of cells) would fill the
// grid's lists, and one with a non-finite vertex has no grid: the grid is left
// empty and declines every search, which the tree takes (and still finds the
// nearest triangle).
TEST(NearestSurfacePull, TriangleGridDeclinesWhenItsListsWouldOverflow) {
  const int L = 3;
  SW::Icosahedral_hierarchy h(L);
  const auto& F = h.facets(L);
  std::vector<std::array<double, 3>> V(SW::number_of_vertices(L));
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> S(-1, 1), N(-1e-3, 1e-3);
  for (auto& v : V) {
    const double s = S(gen);
    v = {s + N(gen), s + N(gen), s + N(gen)};
  }
  auto W = V;
  W[7][1] = std::numeric_limits<double>::infinity();
  const SW::internal::Triangle_grid unbounded(F, W);
  {
    std::uint32_t f = 0;
    double e = 0, b1 = 0, b2 = 0;
    ASSERT_FALSE(unbounded.nearest({0, 0, 0}, 0, e, f, b1, b2));
  }
  const SW::internal::Triangle_grid grid(F, V);
  const SW::internal::Hierarchy_triangle_tree tree(h, L, V);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const std::array<double, 3> x = {U(rng), U(rng), U(rng)};
    std::uint32_t f = 0;
    double e = 0, b1 = 0, b2 = 0;
    ASSERT_FALSE(grid.nearest(x, -1, e, f, b1, b2));
    ASSERT_FALSE(grid.nearest(x, std::int64_t(i % F.size()), e, f, b1, b2));
    double best = std::numeric_limits<double>::max();
    for (std::uint32_t k = 0; k < F.size(); ++k) {
      double u, v;
      best = std::min(best, SW::internal::closest_point_on_triangle(x, V[F[k][0]], V[F[k][1]], V[F[k][2]], u, v));
    }
    ASSERT_EQ(tree.nearest(x, -1, f, b1, b2), best);
  }
}

// Taking back the moves that tangle: from an embedded dome, large random moves
// of every node; whatever is kept leaves every level (as the analysis averages
// it) free of crossings, and most moves are kept.
TEST(DomeEmbedding, TakingBackLeavesEveryLevelEmbedded) {
  const int L = 3;
  SW::Icosahedral_hierarchy h(L);
  std::vector<std::unique_ptr<SW::internal::Level_surface_check>> checks;
  for (int j = 0; j <= L; ++j) checks.emplace_back(new SW::internal::Level_surface_check(h, j));
  const auto P = random_dome(h, L, 0.0, 0, false);
  std::vector<std::vector<std::array<double, 3>>> coarse;
  for (const auto& t : SW::internal::tangled_pairs(checks, L, P, coarse)) ASSERT_TRUE(t.empty());
  std::size_t kept = 0, tangled_before = 0;
  for (unsigned seed = 0; seed < 30; ++seed) {
    auto next = random_dome(h, L, 0.05 + 0.02 * (seed % 6), 200 + seed, false);
    for (const auto& t : SW::internal::tangled_pairs(checks, L, next, coarse)) tangled_before += !t.empty();
    std::vector<char> reverted(P.size());
    SW::internal::take_back_tangling_moves(checks, L, P, next, reverted);
    const auto after = SW::internal::tangled_pairs(checks, L, next, coarse);
    for (int j = 0; j <= L; ++j) ASSERT_TRUE(after[std::size_t(j)].empty()) << "seed " << seed << " level " << j;
    kept += std::size_t(std::count(reverted.begin(), reverted.end(), char(0)));
  }
  EXPECT_GT(tangled_before, 10u); // the moves tangle levels (17 measured): the take-back has work
  EXPECT_GT(kept, 30 * P.size() / 4);
}
