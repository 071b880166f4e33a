// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bench_core.cpp
/// \brief Benchmarks of the core (DESIGN §3–§4).
///
/// 1. Analysis and synthesis (eqs 12–17) of `Point_3<Simple_cartesian<double>>`
///    values at levels 6..10, uniform and spherical-area weights, one thread and
///    TBB. Every iteration times a copy of the same number of bytes (the F·24
///    bytes of the values) and then the transform, in the same process and under
///    the same conditions, so the counter `ratio` = Σ transform / Σ copy is robust
///    to the machine's noise. The parallel rows are compared with the same
///    single-threaded copy.
///    - `BM_analysis` / `BM_synthesis`: the `_into` overloads writing into the
///      caller's storage (reused across calls), against a `memcpy` into a
///      destination already touched;
///    - `BM_analysis_alloc` / `BM_synthesis_alloc`: the value-returning API, which
///      allocates its result and first touches its pages, against a value-returning
///      copy: a fresh buffer of the same size, memcpy into it (what
///      `std::vector<T> copy(src)` costs); both results are freed outside the
///      timing. A second baseline, the same copy into a fresh buffer advised to use
///      huge pages as the results are, gives `ratio_thp`; a third, the memcpy of the
///      `_into` rows (destination already touched), gives `ratio_touched`. Every buffer of 1 MiB or
///      more gets new pages from the kernel (`main`);
///    - `BM_model`: `make_multiresolution_model` of the same values (geometry only),
///      against the same two baselines, with uniform weights, with spherical weights
///      precomputed and passed in, and with spherical weights named (built in the call).
/// 2. `BM_weights_in_cache`: where the area-weights analysis spends its extra time.
/// 3. `BM_area_precompute`: every facet area of one level with
///    `Exact_spherical_area` vs `Spherical_area` (doubles), `ratio` = exact / double;
///    `BM_area_precompute_mpfr`: the same with the pure MPFR evaluation it replaces.
///
/// Run (see benchmark/README.md):
/// \code
///   ./bin/bench_core --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
/// \endcode
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/model_io.h>
#include <CGAL/Spherical_wavelet/weighting.h>

#include <CGAL/Simple_cartesian.h>

#include <benchmark/benchmark.h>

#include "bench_support.h"

#include <chrono>
#include <cstring>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <memory>
#include <random>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
using Point = CGAL::Simple_cartesian<double>::Point_3;

namespace {

constexpr int kMaxLevel = 10;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }


/// Wall and thread-CPU seconds of one call of f.
struct Lap {
  double wall = 0, cpu = 0;
};
template <class F>
Lap timed(const F& f) {
  const double c = sw_bench::thread_seconds();
  const auto t = Clock::now();
  f();
  benchmark::ClobberMemory();
  return {seconds_since(t), sw_bench::thread_seconds() - c};
}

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

/// Accumulates the memcpy and transform laps of every iteration and reports
/// `ratio` = Σ transform / Σ memcpy (wall clock), `ratio_cpu` (thread CPU time,
/// single-thread rows), the memcpy's own time and the transform's throughput; the
/// value-returning rows add `ratio_thp` / `thp_ms` and `ratio_touched` / `touched_ms`
/// against their second and third baselines.
struct Timing {
  Lap transform, copy, copy_thp, copy_touched;
  void add(benchmark::State& state, Lap c, Lap t) {
    copy.wall += c.wall;
    copy.cpu += c.cpu;
    transform.wall += t.wall;
    transform.cpu += t.cpu;
    state.SetIterationTime(t.wall);
  }
  void add(benchmark::State& state, Lap c, Lap c_thp, Lap c_touched, Lap t) {
    copy_thp.wall += c_thp.wall;
    copy_touched.wall += c_touched.wall;
    add(state, c, t);
  }
  void report(benchmark::State& state, std::size_t bytes, bool parallel) const {
    state.counters["ratio"] = transform.wall / copy.wall;
    if (!parallel) state.counters["ratio_cpu"] = transform.cpu / copy.cpu;
    state.counters["memcpy_ms"] = 1e3 * copy.wall / double(state.iterations());
    state.counters["GB/s"] = double(bytes) * double(state.iterations()) / transform.wall * 1e-9;
    if (copy_thp.wall > 0) {
      state.counters["ratio_thp"] = transform.wall / copy_thp.wall;
      state.counters["thp_ms"] = 1e3 * copy_thp.wall / double(state.iterations());
    }
    if (copy_touched.wall > 0) {
      state.counters["ratio_touched"] = transform.wall / copy_touched.wall;
      state.counters["touched_ms"] = 1e3 * copy_touched.wall / double(state.iterations());
    }
  }
};

