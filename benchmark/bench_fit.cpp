// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bench_fit.cpp
/// \brief Fitting benchmarks (issue 3 §6): our fit + analysis against CGAL's
/// Poisson reconstruction on the same clouds in the same process, the cost of
/// directional vs Euclidean matching per iteration, and coarse-to-fine vs direct.
///
/// Every benchmark runs all the variants it compares inside each of its
/// iterations, one after the other, and reports their times as counters: the
/// ratios are taken between runs made under the same machine load, and the
/// medians over repetitions (`--benchmark_repetitions`) damp the rest.
///
/// - `BM_fit_vs_poisson/<cloud>`: per iteration
///   - ours: `fit_geodesic_dome<Parallel_if_available_tag>` + `make_multiresolution_model`
///     ("spherical") + the closed surface of the finest level as a `Surface_mesh`
///     (Poisson's output is a mesh too); again with `Sequential_tag` (`ours_1t_s`);
///   - `normals_s`: `jet_estimate_normals` (18 neighbors, parallel if available) +
///     `mst_orient_normals` (18); points it cannot orient are dropped, as in CGAL's examples;
///   - `poisson_s`: `poisson_surface_reconstruction_delaunay` with the cloud's own normals
///     (true normals for the synthetic clouds, the file's for kitten.xyz);
///   - `poisson_est_s`: the same with the estimated normals;
///   - `speedup` = poisson_s / ours_s, `speedup_pipeline` = (normals_s + poisson_est_s) / ours_s.
///   Quality (first repetition only; everything is deterministic): for synthetic clouds the
///   distance surface → truth (`shape.distance` of points sampled uniformly on the surface)
///   and truth → surface (AABB tree, from points sampled on the true shape); for kitten the
///   distance input points → surface (AABB tree) and surface → nearest input point; all
///   relative to the clean cloud's bounding-box diagonal. Topology: connected components
///   (`PMP::connected_components`), `is_closed`, Euler characteristic, self-intersection.
/// - `BM_matching_per_iteration/<cloud>`: one fit with each matching at the same automatic
///   level; a visitor times every iteration of the finest level (ms, median).
/// - `BM_coarse_to_fine/<cloud>`: coarse-to-fine (default) vs direct at the same level:
///   time and error to truth.
///
/// The 1M-point cloud (Poisson ≈ 5 min there) is excluded unless a filter is given:
/// \code
///   ./bin/bench_fit --benchmark_counters_tabular=true                  # kitten, 100k
///   ./bin/bench_fit --benchmark_filter=1M --benchmark_counters_tabular=true
/// \endcode
/// A summary table of medians (markdown) is printed at the end.
#include <CGAL/Spherical_wavelet/internal/platform.h>
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/poisson_surface_reconstruction.h>
#include <CGAL/property_map.h>

#include <benchmark/benchmark.h>

#include "bench_support.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace SY = CGAL::Spherical_wavelet::synthetic;
namespace SWP = CGAL::Spherical_wavelet::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel; // Poisson's usual kernel; ours takes any
using Point = K::Point_3;
using Vector = K::Vector_3;
using Pwn = std::pair<Point, Vector>;
using Mesh = CGAL::Surface_mesh<Point>;
using Point_map = CGAL::First_of_pair_property_map<Pwn>;
using Normal_map = CGAL::Second_of_pair_property_map<Pwn>;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// ---------------------------------------------------------------------------
// Clouds

/// A cloud with its own normals, the truth when known (distance to the true surface),
/// and the bounding-box diagonal of the clean samples (the unit of every error).
struct Cloud {
  std::string name;
  std::vector<Pwn> pwn;
  std::vector<Point> points;
  std::function<double(const Point&)> truth_distance; // empty for real data
  std::vector<Point> truth_samples;                   // points on the true surface
  double diag = 0;
  double noise_sigma = 0; // relative to diag
};

double diagonal(const std::vector<Point>& p) { return SY::internal::bounding_box_diagonal(p); }

