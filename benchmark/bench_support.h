// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bench_support.h
/// \brief Helpers shared by the benchmarks: the thread's CPU clock and uniform
/// samples of a triangle mesh.
#ifndef SW_BENCHMARK_BENCH_SUPPORT_H
#define SW_BENCHMARK_BENCH_SUPPORT_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <ctime>
#include <random>
#include <vector>

namespace sw_bench {

/// CPU seconds of the calling thread: unlike the wall clock, not inflated when the
/// shared machine preempts us (meaningful for single-threaded code only).
inline double thread_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

/// `n` points uniform on the triangle mesh `m` (area-weighted triangle, uniform
/// barycentric coordinates), fixed seed; none for a mesh without faces.
template <class Point>
std::vector<Point> sample_mesh(const CGAL::Surface_mesh<Point>& m, std::size_t n) {
  std::vector<std::array<Point, 3>> tri;
  std::vector<double> cum;
  double total = 0;
  for (auto f : m.faces()) {
    std::array<Point, 3> t;
    std::size_t i = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) t[i++] = m.point(v);
    total += std::sqrt(CGAL::to_double(CGAL::squared_area(t[0], t[1], t[2])));
    tri.push_back(t);
    cum.push_back(total);
  }
  std::vector<Point> out;
  if (tri.empty()) return out;
  std::mt19937_64 rng(7);
  auto u = [&] { return double(rng() >> 11) * 0x1.0p-53; };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = std::min(std::size_t(std::upper_bound(cum.begin(), cum.end(), u() * total) - cum.begin()),
                                   tri.size() - 1);
    double a = u(), b = u();
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const auto& t = tri[k];
    out.push_back(t[0] + a * (t[1] - t[0]) + b * (t[2] - t[0]));
  }
  return out;
}

} // namespace sw_bench

#endif
