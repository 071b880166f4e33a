// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bench_simplify.cpp
/// \brief Selective fusion (paper §6.2, selective_fusion.h) against CGAL's
/// `Surface_mesh_simplification::edge_collapse` with Lindstrom–Turk cost and
/// placement, at the same face count, in the same run (issue 4 §2).
///
/// Clouds: a box (flat sides, sharp edges), an ellipsoid, the vase (synthetic,
/// 4 points per node, level 6: 81,920 facets) and CGAL's kitten.xyz (real scan,
/// 5,210 points, level 5: 20,480 facets; skipped when libcgal-demo's archive is
/// missing). Each model is fitted once (untimed); its level-J surface is the
/// full-resolution surface.
///
/// Per cloud and per mode (face budgets F/4, F/16, F/64, and threshold 0.01):
/// - `BM_fusion/<cloud>/<mode>`: from the model to the crack-free surface:
///   rugosity of every level (syntheses included), fusion, vertex placement,
///   the `Surface_mesh`. Offset placement (the default).
/// - `BM_edge_collapse/<cloud>/<mode>`: LT edge collapse of a copy of the
///   full-resolution surface (the copy is not timed) down to the face count the
///   fusion produced (`Count_stop_predicate` counts edges: stop below 3F/2 + 1).
/// - `BM_fusion_collapse/<cloud>/<mode>` (budgets only): `fusion_edge_collapse`
///   (fusion_edge_collapse.h, defaults) from the model to the same count.
/// Times in the table are the thread's CPU time per run (robust to a loaded
/// machine; both methods are single-threaded); Google Benchmark's own columns are
/// wall and process CPU time.
/// Counters, from the first iteration (both methods are deterministic):
/// `faces`; `haus` and `mean`: symmetric Hausdorff and mean distance to the
/// full-resolution surface (200,000 uniform samples plus the vertices on each
/// side, AABB trees), `cloud_max` / `cloud_mean`: input points → surface; all
/// divided by the cloud's bounding-box diagonal; `selfint` = 1 when
/// `PMP::does_self_intersect`. A markdown table with the ratios is printed at
/// the end, then two untimed tables: the prefusion factor of `fusion_edge_collapse`
/// (2, 4, 8, 16), and an ablation (ranking measure × vertex placement).
///
/// \code
///   ./bin/bench_simplify                           # everything (~7 min on 2 cores)
///   ./bin/bench_simplify --benchmark_filter=box    # one cloud
/// \endcode
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/internal/platform.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/fusion_edge_collapse.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/selective_fusion.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <benchmark/benchmark.h>

#include "bench_support.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace SY = CGAL::Spherical_wavelet::synthetic;
namespace SWP = CGAL::Spherical_wavelet::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Model = SW::Multiresolution_model<K>;