/// Superquadric (boxy, e1 = e2 = 0.5) with true normals and Gaussian noise σ = 0.3 %
/// of the diagonal: the noise level of a good scanner, and a shape with flat faces and
/// rounded edges that neither method gets for free.
std::shared_ptr<Cloud> make_superquadric(std::size_t n) {
  auto c = std::make_shared<Cloud>();
  static const SY::Superquadric<K> shape(1.0, 0.8, 0.6, 0.5, 0.5);
  c->name = "superquadric_" + (n >= 1000000 ? std::to_string(n / 1000000) + "M" : std::to_string(n / 1000) + "k");
  auto pc = shape.sample(n, 11);
  c->diag = diagonal(pc.points);
  c->noise_sigma = 0.003;
  SY::add_gaussian_noise(pc, c->noise_sigma, 12);
  for (std::size_t i = 0; i < pc.size(); ++i) c->pwn.emplace_back(pc.points[i], pc.normals[i]);
  c->points = pc.points;
  c->truth_distance = [](const Point& p) { return shape.distance(p); };
  c->truth_samples = shape.sample(100000, 13).points;
  return c;
}

/// CGAL's kitten.xyz (5,210 points; the file has normals), extracted from libcgal-dev's
/// data archive into a temporary directory; null when the archive is not installed.
std::shared_ptr<Cloud> make_kitten() {
  const std::string archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!std::filesystem::exists(archive)) return nullptr;
  const auto dir = std::filesystem::temp_directory_path() / ("sw_bench_fit_" + std::to_string(CGAL::Spherical_wavelet::internal::process_id()));
  std::filesystem::create_directories(dir);
  const std::string cmd = "tar -xzf " + archive + " -C " + dir.string() + " data/points_3/kitten.xyz 2>/dev/null";
  const bool ok = std::system(cmd.c_str()) == 0;
  auto c = std::make_shared<Cloud>();
  c->name = "kitten";
  const auto file = dir / "data/points_3/kitten.xyz";
  if (ok)
    CGAL::IO::read_points(file.string(), std::back_inserter(c->pwn),
                          CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()));
  std::filesystem::remove_all(dir);
  if (c->pwn.empty()) return nullptr;
  for (const auto& p : c->pwn) c->points.push_back(p.first);
  c->diag = diagonal(c->points);
  return c;
}

std::shared_ptr<Cloud> cloud(const std::string& name) {
  static std::map<std::string, std::shared_ptr<Cloud>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  std::shared_ptr<Cloud> c;
  if (name == "kitten") c = make_kitten();
  else if (name == "superquadric_100k") c = make_superquadric(100000);
  else if (name == "superquadric_1M") c = make_superquadric(1000000);
  if (name != "kitten" || c) cache[name] = c; // keep a null kitten uncached: cheap to retry
  return c;
}

// ---------------------------------------------------------------------------
// The two pipelines

/// Fit + analysis + the closed surface of the finest level; `coarser`, when given,
/// receives the level J−1 surface of the same model (untimed use: the face count
/// nearest Poisson's).
template <class Tag>
Mesh ours(const Cloud& c, int* level = nullptr, Mesh* coarser = nullptr) {
  auto dome = SW::fit_geodesic_dome<Tag>(c.points);
  auto model = SW::make_multiresolution_model(dome, "spherical");
  SW::Icosahedral_hierarchy h(dome.level);
  Mesh m;
  SW::surface_from_facet_values(h, dome.level, model.level_points(dome.level), m);
  if (level) *level = dome.level;
  if (coarser && dome.level > 0) SW::surface_from_facet_values(h, dome.level - 1, model.level_points(dome.level - 1), *coarser);
  return m;
}

