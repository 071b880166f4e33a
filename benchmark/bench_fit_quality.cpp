// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bench_fit_quality.cpp
/// \brief The measurements behind the defaults of `fit_geodesic_dome` (issue 3 §2),
/// printed as markdown tables (doc/fitting.md quotes them). Not a timing benchmark:
/// errors are deterministic; the times printed beside them are single runs on a
/// shared machine, indicative only.
///
/// Sections (run all, or name some: `bench_fit_quality a d`):
/// - a: level / points-per-node sweep, ratio n/F_J from ~0.5 to ~16, on noisy and
///      irregular clouds → `default_points_per_node`;
/// - b: `normal_smoothing` 1 (the paper's Laplacian) vs 0.3 (default) vs 0;
/// - c: `tolerance` 1e-3 (default) vs 2e-4;
/// - d: directional vs Euclidean matching: the arrow tip (paper Fig. 4) at several
///      levels, and the other shapes;
/// - e: coarse-to-fine on / off at the same level;
/// - f: `directional_weight` (eq. 11's 0.2) vs 0.5, 1, 3: the weight of |l| decides
///      how far beside its normal line a node may look, hence the coverage losses of d.
///
/// Errors are relative to the bounding-box diagonal of the clean samples:
/// s→t = surface → truth (`shape.distance` of 20,000 points sampled uniformly on the
/// fitted level-J surface), t→s = truth → surface (AABB tree, 50,000 points sampled
/// on the true shape; its max is the worst uncovered part of the object).
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include "bench_support.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace SY = CGAL::Spherical_wavelet::synthetic;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Cloud = SW::Point_cloud<K>;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// A shape with its truth: distance, samples, and a name.
struct Truth {
  std::string name;
  std::function<double(const Point&)> distance;
  std::function<Cloud(std::size_t, std::uint64_t)> sample;
};

template <class S>
Truth truth(const S& s) {
  return {s.name(), [s](const Point& p) { return s.distance(p); },
          [s](std::size_t n, std::uint64_t seed) { return s.sample(n, seed); }};
}

/// A test cloud: a shape and how its samples are degraded.
struct Case {
  std::string label;
  Truth shape;
  double noise = 0;   // Gaussian σ relative to the diagonal
  bool half = false;  // one half subsampled 10× (paper Fig. 7)
  int holes = 0;      // spherical caps of 20° removed (cut_hole)
  Cloud cloud(std::size_t n) const {
    Cloud c = shape.sample(n, 5);
    if (noise > 0) SY::add_gaussian_noise(c, noise, 6);
    if (half) SY::subsample_half(c);
    const K::Vector_3 dirs[3] = {K::Vector_3(1, 0.2, 0.1), K::Vector_3(-0.3, -1, 0.4), K::Vector_3(0.1, 0.3, -1)};
    for (int h = 0; h < holes && h < 3; ++h) SY::cut_hole(c, dirs[h], 20.0 * SY::Random::pi / 180.0);
    return c;
  }
};

/// Settings of one fit; -1 / defaults mean the package's default.
struct Settings {
  int level = -1;
  SW::Matching matching = SW::Matching::Directional;
  double normal_smoothing = 0.3;
  double tolerance = 1e-3;
  bool coarse_to_fine = true;
  double directional_weight = 0.2;
};

struct Result {
  int level = 0;
  std::size_t points = 0, nodes = 0;
  int iterations = 0;
  double seconds = 0;
  double st_mean = 0, st_max = 0, ts_mean = 0, ts_max = 0; // s→t, t→s
  double node_mean = 0, node_max = 0;                      // nodes → truth
  double edge_cv = 0;                                      // dome edge lengths
  double tip_max = 0, apex_gap = 0;                        // arrow tip only
};


using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;

