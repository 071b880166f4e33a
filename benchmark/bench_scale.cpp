// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bench_scale.cpp
/// \brief Scale of the fit: time and peak memory of `fit_geodesic_dome`, of the
/// model's analysis and of `compute_fit_report`, by point count, level and thread
/// count, against the memory guard's estimate (`fit_memory_needed`).
///
/// The cloud is `Capsule_union::l_shape()` (a bent limb: not star-shaped),
/// sampled uniformly with a fixed seed before the timing. One benchmark a
/// process: the peak resident set (`getrusage`) is the process's, so
/// `benchmark/scale.sh` runs each row with its own `--benchmark_filter`.
///
/// Counters: `level`, `nodes`, `fit_s`, `model_s` (analysis, eqs 12-17),
/// `report_s`, `report_ratio` = report_s / fit_s, the same in CPU seconds of
/// the process (`fit_cpu_s`, `report_cpu_s`, `report_cpu_ratio`: robust to other
/// load on the machine), `estimate_MiB` =
/// `fit_memory_needed(level, n)`, `peak_MiB` (whole process, cloud included) and
/// `peak_over_estimate`.
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/fit_report.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>

#include <CGAL/Simple_cartesian.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include <sys/resource.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace {

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// User + system CPU seconds of the process so far (all threads): unlike the
/// wall clock, not inflated when other processes share the cores.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0; // kilobytes on Linux
}

/// range(0): points; range(1): level (-1: automatic); range(2): threads.
void BM_scale(benchmark::State& state) {
  const std::size_t n = std::size_t(state.range(0));
  const int threads = int(state.range(2));
#ifdef CGAL_LINKED_WITH_TBB
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
#else
  if (threads > 1) {
    state.SkipWithError("built without TBB");
    return;
  }
#endif
  const auto cloud = SW::synthetic::Capsule_union<K>::l_shape().sample(n, 11);
  const int J = state.range(1) >= 0 ? int(state.range(1))
                                    : SW::automatic_fit_level(n, SW::Fitting_method::Surface_attraction);
  double fit_s = 0, model_s = 0, report_s = 0, fit_cpu = 0, report_cpu = 0;
  std::size_t nodes = 0;
  for (auto _ : state) {
    auto t = std::chrono::steady_clock::now();
    double c = cpu_seconds();
    const auto dome = SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(cloud.points, SWP::level(J));
    fit_s += seconds_since(t);
    fit_cpu += cpu_seconds() - c;
    nodes = dome.nodes.size();
    t = std::chrono::steady_clock::now();
    const auto model = SW::make_multiresolution_model(dome, "spherical");
    model_s += seconds_since(t);
    t = std::chrono::steady_clock::now();
    c = cpu_seconds();
    const SW::Fit_report r = SW::compute_fit_report(model, cloud.points);
    report_s += seconds_since(t);
    report_cpu += cpu_seconds() - c;
    benchmark::DoNotOptimize(r.levels.data());
  }
  const double it = double(state.iterations());
  const double estimate = double(SW::fit_memory_needed(J, n)) / double(1 << 20);
  state.counters["level"] = J;
  state.counters["nodes"] = double(nodes);
  state.counters["fit_s"] = fit_s / it;
  state.counters["model_s"] = model_s / it;
  state.counters["report_s"] = report_s / it;
  state.counters["report_ratio"] = report_s / fit_s;
  state.counters["fit_cpu_s"] = fit_cpu / it;
  state.counters["report_cpu_s"] = report_cpu / it;
  state.counters["report_cpu_ratio"] = report_cpu / fit_cpu;
  state.counters["estimate_MiB"] = estimate;
  state.counters["peak_MiB"] = peak_mib();
  state.counters["peak_over_estimate"] = peak_mib() / estimate;
}

// Points at the automatic level, one and two threads.
BENCHMARK(BM_scale)
    ->ArgNames({"points", "level", "threads"})
    ->ArgsProduct({{10000, 100000, 1000000}, {-1}, {1, 2}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
// Ten million points, at level 6: the points, not the nodes, dominate the memory.
BENCHMARK(BM_scale)
    ->ArgNames({"points", "level", "threads"})
    ->ArgsProduct({{10000000}, {6}, {2}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
// Levels 3..9 at one million points.
BENCHMARK(BM_scale)
    ->ArgNames({"points", "level", "threads"})
    ->ArgsProduct({{1000000}, {3, 4, 5, 6, 7, 8, 9}, {1, 2}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