/// Jet normals + MST orientation; drops what MST cannot orient.
std::vector<Pwn> estimate_normals(const Cloud& c, std::size_t* dropped = nullptr) {
  std::vector<Pwn> p;
  p.reserve(c.points.size());
  for (const auto& q : c.points) p.emplace_back(q, Vector(0, 0, 0));
  const auto np = CGAL::parameters::point_map(Point_map()).normal_map(Normal_map());
  CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(p, 18, np);
  auto end = CGAL::mst_orient_normals(p, 18, np);
  if (dropped) *dropped = std::size_t(p.end() - end);
  p.erase(end, p.end());
  return p;
}

/// CGAL's documented use: spacing = average distance to the 6 nearest neighbors,
/// default angle / radius / distance criteria (20°, 30, 0.375).
Mesh poisson(const std::vector<Pwn>& p, bool* ok = nullptr) {
  Mesh m;
  const double spacing =
      CGAL::compute_average_spacing<CGAL::Sequential_tag>(p, 6, CGAL::parameters::point_map(Point_map()));
  const bool r = CGAL::poisson_surface_reconstruction_delaunay(p.begin(), p.end(), Point_map(), Normal_map(), m, spacing);
  if (ok) *ok = r;
  return m;
}

// ---------------------------------------------------------------------------
// Measures

struct Topology {
  std::size_t components = 0, faces = 0;
  bool closed = false, self_intersecting = false;
  long euler = 0; // V − E + F
};

Topology topology(Mesh& m) { // non-const: the component ids go in a property map
  Topology t;
  t.faces = m.number_of_faces();
  if (t.faces == 0) return t;
  auto fcc = m.add_property_map<Mesh::Face_index, std::size_t>("f:bench_cc").first;
  t.components = PMP::connected_components(m, fcc);
  m.remove_property_map(fcc);
  t.closed = CGAL::is_closed(m);
  t.euler = long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces());
  t.self_intersecting = PMP::does_self_intersect<CGAL::Parallel_if_available_tag>(m);
  return t;
}


struct Stat {
  double mean = 0, max = 0;
};

Stat summarise(const std::vector<double>& d, double unit) {
  Stat s;
  for (double x : d) s.mean += x, s.max = std::max(s.max, x);
  if (!d.empty()) s.mean /= double(d.size());
  s.mean /= unit;
  s.max /= unit;
  return s;
}

Stat points_to_mesh(const std::vector<Point>& pts, const Mesh& m, double unit) {
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
  if (m.number_of_faces() == 0) return {1e300, 1e300};
  Tree tree(faces(m).first, faces(m).second, m);
  tree.accelerate_distance_queries();
  std::vector<double> d;
  d.reserve(pts.size());
  for (const auto& p : pts) d.push_back(std::sqrt(CGAL::to_double(tree.squared_distance(p))));
  return summarise(d, unit);
}

Stat points_to_points(const std::vector<Point>& q, const std::vector<Point>& cloud, double unit) {
  using Traits = CGAL::Search_traits_3<K>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  Search::Tree tree(cloud.begin(), cloud.end());
  std::vector<double> d;
  d.reserve(q.size());
  for (const auto& p : q) {
    Search s(tree, p, 1);
    d.push_back(std::sqrt(CGAL::to_double(s.begin()->second)));
  }
  return summarise(d, unit);
}

/// Both directions of the error of surface `m` against the truth (synthetic) or the cloud (kitten).
struct Quality {
  Stat to_truth;   ///< surface samples → truth (synthetic) / → nearest input point (kitten)
  Stat from_truth; ///< truth samples → surface (synthetic) / input points → surface (kitten)
  Topology topo;
};

Quality quality(const Cloud& c, Mesh& m) {
  Quality q;
  q.topo = topology(m);
  const auto s = sw_bench::sample_mesh(m, c.truth_distance ? 100000 : 20000);
  if (c.truth_distance) {
    std::vector<double> d;
    d.reserve(s.size());
    for (const auto& p : s) d.push_back(c.truth_distance(p));
    q.to_truth = summarise(d, c.diag);
    q.from_truth = points_to_mesh(c.truth_samples, m, c.diag);
  } else {
    q.to_truth = points_to_points(s, c.points, c.diag);
    q.from_truth = points_to_mesh(c.points, m, c.diag);
  }
  return q;
}