namespace {

struct Case {
  std::string name;
  std::vector<Point> cloud;
  double diag = 1;
  Model model;
  std::unique_ptr<SW::Icosahedral_hierarchy> h;
  Mesh full;
};

double diagonal(const std::vector<Point>& p) { return SY::internal::bounding_box_diagonal(p); }

std::vector<Point> kitten_points() {
  const std::string archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
  std::vector<Point> pts;
  if (!std::filesystem::exists(archive)) return pts;
  const auto dir = std::filesystem::temp_directory_path() / ("sw_bench_simplify_" + std::to_string(CGAL::Spherical_wavelet::internal::process_id()));
  std::filesystem::create_directories(dir);
  const std::string cmd = "tar -xzf " + archive + " -C " + dir.string() + " data/points_3/kitten.xyz 2>/dev/null";
  if (std::system(cmd.c_str()) == 0) CGAL::IO::read_points((dir / "data/points_3/kitten.xyz").string(), std::back_inserter(pts));
  std::filesystem::remove_all(dir);
  return pts;
}

std::map<std::string, std::unique_ptr<Case>> cache; // the clouds fitted in this run

const Case* get_case(const std::string& name) {
  auto it = cache.find(name);
  if (it != cache.end()) return it->second.get();
  auto c = std::make_unique<Case>();
  c->name = name;
  int J = 6;
  if (name == "box") c->cloud = SY::Box<K>(1.0, 0.6, 0.4).sample(4 * SW::number_of_facets(J), 5).points;
  else if (name == "ellipsoid") c->cloud = SY::Ellipsoid<K>(1.0, 0.6, 0.3).sample(4 * SW::number_of_facets(J), 5).points;
  else if (name == "vase") c->cloud = SY::Surface_of_revolution<K>::vase().sample(4 * SW::number_of_facets(J), 5).points;
  else if (name == "kitten") {
    c->cloud = kitten_points();
    J = 5;
  }
  if (c->cloud.empty()) {
    cache[name] = nullptr;
    return nullptr;
  }
  c->diag = diagonal(c->cloud);
  const auto dome = SW::fit_geodesic_dome(c->cloud, SWP::level(J));
  c->model = SW::make_multiresolution_model(dome, "spherical");
  c->h.reset(new SW::Icosahedral_hierarchy(J));
  SW::surface_from_facet_values(*c->h, J, c->model.level_points(J), c->full);
  return (cache[name] = std::move(c)).get();
}


using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

/// n uniform points on the mesh (area-weighted), fixed seed, plus its vertices.
std::vector<Point> samples(const Mesh& m, std::size_t n) {
  std::vector<Point> out;
  for (auto v : m.vertices()) out.push_back(m.point(v));
  const std::vector<Point> s = sw_bench::sample_mesh(m, n);
  out.insert(out.end(), s.begin(), s.end());
  return out;
}

struct Errors {
  double haus = 0, mean = 0, cloud_max = 0, cloud_mean = 0;
  bool self = false;
};

void one_way(const std::vector<Point>& from, const Mesh& to, double& mx, double& mean) {
  Tree t(faces(to).first, faces(to).second, to);
  t.accelerate_distance_queries();
  mx = 0;
  mean = 0;
  for (const auto& p : from) {
    const double d = std::sqrt(CGAL::to_double(t.squared_distance(p)));
    mx = std::max(mx, d);
    mean += d;
  }
  mean /= double(from.size());
}

Errors errors(const Case& c, const Mesh& s) {
  static std::map<const Case*, std::vector<Point>> full_samples;
  auto& fs = full_samples[&c];
  if (fs.empty()) fs = samples(c.full, 200000);
  Errors e;
  double m1, a1, m2, a2;
  one_way(fs, s, m1, a1);
  one_way(samples(s, 200000), c.full, m2, a2);
  e.haus = std::max(m1, m2) / c.diag;
  e.mean = 0.5 * (a1 + a2) / c.diag;
  one_way(c.cloud, s, e.cloud_max, e.cloud_mean);
  e.cloud_max /= c.diag;
  e.cloud_mean /= c.diag;
  e.self = PMP::does_self_intersect(s);
  return e;
}

/// A mode: a face budget (> 0) or the threshold 0.01 (0).
SW::Adaptive_facets fuse(const Case& c, std::size_t budget) {
  return budget ? SW::selective_fusion(c.model, *c.h, SWP::target_faces(budget))
                : SW::selective_fusion(c.model, *c.h, SWP::threshold(0.01));
}

struct Row {
  std::string cloud, mode, method;
  std::size_t faces = 0;
  double seconds = 0;
  Errors e;
};
std::vector<Row> rows; // one per benchmark, in run order (Google Benchmark calls a function several times)

void record(const Row& r) {
  for (auto& x : rows)
    if (x.cloud == r.cloud && x.mode == r.mode && x.method == r.method) {
      x.seconds = r.seconds; // the last call has the most iterations
      return;
    }
  rows.push_back(r);
}

/// The errors of a benchmark's output, computed on its first call only.
const Errors& errors_once(const Case& c, const std::string& key, const Mesh& s) {
  static std::map<std::string, Errors> cache;
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, errors(c, s)).first;
  return it->second;
}
std::map<std::string, std::size_t> fusion_faces; // cloud/mode → faces, for edge collapse

void set_counters(benchmark::State& state, const Row& r) {
  state.counters["faces"] = double(r.faces);
  state.counters["haus"] = r.e.haus;
  state.counters["mean"] = r.e.mean;
  state.counters["cloud_max"] = r.e.cloud_max;
  state.counters["cloud_mean"] = r.e.cloud_mean;
  state.counters["selfint"] = r.e.self;
}

/// Runs `make(m)` once per benchmark iteration on a mesh `prepare(m)` set up
/// untimed, timing `make` by the thread's CPU clock; records the row of the first
/// iteration's output (both methods are deterministic).
template <class Prepare, class Make>
Row timed_row(benchmark::State& state, const Case& c, const std::string& mode, const std::string& method,
              Prepare prepare, Make make) {
  Mesh s;
  double total = 0;
  std::size_t n = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Mesh m;
    prepare(m);
    state.ResumeTiming();
    const double t0 = sw_bench::thread_seconds();
    make(m);
    benchmark::DoNotOptimize(m.number_of_faces());
    total += sw_bench::thread_seconds() - t0;
    if (++n == 1) {
      m.collect_garbage();
      s = std::move(m);
    }
  }
  Row r{c.name, mode, method, s.number_of_faces(), total / double(n),
        errors_once(c, method + "/" + c.name + "/" + mode, s)};
  set_counters(state, r);
  record(r);
  return r;
}