Result run(const Case& c, std::size_t n, const Settings& s) {
  const Cloud cloud = c.cloud(n);
  const double diag = SY::internal::bounding_box_diagonal(c.shape.sample(n, 5).points);
  const int J = s.level >= 0 ? s.level : SW::automatic_level(cloud.size());
  const auto t0 = Clock::now();
  auto dome = SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(
      cloud.points, SWP::level(J)
                        .matching(s.matching)
                        .normal_smoothing(s.normal_smoothing)
                        .tolerance(s.tolerance)
                        .coarse_to_fine(s.coarse_to_fine)
                        .directional_weight(s.directional_weight));
  Result r;
  r.seconds = seconds_since(t0);
  r.level = J;
  r.points = cloud.size();
  r.nodes = dome.nodes.size();
  for (const auto& h : dome.history) r.iterations += h.iterations;

  SW::Icosahedral_hierarchy h(J);
  Mesh m;
  SW::surface_from_facet_values(h, J, dome.nodes, m);
  for (const auto& p : sw_bench::sample_mesh(m, 20000)) {
    const double d = c.shape.distance(p);
    r.st_mean += d, r.st_max = std::max(r.st_max, d);
  }
  r.st_mean /= 20000;
  Tree tree(faces(m).first, faces(m).second, m);
  tree.accelerate_distance_queries();
  const Cloud t = c.shape.sample(50000, 99);
  for (const auto& p : t.points) {
    const double d = std::sqrt(tree.squared_distance(p));
    r.ts_mean += d, r.ts_max = std::max(r.ts_max, d);
  }
  r.ts_mean /= double(t.size());
  for (const auto& p : dome.nodes) {
    const double d = c.shape.distance(p);
    r.node_mean += d, r.node_max = std::max(r.node_max, d);
  }
  r.node_mean /= double(dome.nodes.size());
  double s1 = 0, s2 = 0;
  std::size_t ne = 0;
  for (std::size_t k = 0; k < dome.nodes.size(); ++k)
    for (int e = 0; e < 3; ++e) {
      const std::size_t g = h.neighbors(J, k)[std::size_t(e)];
      if (g < k) continue;
      const double l = std::sqrt(CGAL::squared_distance(dome.nodes[k], dome.nodes[g]));
      s1 += l, s2 += l * l, ++ne;
    }
  const double mu = s1 / double(ne);
  r.edge_cv = std::sqrt(std::max(0.0, s2 / double(ne) - mu * mu)) / mu;
  if (c.shape.name == "arrow_tip") {
    // The top 15 % of the cone's height (apex at z = 1.5, H = 2): the part of the
    // object that a fit truncating the tip leaves uncovered.
    const SY::Arrow_tip<K> tip;
    const Cloud dense = tip.sample(400000, 98);
    for (const auto& p : dense.points)
      if (p.z() > 1.5 - 0.15 * 2.0) r.tip_max = std::max(r.tip_max, std::sqrt(tree.squared_distance(p)));
    r.apex_gap = std::sqrt(tree.squared_distance(tip.apex())) / diag;
    r.tip_max /= diag;
  }
  r.st_mean /= diag, r.st_max /= diag, r.ts_mean /= diag, r.ts_max /= diag, r.node_mean /= diag, r.node_max /= diag;
  return r;
}

const char* name(SW::Matching m) { return m == SW::Matching::Directional ? "directional" : "euclidean"; }

void header(const char* first) {
  std::printf("| %s | n | J | n/F_J | s→t mean | s→t max | t→s mean | t→s max | its | s |\n", first);
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
}
void row(const std::string& first, const Result& r) {
  std::printf("| %s | %zu | %d | %.2f | %.2e | %.2e | %.2e | %.2e | %d | %.2f |\n", first.c_str(), r.points, r.level,
              double(r.points) / double(r.nodes), r.st_mean, r.st_max, r.ts_mean, r.ts_max, r.iterations, r.seconds);
  std::fflush(stdout);
}

std::vector<Case> irregular_cases() {
  return {
      {"superquadric σ=0.5%", truth(SY::Superquadric<K>()), 0.005, false, 0},
      {"ellipsoid σ=0.2%, half 10×", truth(SY::Ellipsoid<K>(1.0, 0.6, 0.3)), 0.002, true, 0},
      {"vase σ=0.2%, 3 holes", truth(SY::Surface_of_revolution<K>::vase()), 0.002, false, 3},
  };
}

std::vector<Case> shape_cases() {
  return {
      {"superquadric σ=0.3%", truth(SY::Superquadric<K>()), 0.003, false, 0},
      {"ellipsoid half 10×", truth(SY::Ellipsoid<K>(1.0, 0.6, 0.3)), 0, true, 0},
      {"vase", truth(SY::Surface_of_revolution<K>::vase()), 0, false, 0},
      {"amphora", truth(SY::Surface_of_revolution<K>::amphora()), 0, false, 0},
      {"arrow tip", truth(SY::Arrow_tip<K>()), 0, false, 0},
      {"box", truth(SY::Box<K>()), 0, false, 0},
  };
}

void section_a() {
  std::printf("\n## (a) Level / points-per-node sweep\n\n"
              "Every cloud at 4 sizes, each fitted at the levels giving n/F_J in [0.4, 20]. "
              "`default_points_per_node` = %g picks the level whose F_J is closest to n/%g "
              "(n/F_J in about [2, 8]).\n\n",
              SW::default_points_per_node, SW::default_points_per_node);
  for (const Case& c : irregular_cases()) {
    std::printf("\n### %s\n\n", c.label.c_str());
    header("auto J?");
    for (std::size_t n : {10000, 20000, 40000, 80000}) {
      const std::size_t actual = c.cloud(n).size();
      const int Jauto = SW::automatic_level(actual);
      for (int J = 2; J <= 7; ++J) {
        const double ratio = double(actual) / double(SW::number_of_facets(J));
        if (ratio < 0.4 || ratio > 20) continue;
        Settings s;
        s.level = J;
        row(J == Jauto ? "**auto**" : "", run(c, n, s));
      }
    }
  }
}