// ---------------------------------------------------------------------------
// Results kept for the final summary (medians over repetitions)

struct Row {
  std::map<std::string, std::vector<double>> times; // per repetition
  std::map<std::string, Quality> quality;           // first repetition
  std::map<std::string, double> info;
};
std::map<std::string, Row>& rows() {
  static std::map<std::string, Row> r;
  return r;
}

void set_quality_counters(benchmark::State& state, const std::string& prefix, const Quality& q) {
  state.counters[prefix + "_err_mean"] = q.to_truth.mean;
  state.counters[prefix + "_err_max"] = q.to_truth.max;
  state.counters[prefix + "_cov_mean"] = q.from_truth.mean;
  state.counters[prefix + "_cov_max"] = q.from_truth.max;
  state.counters[prefix + "_components"] = double(q.topo.components);
  state.counters[prefix + "_closed"] = q.topo.closed;
  state.counters[prefix + "_euler"] = double(q.topo.euler);
}

// ---------------------------------------------------------------------------

void BM_fit_vs_poisson(benchmark::State& state, const std::string& name) {
  auto c = cloud(name);
  if (!c) {
    state.SkipWithError("kitten.xyz not found (install libcgal-demo)");
    return;
  }
  Row& row = rows()["fit_vs_poisson/" + name];
  for (auto _ : state) {
    auto t = Clock::now();
    int level = 0;
    Mesh m_ours = ours<CGAL::Parallel_if_available_tag>(*c, &level);
    const double t_ours = seconds_since(t);
    t = Clock::now();
    Mesh m_ours_1t = ours<CGAL::Sequential_tag>(*c);
    const double t_ours_1t = seconds_since(t);
    t = Clock::now();
    std::size_t dropped = 0;
    const auto est = estimate_normals(*c, &dropped);
    const double t_normals = seconds_since(t);
    t = Clock::now();
    bool ok1 = false, ok2 = false;
    Mesh m_p = poisson(c->pwn, &ok1);
    const double t_p = seconds_since(t);
    t = Clock::now();
    Mesh m_pe = poisson(est, &ok2);
    const double t_pe = seconds_since(t);
    state.SetIterationTime(t_ours);

    row.times["ours_s"].push_back(t_ours);
    row.times["ours_1t_s"].push_back(t_ours_1t);
    row.times["normals_s"].push_back(t_normals);
    row.times["poisson_s"].push_back(t_p);
    row.times["poisson_est_s"].push_back(t_pe);
    row.times["speedup"].push_back(t_p / t_ours);
    row.times["speedup_pipeline"].push_back((t_normals + t_pe) / t_ours);
    row.times["speedup_1t"].push_back(t_p / t_ours_1t);
    state.counters["ours_s"] = t_ours;
    state.counters["ours_1t_s"] = t_ours_1t;
    state.counters["normals_s"] = t_normals;
    state.counters["poisson_s"] = t_p;
    state.counters["poisson_est_s"] = t_pe;
    state.counters["speedup"] = t_p / t_ours;
    state.counters["speedup_pipeline"] = (t_normals + t_pe) / t_ours;
    state.counters["speedup_1t"] = t_p / t_ours_1t;
    if (row.quality.empty()) {
      row.quality["ours"] = quality(*c, m_ours);
      Mesh m_coarser;
      ours<CGAL::Parallel_if_available_tag>(*c, nullptr, &m_coarser);
      row.quality["ours_level_J-1"] = quality(*c, m_coarser);
      row.quality["poisson"] = quality(*c, m_p);
      row.quality["poisson_est"] = quality(*c, m_pe);
      row.info["points"] = double(c->points.size());
      row.info["level"] = level;
      row.info["faces_ours"] = double(m_ours.number_of_faces());
      row.info["dropped_by_mst"] = double(dropped);
      row.info["poisson_ok"] = ok1;
      row.info["poisson_est_ok"] = ok2;
    }
    state.counters["level"] = level;
    state.counters["mst_dropped"] = double(dropped);
    for (const auto& [k, q] : row.quality) set_quality_counters(state, k, q);
  }
}

