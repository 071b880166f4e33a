// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bench_denoise.cpp
/// \brief Denoising compared (issue 4 §1): on the same noisy cloud, in the same run,
/// - CGAL `jet_smooth_point_set` or `bilateral_smooth_point_set` on the points,
///   then the same fit (`fit_geodesic_dome`, automatic level), against
/// - the fit of the noisy points, then wavelet filtering of the model (denoise.h):
///   zero level J−1, zero levels J−2 and J−1 (paper §6.1), automatic threshold
///   hard and soft; and jet smoothing followed by the automatic threshold.
///
/// Clouds: a vase with known truth (50,000 points, true normals) with Gaussian
/// noise σ = 0.5 % of the bounding-box diagonal, the same vase with 1 % spikes as
/// well, and CGAL's kitten (data/points_3/kitten.xyz of libcgal-demo's data set,
/// 5,210 points, skipped when absent) with the same Gaussian noise; for the
/// kitten the normals bilateral smoothing needs are estimated from the noisy
/// points (`jet_estimate_normals` + `mst_orient_normals`, timed as smoothing).
///
/// Error (counter `err`): mean distance from the vertices of the level-J closed
/// surface to the truth, divided by the bounding radius (vase) or the bounding-box
/// diagonal (kitten). Truth: the vase's exact distance; for the kitten, the
/// distance to the tangent plane of the nearest clean point (the file's normals).
/// Counters `smooth_s`, `fit_s`, `filter_ms` split the time of one pipeline run;
/// the benchmark's own time is the whole run (smoothing + fit + model + filter).
///
/// Run (see benchmark/README.md, section "Denoising"):
/// \code
///   ./bin/bench_denoise --benchmark_counters_tabular=true
/// \endcode
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/denoise.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace SY = CGAL::Spherical_wavelet::synthetic;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Model = SW::Multiresolution_model<K>;
using Point_with_normal = std::pair<Point, Vector>;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr unsigned int kNeighbors = 24; // k of jet and bilateral smoothing (CGAL's examples use 24)
constexpr int kBilateralIterations = 3;  // CGAL's example iterates 3 times
constexpr double kNoise = 0.005;         // σ, fraction of the bounding-box diagonal

struct Dataset {
  std::string name;
  std::vector<Point_with_normal> noisy; // normals: true ones, or none (estimated)
  bool estimate_normals = false;
  std::function<double(const Point&)> truth; // distance to the true surface
  double scale = 1;                           // errors are divided by it
};

/// Distance to the tangent plane of the nearest clean point (kitten's truth);
/// brute force: 5,210 points times the few thousand vertices of a kitten fit.
class Plane_truth {
public:
  Plane_truth(const std::vector<Point>& p, const std::vector<Vector>& n) : points_(p) {
    for (const Vector& v : n) normals_.push_back(v / std::sqrt(v.squared_length()));
  }
  double operator()(const Point& v) const {
    std::size_t best = 0;
    double bd = CGAL::squared_distance(v, points_[0]);
    for (std::size_t i = 1; i < points_.size(); ++i) {
      const double d = CGAL::squared_distance(v, points_[i]);
      if (d < bd) bd = d, best = i;
    }
    return std::abs((v - points_[best]) * normals_[best]);
  }

private:
  std::vector<Point> points_;
  std::vector<Vector> normals_;
};

std::vector<Point_with_normal> with_normals(const SW::Point_cloud<K>& c) {
  std::vector<Point_with_normal> r(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) r[i] = {c.points[i], c.has_normals() ? c.normals[i] : Vector(0, 0, 0)};
  return r;
}

const Dataset& vase(bool spikes) {
  static std::unique_ptr<Dataset> d[2];
  if (!d[spikes]) {
    auto s = std::make_shared<SY::Surface_of_revolution<K>>(SY::Surface_of_revolution<K>::vase());
    auto c = s->sample(50000, 21);
    if (spikes) SY::add_spikes(c, 0.01, 0.05, 23);
    SY::add_gaussian_noise(c, kNoise, 22);
    d[spikes].reset(new Dataset);
    d[spikes]->name = spikes ? "vase+spikes" : "vase";
    d[spikes]->noisy = with_normals(c);
    d[spikes]->truth = [s](const Point& p) { return s->distance(p); };
    d[spikes]->scale = s->bounding_radius();
  }
  return *d[spikes];
}

/// CGAL's kitten, extracted once from libcgal-demo's data set; null when absent.
const Dataset* kitten() {
  static std::unique_ptr<Dataset> d;
  static bool tried = false;
  if (tried) return d.get();
  tried = true;
  const char* archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!std::filesystem::exists(archive)) return nullptr;
  const auto dir = std::filesystem::temp_directory_path() / "sw_bench_denoise";
  std::filesystem::create_directories(dir);
  const std::string cmd = std::string("tar xzf ") + archive + " -C " + dir.string() + " data/points_3/kitten.xyz";
  if (std::system(cmd.c_str()) != 0) return nullptr;
  std::ifstream in(dir / "data/points_3/kitten.xyz");
  std::vector<Point> p;
  std::vector<Vector> n;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream is(line);
    double x, y, z, a, b, c;
    if (is >> x >> y >> z >> a >> b >> c) {
      p.emplace_back(x, y, z);
      n.emplace_back(a, b, c);
    }
  }
  if (p.size() < 1000) return nullptr;
  SW::Point_cloud<K> c;
  c.points = p;
  const double diag = SY::internal::bounding_box_diagonal(p);
  SY::add_gaussian_noise(c, kNoise, 31);
  d.reset(new Dataset);
  d->name = "kitten";
  d->noisy = with_normals(c); // no normals: estimated, as a user would
  d->estimate_normals = true;
  auto truth = std::make_shared<Plane_truth>(p, n);
  d->truth = [truth](const Point& v) { return (*truth)(v); };
  d->scale = diag;
  return d.get();
}