/// The baseline of the `_into` rows: the same number of bytes, into a destination already touched.
Lap timed_memcpy(void* dst, const void* src, std::size_t bytes) {
  return timed([&] { std::memcpy(dst, src, bytes); });
}

/// The baseline of the value-returning rows: a fresh buffer of the same size and a
/// memcpy into it (what `std::vector<T> copy(src)` costs: allocation, first touch
/// of its pages, copy); freed after the timing, as the transform's result is.
/// With `huge_pages`, the buffer is first advised to use huge pages as the
/// transform's results are (`internal::reserve_with_huge_pages`): the second
/// baseline, which separates the allocation strategy from the transform. With
/// `src` null, each 4 KiB page of the buffer is written once instead of copied
/// into: the first touch alone (the kernel's zero fill of fresh pages).
Lap timed_fresh_copy(const void* src, std::size_t bytes, bool huge_pages = false) {
  std::unique_ptr<unsigned char[]> dst;
  return timed([&] {
    dst.reset(new unsigned char[bytes]); // default-initialised: not written before the memcpy
    if (huge_pages && bytes >= SW::internal::huge_page_buffer_bytes) SW::internal::advise_huge_pages(dst.get(), bytes);
    if (src) std::memcpy(dst.get(), src, bytes);
    else
      for (std::size_t i = 0; i < bytes; i += 4096) dst[i] = 1;
    benchmark::DoNotOptimize(dst.get());
  });
}

/// The three baselines of a value-returning row and the transform `f` (its result
/// freed outside the timing), into `t`: a fresh copy, a fresh copy into huge pages
/// and a memcpy into a destination already touched (the `_into` rows' baseline).
/// Each allocation finds the memory as the previous one freed it (4 KiB pages, or
/// huge pages), which changes what its page faults cost, so the fresh copies and the
/// transform take turns in the three orders, one order per iteration.
template <class F>
void time_value_returning(benchmark::State& state, Timing& t, const void* src, std::size_t bytes, const F& f) {
  static unsigned round = 0;
  static std::vector<unsigned char> touched;
  if (touched.size() != bytes) {
    std::vector<unsigned char>().swap(touched);
    touched.assign(bytes, 1); // every page touched before the timing
  }
  Lap lap[3];
  for (int i = 0; i < 3; ++i) {
    const int which = int((round + unsigned(i)) % 3);
    lap[which] = which == 2 ? f() : timed_fresh_copy(src, bytes, which == 1);
  }
  ++round;
  const Lap c_touched = timed_memcpy(touched.data(), src, bytes);
  t.add(state, lap[0], lap[1], c_touched, lap[2]);
}

// args: level, area weights (0/1), parallel (0/1)
// The transform with TBB or not, chosen at run time (the API takes a ConcurrencyTag).
template <class... A> auto analyze_p(bool par, const A&... a) {
  return par ? SW::analyze<CGAL::Parallel_if_available_tag>(a...) : SW::analyze(a...);
}
template <class... A> void analyze_into_p(bool par, A&&... a) {
  par ? SW::analyze_into<CGAL::Parallel_if_available_tag>(a...) : SW::analyze_into(a...);
}
template <class... A> auto synthesize_p(bool par, const A&... a) {
  return par ? SW::synthesize<CGAL::Parallel_if_available_tag>(a...) : SW::synthesize(a...);
}
template <class... A> void synthesize_into_p(bool par, A&&... a) {
  par ? SW::synthesize_into<CGAL::Parallel_if_available_tag>(a...) : SW::synthesize_into(a...);
}