/// Per-iteration times at the finest level, from the visitor's callbacks.
struct Iteration_timer : SW::Fit_visitor_base {
  int finest = 0;
  Clock::time_point last;
  std::vector<double> ms;
  void on_level_started(int level, std::size_t) {
    last = Clock::now();
    if (level == finest) ms.clear();
  }
  bool on_iteration(int level, int, double) {
    const auto now = Clock::now();
    if (level == finest) ms.push_back(1e3 * std::chrono::duration<double>(now - last).count());
    last = now;
    return true;
  }
};

void BM_matching_per_iteration(benchmark::State& state, const std::string& name) {
  auto c = cloud(name);
  const int J = SW::automatic_fit_level(c->points.size(), SW::Fitting_method::Surface_attraction);
  Row& row = rows()["matching/" + name];
  for (auto _ : state) {
    double per[2], total[2];
    int its[2];
    const auto t0 = Clock::now();
    for (int m = 0; m < 2; ++m) {
      const auto matching = m == 0 ? SW::Matching::Directional : SW::Matching::Euclidean;
      // Per iteration: a tolerance that never converges makes the finest level run
      // until the no-progress rule stops it (>= 8 iterations near the converged
      // state, where a fit spends its iterations), not just the 2-4 that suffice.
      Iteration_timer timer;
      timer.finest = J;
      SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(
          c->points, SWP::level(J).matching(matching).tolerance(1e-12).visitor(std::ref(timer)));
      per[m] = median(timer.ms);
      its[m] = int(timer.ms.size());
      // Whole fit with the defaults: what the matching costs in the end.
      const auto t1 = Clock::now();
      SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(c->points, SWP::level(J).matching(matching));
      total[m] = seconds_since(t1);
    }
    state.SetIterationTime(seconds_since(t0));
    row.times["directional_ms_per_it"].push_back(per[0]);
    row.times["euclidean_ms_per_it"].push_back(per[1]);
    row.times["ratio_per_it"].push_back(per[0] / per[1]);
    row.times["directional_fit_s"].push_back(total[0]);
    row.times["euclidean_fit_s"].push_back(total[1]);
    row.times["ratio_fit"].push_back(total[0] / total[1]);
    row.info["level"] = J;
    row.info["directional_timed_its"] = its[0];
    row.info["euclidean_timed_its"] = its[1];
    state.counters["level"] = J;
    state.counters["directional_ms_per_it"] = per[0];
    state.counters["euclidean_ms_per_it"] = per[1];
    state.counters["ratio_per_it"] = per[0] / per[1];
    state.counters["directional_fit_s"] = total[0];
    state.counters["euclidean_fit_s"] = total[1];
    state.counters["ratio_fit"] = total[0] / total[1];
    state.counters["timed_its"] = its[0];
  }
}

