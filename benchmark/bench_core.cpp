// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bench_core.cpp
/// \brief Benchmarks of the core (issue 2 §5, DESIGN §3–§4).
///
/// 1. Analysis and synthesis (eqs 12–17) of `Point_3<Simple_cartesian<double>>`
///    values at levels 6..10, uniform and spherical-area weights, one thread and
///    TBB. Every iteration times a `memcpy` of the same number of bytes (the
///    F·24 bytes of the values) and then the transform, in the same process and
///    under the same conditions, so the counter `ratio` = Σ transform / Σ memcpy
///    is robust to the machine's noise. The parallel rows are compared with the
///    same single-threaded memcpy.
///    - `BM_analysis` / `BM_synthesis`: the `_into` overloads writing into the
///      caller's storage (reused across calls, like the memcpy's destination);
///    - `BM_analysis_alloc` / `BM_synthesis_alloc`: the value-returning API,
///      which also pays for allocating (page faults) and zeroing its result.
/// 2. `BM_area_precompute`: every facet area of one level with
///    `Exact_spherical_area` vs `Spherical_area` (doubles), `ratio` = exact / double.
///
/// Run (see benchmark/README.md):
/// \code
///   ./bin/bench_core --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
/// \endcode
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/weighting.h>

#include <CGAL/Simple_cartesian.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
using Point = CGAL::Simple_cartesian<double>::Point_3;