enum class Method { fit, jet, bilateral, zero1, zero2, auto_hard, auto_soft, jet_auto };

const char* name(Method m) {
  switch (m) {
  case Method::fit: return "fit";
  case Method::jet: return "jet+fit";
  case Method::bilateral: return "bilateral+fit";
  case Method::zero1: return "fit+zero_J-1";
  case Method::zero2: return "fit+zero_J-2,J-1";
  case Method::auto_hard: return "fit+auto_hard";
  case Method::auto_soft: return "fit+auto_soft";
  case Method::jet_auto: return "jet+fit+auto_hard";
  }
  return "?";
}

double surface_error(const Dataset& d, const Model& m) {
  const int J = m.finest_level();
  const SW::Icosahedral_hierarchy h(J);
  const auto V = SW::surface_vertices_from_facet_values(h, J, m.level_points(J));
  double s = 0;
  for (const auto& v : V) s += d.truth(Point(v[0], v[1], v[2]));
  return s / double(V.size()) / d.scale;
}

void BM_denoise(benchmark::State& state, const Dataset* d, Method method) {
  Model model;
  double smooth_s = 0, fit_s = 0, filter_s = 0, smoothed_err = 0;
  for (auto _ : state) {
    std::vector<Point_with_normal> pts = d->noisy;
    const auto pmap = CGAL::First_of_pair_property_map<Point_with_normal>();
    const auto nmap = CGAL::Second_of_pair_property_map<Point_with_normal>();
    auto t = Clock::now();
    if (method == Method::jet || method == Method::jet_auto) {
      CGAL::jet_smooth_point_set<CGAL::Sequential_tag>(pts, kNeighbors, CGAL::parameters::point_map(pmap));
    } else if (method == Method::bilateral) {
      if (d->estimate_normals) {
        CGAL::jet_estimate_normals<CGAL::Sequential_tag>(pts, kNeighbors,
                                                         CGAL::parameters::point_map(pmap).normal_map(nmap));
        CGAL::mst_orient_normals(pts, kNeighbors, CGAL::parameters::point_map(pmap).normal_map(nmap));
      }
      for (int i = 0; i < kBilateralIterations; ++i)
        CGAL::bilateral_smooth_point_set<CGAL::Sequential_tag>(pts, kNeighbors,
                                                               CGAL::parameters::point_map(pmap).normal_map(nmap));
    }
    smooth_s = seconds_since(t);
    std::vector<Point> xyz(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) xyz[i] = pts[i].first;
    t = Clock::now();
    const auto dome = SW::fit_geodesic_dome(xyz);
    model = SW::make_multiresolution_model(dome, "spherical");
    fit_s = seconds_since(t);
    t = Clock::now();
    const int J = model.finest_level();
    switch (method) {
    case Method::zero1: SW::zero_detail_levels(model, {J - 1}); break;
    case Method::zero2: SW::zero_detail_levels(model, {J - 2, J - 1}); break;
    case Method::auto_hard:
    case Method::jet_auto: SW::denoise(model, SWP::threshold(SW::Universal_threshold())); break;
    case Method::auto_soft: SW::denoise(model, SWP::threshold(SW::Universal_threshold()).soft_threshold(true)); break;
    default: break;
    }
    filter_s = seconds_since(t);
    state.PauseTiming();
    smoothed_err = 0;
    for (const Point& p : xyz) smoothed_err += d->truth(p);
    smoothed_err /= double(xyz.size()) * d->scale;
    state.ResumeTiming();
  }
  state.counters["err"] = surface_error(*d, model);
  state.counters["points_err"] = smoothed_err; // the (smoothed) points' own error
  state.counters["J"] = model.finest_level();
  state.counters["smooth_s"] = smooth_s;
  state.counters["fit_s"] = fit_s;
  state.counters["filter_ms"] = 1e3 * filter_s;
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<const Dataset*> sets = {&vase(false), &vase(true)};
  if (const Dataset* k = kitten()) sets.push_back(k);
  else std::fprintf(stderr, "bench_denoise: CGAL's data set not found (apt-get install libcgal-demo): no kitten\n");
  for (const Dataset* d : sets)
    for (Method m : {Method::fit, Method::jet, Method::bilateral, Method::zero1, Method::zero2, Method::auto_hard,
                     Method::auto_soft, Method::jet_auto})
      benchmark::RegisterBenchmark(("BM_denoise/" + d->name + "/" + name(m)).c_str(), BM_denoise, d, m)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