void BM_coarse_to_fine(benchmark::State& state, const std::string& name) {
  auto c = cloud(name);
  if (!c) {
    state.SkipWithError("kitten.xyz not found (install libcgal-demo)");
    return;
  }
  const int J = SW::automatic_fit_level(c->points.size(), SW::Fitting_method::Surface_attraction);
  Row& row = rows()["coarse_to_fine/" + name];
  SW::Icosahedral_hierarchy h(J);
  for (auto _ : state) {
    double t[2];
    int its[2];
    Mesh mesh[2];
    const auto t0 = Clock::now();
    for (int m = 0; m < 2; ++m) {
      const auto t1 = Clock::now();
      auto dome = SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(c->points,
                                                                        SWP::level(J).coarse_to_fine(m == 0));
      t[m] = seconds_since(t1);
      its[m] = 0;
      for (const auto& r : dome.history) its[m] += r.iterations;
      SW::surface_from_facet_values(h, J, dome.nodes, mesh[m]);
    }
    state.SetIterationTime(seconds_since(t0));
    row.times["c2f_s"].push_back(t[0]);
    row.times["direct_s"].push_back(t[1]);
    row.times["speedup"].push_back(t[1] / t[0]);
    if (row.quality.empty()) {
      row.quality["c2f"] = quality(*c, mesh[0]);
      row.quality["direct"] = quality(*c, mesh[1]);
      row.info["level"] = J;
      row.info["c2f_its"] = its[0];
      row.info["direct_its"] = its[1];
    }
    state.counters["c2f_s"] = t[0];
    state.counters["direct_s"] = t[1];
    state.counters["speedup"] = t[1] / t[0];
    state.counters["c2f_its"] = its[0];
    state.counters["direct_its"] = its[1];
    for (const auto& [k, q] : row.quality) set_quality_counters(state, k, q);
  }
}

void print_summary() {
  std::printf("\n## Summary (medians over repetitions; errors relative to the bounding-box diagonal)\n");
  for (const auto& [name, row] : rows()) {
    std::printf("\n### %s\n", name.c_str());
    for (const auto& [k, v] : row.info) std::printf("- %s: %g\n", k.c_str(), v);
    std::printf("\n| timing | median | min | max | runs |\n|---|---|---|---|---|\n");
    for (const auto& [k, v] : row.times)
      std::printf("| %s | %.4g | %.4g | %.4g | %zu |\n", k.c_str(), median(v), *std::min_element(v.begin(), v.end()),
                  *std::max_element(v.begin(), v.end()), v.size());
    if (row.quality.empty()) continue;
    std::printf("\n| surface | surface→truth mean | max | truth→surface mean | max | components | closed | "
                "χ | self-intersects | faces |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& [k, q] : row.quality)
      std::printf("| %s | %.2e | %.2e | %.2e | %.2e | %zu | %s | %ld | %s | %zu |\n", k.c_str(), q.to_truth.mean,
                  q.to_truth.max, q.from_truth.mean, q.from_truth.max, q.topo.components, q.topo.closed ? "yes" : "no",
                  q.topo.euler, q.topo.self_intersecting ? "yes" : "no", q.topo.faces);
  }
}

} // namespace

int main(int argc, char** argv) {
  // The 1M cloud is opt-in: without an explicit filter, exclude it.
  std::vector<char*> args(argv, argv + argc);
  bool has_filter = false;
  for (int i = 1; i < argc; ++i) has_filter |= std::string(argv[i]).rfind("--benchmark_filter", 0) == 0;
  static char default_filter[] = "--benchmark_filter=-1M";
  if (!has_filter) args.push_back(default_filter);
  int n = int(args.size());

  for (const std::string name : {"kitten", "superquadric_100k", "superquadric_1M"}) {
    const bool big = name.find("1M") != std::string::npos;
    benchmark::RegisterBenchmark(("BM_fit_vs_poisson/" + name).c_str(), BM_fit_vs_poisson, name)
        ->UseManualTime()
        ->Unit(benchmark::kSecond)
        ->Iterations(1)
        ->Repetitions(big ? 1 : 5);
  }
  for (const std::string name : {"superquadric_100k", "superquadric_1M"}) {
    const bool big = name.find("1M") != std::string::npos;
    benchmark::RegisterBenchmark(("BM_matching_per_iteration/" + name).c_str(), BM_matching_per_iteration, name)
        ->UseManualTime()
        ->Unit(benchmark::kSecond)
        ->Iterations(1)
        ->Repetitions(big ? 1 : 5);
    benchmark::RegisterBenchmark(("BM_coarse_to_fine/" + name).c_str(), BM_coarse_to_fine, name)
        ->UseManualTime()
        ->Unit(benchmark::kSecond)
        ->Iterations(1)
        ->Repetitions(big ? 1 : 5);
  }
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_summary();
  return 0;
}