namespace {

constexpr int kMaxLevel = 10;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// The hierarchy to level 10, built once (≈ 0.9 GiB).
const SW::Icosahedral_hierarchy& hierarchy() {
  static SW::Icosahedral_hierarchy h(kMaxLevel);
  return h;
}

/// Weights covering level 10 serve every level ≤ 10.
const SW::Transform_weights& weights(bool area) {
  static SW::Transform_weights uniform(kMaxLevel);
  static std::unique_ptr<SW::Transform_weights> spherical;
  if (!area) return uniform;
  if (!spherical) spherical.reset(new SW::Transform_weights(hierarchy(), SW::Spherical_area()));
  return *spherical;
}

/// Random values of level j (the transform's speed does not depend on them).
const std::vector<Point>& values(int level) {
  static std::vector<std::unique_ptr<std::vector<Point>>> cache(kMaxLevel + 1);
  if (!cache[level]) {
    std::mt19937_64 rng(std::uint64_t(level) + 1);
    std::normal_distribution<double> n(0, 1);
    cache[level].reset(new std::vector<Point>(SW::number_of_facets(level)));
    for (Point& p : *cache[level]) p = Point(n(rng), n(rng), n(rng));
  }
  return *cache[level];
}

/// Reports the memcpy baseline and the ratio (manual time = the transform's).
struct Timing {
  double transform = 0, copy = 0;
  void report(benchmark::State& state, std::size_t bytes) const {
    state.counters["ratio"] = transform / copy;
    state.counters["memcpy_ms"] = 1e3 * copy / double(state.iterations());
    state.counters["GB/s"] = double(bytes) * double(state.iterations()) / transform * 1e-9;
    state.SetBytesProcessed(std::int64_t(bytes) * std::int64_t(state.iterations()));
  }
};

/// Copies `bytes` from `src` to `dst` and returns the seconds taken.
double timed_memcpy(void* dst, const void* src, std::size_t bytes) {
  const auto t = Clock::now();
  std::memcpy(dst, src, bytes);
  benchmark::ClobberMemory();
  return seconds_since(t);
}

// args: level, area weights (0/1), parallel (0/1)
void BM_analysis(benchmark::State& state) {
  const int level = int(state.range(0));
  const SW::Transform_weights& w = weights(state.range(1) != 0);
  const bool parallel = state.range(2) != 0;
  const std::vector<Point>& f = values(level);
  const std::size_t bytes = f.size() * sizeof(Point);
  std::vector<Point> dst(f);
  SW::Multiresolution_coefficients<Point> m;
  SW::analyze_into(f, w, m, 0, parallel); // allocates and touches m once
  Timing t;
  for (auto _ : state) {
    t.copy += timed_memcpy(dst.data(), f.data(), bytes);
    const auto t0 = Clock::now();
    SW::analyze_into(f, w, m, 0, parallel);
    benchmark::ClobberMemory();
    const double s = seconds_since(t0);
    t.transform += s;
    state.SetIterationTime(s);
  }
  t.report(state, bytes);
}

void BM_synthesis(benchmark::State& state) {
  const int level = int(state.range(0));
  const SW::Transform_weights& w = weights(state.range(1) != 0);
  const bool parallel = state.range(2) != 0;
  const auto m = SW::analyze(values(level), w);
  const std::size_t bytes = m.size() * sizeof(Point);
  std::vector<Point> dst(m.data());
  std::vector<Point> g;
  SW::synthesize_into(m, level, w, g, parallel);
  Timing t;
  for (auto _ : state) {
    t.copy += timed_memcpy(dst.data(), m.data().data(), bytes);
    const auto t0 = Clock::now();
    SW::synthesize_into(m, level, w, g, parallel);
    benchmark::ClobberMemory();
    const double s = seconds_since(t0);
    t.transform += s;
    state.SetIterationTime(s);
  }
  t.report(state, bytes);
}

void BM_analysis_alloc(benchmark::State& state) {
  const int level = int(state.range(0));
  const SW::Transform_weights& w = weights(state.range(1) != 0);
  const bool parallel = state.range(2) != 0;
  const std::vector<Point>& f = values(level);
  const std::size_t bytes = f.size() * sizeof(Point);
  std::vector<Point> dst(f); // touched: no page faults in the timed copies
  Timing t;
  for (auto _ : state) {
    t.copy += timed_memcpy(dst.data(), f.data(), bytes);
    const auto t0 = Clock::now();
    auto m = SW::analyze(f, w, 0, parallel);
    benchmark::DoNotOptimize(m.data().data());
    const double s = seconds_since(t0);
    t.transform += s;
    state.SetIterationTime(s);
  }
  t.report(state, bytes);
}

void BM_synthesis_alloc(benchmark::State& state) {
  const int level = int(state.range(0));
  const SW::Transform_weights& w = weights(state.range(1) != 0);
  const bool parallel = state.range(2) != 0;
  const auto m = SW::analyze(values(level), w);
  const std::size_t bytes = m.size() * sizeof(Point);
  std::vector<Point> dst(m.data());
  Timing t;
  for (auto _ : state) {
    t.copy += timed_memcpy(dst.data(), m.data().data(), bytes);
    const auto t0 = Clock::now();
    auto g = SW::synthesize(m, w, parallel);
    benchmark::DoNotOptimize(g.data());
    const double s = seconds_since(t0);
    t.transform += s;
    state.SetIterationTime(s);
  }
  t.report(state, bytes);
}

void transform_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"level", "area", "tbb"});
  for (int area : {0, 1})
    for (int par : {0, 1})
      for (int level = 6; level <= kMaxLevel; ++level) b->Args({level, area, par});
  b->UseManualTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_analysis)->Apply(transform_args);
BENCHMARK(BM_synthesis)->Apply(transform_args);
BENCHMARK(BM_analysis_alloc)->Apply(transform_args);
BENCHMARK(BM_synthesis_alloc)->Apply(transform_args);

// ---------------------------------------------------------------- areas (DESIGN §3)

void BM_area_precompute(benchmark::State& state) {
  const int level = int(state.range(0));
  const SW::Icosahedral_hierarchy& h = hierarchy();
  double t_double = 0, t_exact = 0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    std::vector<double> d = SW::Spherical_area().facet_areas(h, level);
    benchmark::DoNotOptimize(d.data());
    t_double += seconds_since(t0);
    t0 = Clock::now();
    std::vector<double> e = SW::Exact_spherical_area().facet_areas(h, level);
    benchmark::DoNotOptimize(e.data());
    const double s = seconds_since(t0);
    t_exact += s;
    state.SetIterationTime(s);
  }
  state.counters["ratio"] = t_exact / t_double;
  state.counters["double_ms"] = 1e3 * t_double / double(state.iterations());
}
BENCHMARK(BM_area_precompute)->ArgName("level")->DenseRange(6, kMaxLevel)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