/// The face count fusion produced for (cloud, mode): recorded by BM_fusion, or
/// computed (untimed) when that benchmark was filtered out.
std::size_t fusion_target(const Case& c, std::size_t budget, const std::string& mode) {
  const auto it = fusion_faces.find(c.name + "/" + mode);
  if (it != fusion_faces.end()) return it->second;
  Mesh m;
  SW::adaptive_surface(c.model, *c.h, fuse(c, budget), m);
  return fusion_faces[c.name + "/" + mode] = m.number_of_faces();
}

void BM_fusion(benchmark::State& state, std::string cloud, std::size_t budget, std::string mode) {
  const Case* c = get_case(cloud);
  if (!c) return state.SkipWithError("cloud not available");
  const Row r = timed_row(state, *c, mode, "fusion", [](Mesh&) {},
                          [&](Mesh& m) { SW::adaptive_surface(c->model, *c->h, fuse(*c, budget), m); });
  fusion_faces[cloud + "/" + mode] = r.faces;
}

void BM_edge_collapse(benchmark::State& state, std::string cloud, std::size_t budget, std::string mode) {
  const Case* c = get_case(cloud);
  if (!c) return state.SkipWithError("cloud not available");
  const std::size_t target = fusion_target(*c, budget, mode);
  timed_row(state, *c, mode, "edge collapse", [&](Mesh& m) { m = c->full; }, // the copy is not timed
            [&](Mesh& m) {
              SMS::Count_stop_predicate<Mesh> stop(3 * target / 2 + 1); // E < 3F/2 + 1: at most `target` faces
              SMS::edge_collapse(m, stop,
                                 CGAL::parameters::get_cost(SMS::LindstromTurk_cost<Mesh>())
                                     .get_placement(SMS::LindstromTurk_placement<Mesh>()));
            });
}

void BM_fusion_collapse(benchmark::State& state, std::string cloud, std::size_t budget, std::string mode) {
  const Case* c = get_case(cloud);
  if (!c) return state.SkipWithError("cloud not available");
  const std::size_t target = fusion_target(*c, budget, mode);
  timed_row(state, *c, mode, "fusion+collapse", [](Mesh&) {},
            [&](Mesh& m) { SW::fusion_edge_collapse(c->model, *c->h, target, m); });
}

void print_table() {
  if (rows.empty()) return;
  std::printf("\n| cloud | mode | method | faces | CPU ms | Hausdorff | mean | cloud max | cloud mean | self-int. |\n"
              "|---|---|---|---:|---:|---:|---:|---:|---:|:-:|\n");
  for (const auto& r : rows)
    std::printf("| %s | %s | %s | %zu | %.1f | %.2e | %.2e | %.2e | %.2e | %s |\n", r.cloud.c_str(), r.mode.c_str(),
                r.method.c_str(), r.faces, 1e3 * r.seconds, r.e.haus, r.e.mean, r.e.cloud_max, r.e.cloud_mean,
                r.e.self ? "yes" : "no");
  std::printf("\nfusion / edge collapse (error ratios; speed-up = edge collapse time / fusion time):\n\n"
              "| cloud | mode | faces | speed-up | Hausdorff | mean | cloud max | cloud mean |\n"
              "|---|---|---:|---:|---:|---:|---:|---:|\n");
  for (const char* method : {"fusion", "fusion+collapse"}) {
    if (std::string(method) != "fusion")
      std::printf("\n%s / edge collapse:\n\n"
                  "| cloud | mode | faces | speed-up | Hausdorff | mean | cloud max | cloud mean |\n"
                  "|---|---|---:|---:|---:|---:|---:|---:|\n",
                  method);
    for (const auto& f : rows) {
      if (f.method != method) continue;
      for (const auto& e : rows)
        if (e.method == "edge collapse" && e.cloud == f.cloud && e.mode == f.mode)
          std::printf("| %s | %s | %zu | %.1f× | %.2f | %.2f | %.2f | %.2f |\n", f.cloud.c_str(), f.mode.c_str(),
                      f.faces, e.seconds / f.seconds, f.e.haus / e.e.haus, f.e.mean / e.e.mean,
                      f.e.cloud_max / e.e.cloud_max, f.e.cloud_mean / e.e.cloud_mean);
    }
  }
}