void BM_analysis(benchmark::State& state) {
  const int level = int(state.range(0));
  const SW::Transform_weights& w = weights(state.range(1) != 0);
  const bool parallel = state.range(2) != 0;
  const std::vector<Point>& f = values(level);
  const std::size_t bytes = f.size() * sizeof(Point);
  std::vector<Point> dst(f); // touched: no page faults in the timed copies
  SW::Multiresolution_coefficients<Point> m;
  analyze_into_p(parallel, f, w, m, 0); // allocates and touches m once
  Timing t;
  for (auto _ : state) {
    const Lap c = timed_memcpy(dst.data(), f.data(), bytes);
    t.add(state, c, timed([&] { analyze_into_p(parallel, f, w, m, 0); }));
  }
  t.report(state, bytes, parallel);
}

void BM_synthesis(benchmark::State& state) {
  const int level = int(state.range(0));
  const SW::Transform_weights& w = weights(state.range(1) != 0);
  const bool parallel = state.range(2) != 0;
  const auto m = SW::analyze(values(level), w);
  const std::size_t bytes = m.size() * sizeof(Point);
  std::vector<Point> dst(m.data());
  std::vector<Point> g;
  synthesize_into_p(parallel, m, level, w, g);
  Timing t;
  for (auto _ : state) {
    const Lap c = timed_memcpy(dst.data(), m.data().data(), bytes);
    t.add(state, c, timed([&] { synthesize_into_p(parallel, m, level, w, g); }));
  }
  t.report(state, bytes, parallel);
}

/// The value-returning API: also allocates its result and first touches its pages.
void BM_analysis_alloc(benchmark::State& state) {
  const int level = int(state.range(0));
  const SW::Transform_weights& w = weights(state.range(1) != 0);
  const bool parallel = state.range(2) != 0;
  const std::vector<Point>& f = values(level);
  const std::size_t bytes = f.size() * sizeof(Point);
  Timing t;
  for (auto _ : state) {
    SW::Multiresolution_coefficients<Point> m;
    time_value_returning(state, t, f.data(), bytes, [&] { return timed([&] { m = analyze_p(parallel, f, w, 0); }); });
  }
  t.report(state, bytes, parallel);
}

void BM_synthesis_alloc(benchmark::State& state) {
  const int level = int(state.range(0));
  const SW::Transform_weights& w = weights(state.range(1) != 0);
  const bool parallel = state.range(2) != 0;
  const auto m = SW::analyze(values(level), w);
  const std::size_t bytes = m.size() * sizeof(Point);
  Timing t;
  for (auto _ : state) {
    std::vector<Point> g;
    time_value_returning(state, t, m.data().data(), bytes,
                         [&] { return timed([&] { g = synthesize_p(parallel, m, w); }); });
  }
  t.report(state, bytes, parallel);
}