void section_b() {
  std::printf("\n## (b) normal_smoothing: 1 (paper) vs 0.3 (default) vs 0\n\n"
              "n = 40,000 before degradation, automatic level.\n\n");
  header("shape, normal_smoothing");
  auto cases = shape_cases();
  // the normal component of F_c is what smooths noise: a noisier cloud too
  cases.insert(cases.begin() + 1, Case{"superquadric σ=1%", truth(SY::Superquadric<K>()), 0.01, false, 0});
  for (const Case& c : cases)
    for (double ns : {1.0, 0.3, 0.0}) {
      Settings s;
      s.normal_smoothing = ns;
      char buf[128];
      std::snprintf(buf, sizeof buf, "%s, %.1f", c.label.c_str(), ns);
      row(buf, run(c, 40000, s));
    }
}

void section_c() {
  std::printf("\n## (c) tolerance: 1e-3 (default) vs 2e-4\n\n"
              "n = 40,000 and 160,000 before degradation, automatic level.\n\n");
  header("shape, tolerance");
  for (const Case& c : shape_cases())
    for (std::size_t n : {40000, 160000})
      for (double tol : {1e-3, 2e-4}) {
        Settings s;
        s.tolerance = tol;
        char buf[128];
        std::snprintf(buf, sizeof buf, "%s, %.0e", c.label.c_str(), tol);
        row(buf, run(c, n, s));
      }
}

void section_d() {
  std::printf("\n## (d) Directional vs Euclidean matching\n\n"
              "### Arrow tip (paper Fig. 4), 20,000 points\n\n"
              "edge CV: coefficient of variation of the dome's edge lengths (node spacing); node→t: "
              "nodes to the true surface; tip max: the largest distance from the true surface's "
              "points in the top 15 %% of the cone to the fitted surface; apex gap: the apex to the "
              "fitted surface.\n\n");
  std::printf("| J | normal_smoothing | matching | edge CV | node→t mean | node→t max | s→t mean | t→s max | "
              "tip max | apex gap | its |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  const Case tip{"arrow tip", truth(SY::Arrow_tip<K>()), 0, false, 0};
  for (int J : {3, 4, 5, 6})
    for (double ns : {0.3, 1.0})
      for (auto m : {SW::Matching::Directional, SW::Matching::Euclidean}) {
        Settings s;
        s.level = J;
        s.matching = m;
        s.normal_smoothing = ns;
        const Result r = run(tip, 20000, s);
        std::printf("| %d | %.1f | %s | %.3f | %.2e | %.2e | %.2e | %.2e | %.2e | %.2e | %d |\n", J, ns, name(m),
                    r.edge_cv, r.node_mean, r.node_max, r.st_mean, r.ts_max, r.tip_max, r.apex_gap, r.iterations);
        std::fflush(stdout);
      }
  std::printf("\n### Other shapes, n = 40,000, automatic level\n\n");
  header("shape, matching");
  for (const Case& c : shape_cases())
    for (auto m : {SW::Matching::Directional, SW::Matching::Euclidean}) {
      Settings s;
      s.matching = m;
      row(c.label + ", " + name(m), run(c, 40000, s));
    }
}

void section_e() {
  std::printf("\n## (e) Coarse-to-fine (default, from level 3 with subsampled coarse levels) vs direct\n\n"
              "Same level J; time is one run each on a shared 2-core machine.\n\n");
  header("shape, c2f");
  for (const Case& c : shape_cases())
    for (std::size_t n : {40000, 160000})
      for (bool c2f : {true, false}) {
        Settings s;
        s.coarse_to_fine = c2f;
        row(c.label + (c2f ? ", on" : ", off"), run(c, n, s));
      }
}

void section_f() {
  std::printf("\n## (f) directional_weight: 0.2 (eq. 11, default) vs 0.5, 1, 3\n\n"
              "Directional matching, n = 40,000 before degradation, automatic level; apex gap as in (d).\n\n");
  std::printf("| shape, w | n | J | s→t mean | s→t max | t→s mean | t→s max | apex gap | its | s |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Case& c : shape_cases())
    for (double w : {0.2, 0.5, 1.0, 3.0}) {
      Settings s;
      s.directional_weight = w;
      const Result r = run(c, 40000, s);
      std::printf("| %s, %.1f | %zu | %d | %.2e | %.2e | %.2e | %.2e | %s | %d | %.2f |\n", c.label.c_str(), w, r.points,
                  r.level, r.st_mean, r.st_max, r.ts_mean, r.ts_max,
                  c.shape.name == "arrow_tip" ? (std::to_string(r.apex_gap).substr(0, 5)).c_str() : "", r.iterations,
                  r.seconds);
      std::fflush(stdout);
    }
}

} // namespace

int main(int argc, char** argv) {
  std::set<std::string> want;
  for (int i = 1; i < argc; ++i) want.insert(argv[i]);
  auto on = [&](const char* s) { return want.empty() || want.count(s); };
  std::printf("# Fitting defaults, measured (bench_fit_quality)\n");
  if (on("a")) section_a();
  if (on("b")) section_b();
  if (on("c")) section_c();
  if (on("d")) section_d();
  if (on("e")) section_e();
  if (on("f")) section_f();
  return 0;
}