/// Untimed: ranking measure × vertex placement at the budgets F/4, F/16, F/64, for
/// every cloud this run fitted (the choices behind selective_fusion.h's defaults).
void print_ablation() {
  bool header = false;
  for (const std::string cloud : {"box", "ellipsoid", "vase", "kitten"}) {
    auto it = cache.find(cloud);
    if (it == cache.end() || !it->second) continue;
    const Case& c = *it->second;
    if (!header) {
      std::printf("\nablation (errors relative to the diagonal):\n\n"
                  "| cloud | budget | ranking | placement | faces | Hausdorff | mean | cloud mean |\n"
                  "|---|---|---|---|---:|---:|---:|---:|\n");
      header = true;
    }
    const int J = c.model.finest_level();
    for (const std::size_t div : {4, 16, 64})
      for (auto measure : {SW::Rugosity_measure::deviation, SW::Rugosity_measure::area_error,
                           SW::Rugosity_measure::absolute, SW::Rugosity_measure::relative}) {
        const auto r = SW::rugosity_levels(c.model, *c.h, measure);
        const auto a = SW::selective_fusion(*c.h, J, r, SWP::target_faces(SW::number_of_facets(J) / div));
        for (auto placement : {SW::Vertex_placement::least_squares, SW::Vertex_placement::offset,
                               SW::Vertex_placement::finest_level}) {
          if (div != 16 && placement == SW::Vertex_placement::finest_level) continue;
          Mesh m;
          SW::adaptive_surface(c.model, *c.h, a, m, SW::parameters::vertex_placement(placement));
          const Errors e = errors(c, m);
          std::printf("| %s | F/%zu | %s | %s | %zu | %.2e | %.2e | %.2e |\n", cloud.c_str(), div,
                      measure == SW::Rugosity_measure::deviation    ? "deviation"
                      : measure == SW::Rugosity_measure::area_error ? "area_error"
                      : measure == SW::Rugosity_measure::absolute   ? "absolute"
                                                                  : "relative",
                      placement == SW::Vertex_placement::offset          ? "offset"
                      : placement == SW::Vertex_placement::least_squares ? "least_squares"
                                                                         : "finest_level",
                      std::size_t(m.number_of_faces()), e.haus, e.mean, e.cloud_mean);
        }
      }
  }
}

/// Untimed: `fusion_edge_collapse` with prefusion factors 2, 4, 8, 16 at every
/// budget whose edge-collapse row ran: error ratios to edge collapse, and the work
/// ratio (edges collapsed / edge collapse's, the bulk of the time).
void print_prefusion_sweep() {
  bool header = false;
  for (const auto& e : rows) {
    if (e.method != "edge collapse" || e.mode.rfind("F/", 0) != 0) continue;
    const Case& c = *cache.at(e.cloud);
    const std::size_t lt_edges = (SW::number_of_facets(c.model.finest_level()) - e.faces) * 3 / 2;
    if (!header) {
      std::printf("\nprefusion sweep (fusion to min(k N, (N + F)/2), then edge collapse; ratios to edge collapse):\n\n"
                  "| cloud | budget | k | fused | collapsed edges / edge collapse's | Hausdorff | mean | cloud mean | self-int. |\n"
                  "|---|---|---:|---:|---:|---:|---:|---:|:-:|\n");
      header = true;
    }
    for (const double k : {2.0, 4.0, 8.0, 16.0}) {
      Mesh m;
      const auto r = SW::fusion_edge_collapse(c.model, *c.h, e.faces, m, SWP::prefusion_factor(k));
      const Errors x = errors(c, m);
      std::printf("| %s | %s | %g | %zu | %.2f | %.2f | %.2f | %.2f | %s |\n", e.cloud.c_str(), e.mode.c_str(), k,
                  r.fused_faces, double(r.collapsed_edges) / double(lt_edges), x.haus / e.e.haus, x.mean / e.e.mean,
                  x.cloud_mean / e.e.cloud_mean, x.self ? "yes" : "no");
    }
  }
}

} // namespace

int main(int argc, char** argv) {
  for (const std::string cloud : {"box", "ellipsoid", "vase", "kitten"}) {
    const std::size_t F = SW::number_of_facets(cloud == "kitten" ? 5 : 6);
    const std::vector<std::pair<std::size_t, std::string>> modes = {
        {F / 4, "F/4"}, {F / 16, "F/16"}, {F / 64, "F/64"}, {0, "T=0.01"}};
    for (const auto& [budget, mode] : modes) {
      benchmark::RegisterBenchmark(("BM_fusion/" + cloud + "/" + mode).c_str(), BM_fusion, cloud, budget, mode)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.5);
      benchmark::RegisterBenchmark(("BM_edge_collapse/" + cloud + "/" + mode).c_str(), BM_edge_collapse, cloud, budget,
                                   mode)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
      if (budget)
        benchmark::RegisterBenchmark(("BM_fusion_collapse/" + cloud + "/" + mode).c_str(), BM_fusion_collapse, cloud,
                                     budget, mode)
            ->Unit(benchmark::kMillisecond)
            ->Iterations(3);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_table();
  print_prefusion_sweep();
  print_ablation();
  return 0;
}