/// `make_multiresolution_model` of level-j values (no channels); arg `weights` =
/// 0: "uniform"; 1: spherical, the level's weights precomputed and passed in;
/// 2: "spherical" by name, so that the call builds a hierarchy and the weights;
/// arg `tbb`: CGAL::Parallel_if_available_tag.
void BM_model(benchmark::State& state) {
  using K = CGAL::Simple_cartesian<double>;
  const int level = int(state.range(0));
  const int mode = int(state.range(1));
  const bool parallel = state.range(2) != 0;
  const std::vector<Point>& f = values(level);
  const std::size_t bytes = f.size() * sizeof(Point);
  std::shared_ptr<const SW::Transform_weights> w;
  if (mode == 1)
    w = std::make_shared<const SW::Transform_weights>(SW::make_transform_weights(hierarchy(), "spherical", level));
  Timing t;
  for (auto _ : state) {
    SW::Multiresolution_model<K> m;
    time_value_returning(state, t, f.data(), bytes, [&] {
      return timed([&] {
        auto make = [&](auto tag) {
          using Tag = decltype(tag);
          return mode == 1 ? SW::make_multiresolution_model<Tag>(f, w)
                           : SW::make_multiresolution_model<Tag>(f, mode == 0 ? "uniform" : "spherical");
        };
        m = parallel ? make(CGAL::Parallel_if_available_tag()) : make(CGAL::Sequential_tag());
      });
    });
  }
  t.report(state, bytes, parallel);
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
BENCHMARK(BM_model)
    ->ArgNames({"level", "weights", "tbb"})
    ->ArgsProduct({{6, 7, 8, 9, 10}, {0, 1, 2}, {0, 1}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

#ifdef __SSE2__
/// Diagnostic for the area-weights analysis (benchmark/README.md §Core): the
/// bottom blocks of the fused analysis (depth 4: levels J → J − 4, 256 values,
/// details to their slots) run with the packed kernel on the level-J stream, with
/// arg `weights` = 0: none (uniform, eq. 13); 1: the first block's weights for
/// every block, so that they stay in L1 (wrong results, speed only); 2: the real
/// table (`Transform_weights::child_weights`), walked face by face; 3: the weights
/// of the first 16 blocks in turn (43 KiB, reused after 16 blocks' data, 168 KiB,
/// have gone through L1: from L2, not L1; wrong results, speed only). 0 is what
/// `analyze_into` does at the bottom with uniform weights; with area weights it
/// walks the 20 faces' copies of each level-(J − 8) node in turn, so that its
/// weights come from cache rather than memory: between 3 and 2.
void BM_weights_in_cache(benchmark::State& state) {
  const int level = int(state.range(0));
  const int mode = int(state.range(1));
  const SW::Transform_weights& w = weights(true);
  const std::vector<Point>& values_j = values(level);
  const double* f = SW::internal::coordinates(values_j.data());
  const std::size_t F = values_j.size(), blocks = F / 256;
  std::vector<Point> dst(values_j);
  std::vector<double> out(3 * F, 0.0), a(3 * 64), b(3 * 16), c(3 * 4), lambda(3 * blocks);
  auto run = [&] {
    for (std::size_t q = 0; q < blocks; ++q) {
      double* coarse[4] = {a.data(), b.data(), c.data(), lambda.data() + 3 * q};
      const double* in = f + 3 * 256 * q;
      for (int s = 0; s < 4; ++s) {
        const int j = level - 1 - s; // coarse level of this step
        const std::size_t n = std::size_t(1) << (2 * (3 - s)), p0 = q * n;
        const std::size_t p = mode == 1 ? 0 : mode == 3 ? p0 % (16 * n) : p0;
        const double* W = mode == 0 ? nullptr : w.child_weights(j + 1, p);
        SW::internal::Packed_point3::analysis(in, n, W, coarse[s], out.data() + 3 * (SW::number_of_facets(j) + 3 * p0));
        in = coarse[s];
      }
    }
  };
  run();
  Timing t;
  for (auto _ : state) {
    const Lap l = timed_memcpy(dst.data(), values_j.data(), F * sizeof(Point));
    t.add(state, l, timed(run));
  }
  t.report(state, F * sizeof(Point), false);
}
BENCHMARK(BM_weights_in_cache)
    ->ArgNames({"level", "weights"})
    ->ArgsProduct({{8, 10}, {0, 1, 2, 3}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
#endif

// ---------------------------------------------------------------- areas (DESIGN §3)

void BM_area_precompute(benchmark::State& state) {
  const int level = int(state.range(0));
  const SW::Icosahedral_hierarchy& h = hierarchy();
  Lap d, e;
  for (auto _ : state) {
    std::vector<double> a, b;
    const Lap ld = timed([&] { a = SW::Spherical_area().facet_areas(h, level); });
    const Lap le = timed([&] { b = SW::Exact_spherical_area().facet_areas(h, level); });
    d.wall += ld.wall;
    d.cpu += ld.cpu;
    e.wall += le.wall;
    e.cpu += le.cpu;
    state.SetIterationTime(le.wall);
  }
  state.counters["ratio"] = e.wall / d.wall;
  state.counters["ratio_cpu"] = e.cpu / d.cpu;
  state.counters["double_ms"] = 1e3 * d.wall / double(state.iterations());
}
BENCHMARK(BM_area_precompute)->ArgName("level")->DenseRange(6, kMaxLevel)->UseManualTime()->Unit(benchmark::kMillisecond);

/// The reference the fast path replaces: every facet in MPFR (still with the 20-fold
/// symmetry), levels 6..8 only (≈ 6 s at level 10).
void BM_area_precompute_mpfr(benchmark::State& state) {
  const int level = int(state.range(0));
  const SW::Icosahedral_hierarchy& h = hierarchy();
  Lap d, e;
  for (auto _ : state) {
    std::vector<double> a, b(std::size_t(1) << (2 * level));
    const Lap ld = timed([&] { a = SW::Spherical_area().facet_areas(h, level); });
    const Lap le = timed([&] { SW::internal::mpfr_subtree_areas(h.facet(0, 0), level, 128, b.data()); });
    d.wall += ld.wall;
    d.cpu += ld.cpu;
    e.wall += le.wall;
    e.cpu += le.cpu;
    state.SetIterationTime(le.wall);
  }
  state.counters["ratio"] = e.wall / d.wall;
  state.counters["ratio_cpu"] = e.cpu / d.cpu;
  state.counters["double_ms"] = 1e3 * d.wall / double(state.iterations());
}
BENCHMARK(BM_area_precompute_mpfr)->ArgName("level")->DenseRange(6, 8)->UseManualTime()->Unit(benchmark::kMillisecond);

// The model file's CRC-32 (Boost's crc_32_type) against a memcpy of the same
// 64 MiB, both timed in each iteration.
void BM_crc32(benchmark::State& state) {
  std::vector<unsigned char> buf(std::size_t(64) << 20), dst(buf.size());
  std::mt19937 g(3);
  for (auto& c : buf) c = (unsigned char)(g() & 0xff);
  std::memcpy(dst.data(), buf.data(), buf.size()); // touch the destination once
  double crc_s = 0, copy_s = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(SW::internal::model_io::crc32(buf.data(), buf.size()));
    const auto t1 = std::chrono::steady_clock::now();
    std::memcpy(dst.data(), buf.data(), buf.size());
    benchmark::DoNotOptimize(dst.data());
    benchmark::ClobberMemory();
    const auto t2 = std::chrono::steady_clock::now();
    crc_s += std::chrono::duration<double>(t1 - t0).count();
    copy_s += std::chrono::duration<double>(t2 - t1).count();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
  state.counters["crc_MBps"] = double(buf.size()) * double(state.iterations()) / crc_s / 1e6;
  state.counters["memcpy_MBps"] = double(buf.size()) * double(state.iterations()) / copy_s / 1e6;
  state.counters["crc_over_memcpy"] = crc_s / copy_s;
}
BENCHMARK(BM_crc32)->UseManualTime()->Unit(benchmark::kMillisecond);

/// The floor under the value-returning rows: what a call that returns F_J new
/// values pays beside a memcpy into touched memory, whatever it computes. A fresh
/// buffer of F_J · 24 bytes advised to use huge pages as the results are, either
/// touched once per 4 KiB page (`touch`: the kernel's zero fill of fresh pages,
/// nothing else) or filled by a memcpy (`fresh_memcpy`: the cheapest copy a
/// value-returning function could make), both `timed_fresh_copy`; against a
/// memcpy of the same bytes into memory already touched.
void BM_first_touch(benchmark::State& state) {
  const std::size_t bytes = SW::number_of_facets(int(state.range(0))) * sizeof(Point);
  const std::vector<unsigned char> src(bytes, 1);
  std::vector<unsigned char> touched(bytes, 2);
  double touch_s = 0, fresh_s = 0, copy_s = 0;
  for (auto _ : state) {
    const Lap touch = timed_fresh_copy(nullptr, bytes, true);
    touch_s += touch.wall;
    fresh_s += timed_fresh_copy(src.data(), bytes, true).wall;
    copy_s += timed_memcpy(touched.data(), src.data(), bytes).wall;
    state.SetIterationTime(touch.wall);
  }
  state.counters["touch_over_memcpy"] = touch_s / copy_s;
  state.counters["fresh_memcpy_over_memcpy"] = fresh_s / copy_s;
  state.counters["memcpy_ms"] = 1e3 * copy_s / double(state.iterations());
}
BENCHMARK(BM_first_touch)->ArgName("level")->Arg(10)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace

// glibc serves a large block from its heap or from its own mapping depending on the
// blocks freed before (a threshold that moves up to 32 MiB, heap trimming), so the
// same allocation of a level below 32 MiB would find recycled pages in one
// iteration and new ones in the next. A fixed threshold gives every buffer of the
// value-returning rows (≥ 1.9 MiB: level 6 and up) its own mapping, new pages,
// freed at once, as glibc does anyway above 32 MiB (levels 9 and 10).
int main(int argc, char** argv) {
#if defined(__GLIBC__) && defined(M_MMAP_THRESHOLD)
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
