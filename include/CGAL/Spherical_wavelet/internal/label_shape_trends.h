// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file label_shape_trends.h
/// \brief 3-D step of the shape labelling: runs of slices by the trend of their
/// size along the axis (hysteresis), then recursive merging into convex /
/// concave descriptions. The rules are spelled out in doc/labelling.md.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_LABEL_SHAPE_TRENDS_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_LABEL_SHAPE_TRENDS_H

#include <CGAL/Spherical_wavelet/Shape_label.h>
#include <CGAL/Spherical_wavelet/internal/label_shape_section.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {

namespace internal {

/// Vertical tolerance of the polyline approximating the profile: 3 x the noise of
/// the sizes (robust estimate from second differences), at least `min_fit_tolerance`.
inline double profile_tolerance(const std::vector<double>& x) {
  std::vector<double> d2;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) d2.push_back(std::abs(x[i + 1] - 2 * x[i] + x[i - 1]));
  if (d2.empty()) return Trend_rules::min_fit_tolerance;
  std::nth_element(d2.begin(), d2.begin() + std::ptrdiff_t(d2.size() / 2), d2.end());
  // median |second difference| = 0.6745 x sqrt(6) sigma for white noise
  const double sigma = d2[d2.size() / 2] / (0.6745 * std::sqrt(6.0));
  return std::max(Trend_rules::min_fit_tolerance, 3 * sigma);
}

/// Runs of a size profile, before merging.
/// \param slice  index of each non-sparse slice, increasing
/// \param size   its size (any unit; normalised by the largest)
/// \param n_slices number of slices of the whole axis (sparse ones included)
/// \param tolerance slope (in largest size per axis length) that starts a trend
inline std::vector<Shape_run> primitive_runs(const std::vector<std::size_t>& slice,
                                             const std::vector<double>& size, std::size_t n_slices,
                                             double tolerance) {
  const std::size_t n = slice.size();
  std::vector<Shape_run> runs;
  if (n == 0) return runs;
  // Scale-free profile: size / largest size against position / axis length.
  const double top = *std::max_element(size.begin(), size.end());
  std::vector<double> u(n), x(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = (double(slice[i]) + 0.5) / double(n_slices), x[i] = size[i] / top;

  // 1. A polyline within the noise of the profile (Douglas–Peucker, vertical
  //    distance): its pieces are the candidate runs, free of slice-to-slice noise.
  const double eps = profile_tolerance(x);
  std::vector<char> corner(n, 0);
  corner[0] = corner[n - 1] = 1;
  douglas_peucker(0, n - 1, eps, [&](std::size_t k, std::size_t a, std::size_t b) {
    return std::abs(x[k] - (x[a] + (x[b] - x[a]) * (u[k] - u[a]) / (u[b] - u[a])));
  }, corner);
  std::vector<std::size_t> cuts;
  for (std::size_t i = 0; i < n; ++i)
    if (corner[i]) cuts.push_back(i);
  if (cuts.size() == 1) cuts.push_back(0); // a single slice

  // 2. Slope of each piece (least squares over its slices), then a Schmitt
  //    trigger along the pieces: a trend starts above `tolerance` and survives
  //    pieces down to release x tolerance of the same sign.
  Trend cur = Trend::constant;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const std::size_t a = cuts[k], b = cuts[k + 1];
    double su = 0, sx = 0, suu = 0, sux = 0, c = 0;
    for (std::size_t j = a; j <= b; ++j) su += u[j], sx += x[j], suu += u[j] * u[j], sux += u[j] * x[j], c += 1;
    const double den = c * suu - su * su;
    double slope = den > 0 ? (c * sux - su * sx) / den : 0;
    // a piece changing by less than the polyline tolerance is flat within the noise
    if (std::abs(slope) * (u[b] - u[a]) <= eps) slope = 0;
    const double off = Trend_rules::release * tolerance;
    if (slope > tolerance) cur = Trend::increasing;
    else if (slope < -tolerance) cur = Trend::decreasing;
    else if (!((cur == Trend::increasing && slope >= off) || (cur == Trend::decreasing && slope <= -off)))
      cur = Trend::constant;
    // the piece owns its slices up to the next corner, which starts the next piece
    const std::size_t last = k + 2 == cuts.size() ? slice[b] : slice[b] - 1;
    if (!runs.empty() && runs.back().trend == cur) runs.back().last_slice = last;
    else runs.push_back({slice[a], last, cur, Section_shape::sparse, 0, 0});
  }
  return runs;
}

inline void merge_equal_neighbors(std::vector<Shape_run>& runs) {
  std::vector<Shape_run> out;
  for (const Shape_run& r : runs) {
    if (!out.empty() && out.back().trend == r.trend) out.back().last_slice = r.last_slice;
    else out.push_back(r);
  }
  runs.swap(out);
}

/// Absorbs runs shorter than `min_length` slices, shortest first: into both
/// neighbors when they share a trend, else into the longer neighbor.
inline void absorb_short_runs(std::vector<Shape_run>& runs, std::size_t min_length) {
  merge_equal_neighbors(runs);
  while (runs.size() > 1) {
    std::size_t s = 0;
    for (std::size_t i = 1; i < runs.size(); ++i)
      if (runs[i].length() < runs[s].length()) s = i;
    if (runs[s].length() >= min_length) break;
    std::size_t into;
    if (s == 0) into = 1;
    else if (s + 1 == runs.size()) into = s - 1;
    else into = runs[s + 1].length() > runs[s - 1].length() ? s + 1 : s - 1;
    runs[s].trend = runs[into].trend;
    merge_equal_neighbors(runs);
  }
}

/// One step of the recursive merging: replaces the best pattern
/// (increasing [constant] decreasing → convex, decreasing [constant] increasing →
/// concave) whose two trend sides are comparable — the shorter at least
/// `Trend_rules::balance` of both sides' length, the smaller amplitude at least
/// `Trend_rules::amplitude_balance` of the larger — and whose constant middle, if any, is
/// no longer than both sides. Best = covers most slices, then the more balanced,
/// then the leftmost.
/// \return false when no pattern applies.
inline bool merge_step(std::vector<Shape_run>& runs) {
  std::size_t best_i = 0, best_n = 0, best_len = 0;
  double best_balance = -1;
  for (std::size_t i = 0; i + 1 < runs.size(); ++i) {
    const Trend a = runs[i].trend;
    if (a != Trend::increasing && a != Trend::decreasing) continue;
    const Trend other = a == Trend::increasing ? Trend::decreasing : Trend::increasing;
    for (std::size_t n : {std::size_t(2), std::size_t(3)}) {
      if (i + n > runs.size() || runs[i + n - 1].trend != other) continue;
      if (n == 3 && runs[i + 1].trend != Trend::constant) continue;
      const Shape_run &l = runs[i], &r = runs[i + n - 1];
      const std::size_t len = r.last_slice - l.first_slice + 1, sides = l.length() + r.length();
      const double bal = double(std::min(l.length(), r.length())) / double(sides);
      const double amp = std::min(l.amplitude, r.amplitude) / std::max(l.amplitude, r.amplitude);
      if (bal < Trend_rules::balance || !(amp >= Trend_rules::amplitude_balance) || len - sides > sides) continue;
      if (len > best_len || (len == best_len && bal > best_balance))
        best_i = i, best_n = n, best_len = len, best_balance = bal;
    }
  }
  if (best_n == 0) return false;
  Shape_run& m = runs[best_i];
  m.trend = m.trend == Trend::increasing ? Trend::convex : Trend::concave;
  m.last_slice = runs[best_i + best_n - 1].last_slice;
  m.amplitude = std::max(m.amplitude, runs[best_i + best_n - 1].amplitude);
  runs.erase(runs.begin() + std::ptrdiff_t(best_i + 1), runs.begin() + std::ptrdiff_t(best_i + best_n));
  return true;
}

/// Amplitude of each run from the profile (`slice`, `size` as for `primitive_runs`),
/// over its slices and the first one of the next run: a run goes from corner to
/// corner of the polyline, so a jump across sparse slices counts.
inline void set_amplitudes(std::vector<Shape_run>& runs, const std::vector<std::size_t>& slice,
                           const std::vector<double>& size) {
  const double top = *std::max_element(size.begin(), size.end());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::size_t end = k + 1 < runs.size() ? runs[k + 1].first_slice : runs[k].last_slice;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (std::size_t i = 0; i < slice.size(); ++i)
      if (slice[i] >= runs[k].first_slice && slice[i] <= end) lo = std::min(lo, size[i]), hi = std::max(hi, size[i]);
    runs[k].amplitude = hi >= lo ? (hi - lo) / top : 0;
  }
}

/// The description levels, finest first: absorbed primitive runs, then one level
/// per merge step.
inline std::vector<std::vector<Shape_run>> describe_profile(const std::vector<std::size_t>& slice,
                                                            const std::vector<double>& size,
                                                            std::size_t n_slices, double tolerance) {
  const std::size_t min_length =
      std::max<std::size_t>(2, std::size_t(std::ceil(Trend_rules::min_run * double(n_slices))));
  std::vector<Shape_run> runs = primitive_runs(slice, size, n_slices, tolerance);
  absorb_short_runs(runs, min_length);
  // A trend must also change the size noticeably: a slow drift (e.g. from the
  // sampling density, which biases hull sizes a little) stays constant.
  set_amplitudes(runs, slice, size);
  for (Shape_run& r : runs)
    if (r.amplitude < Trend_rules::release * tolerance) r.trend = Trend::constant;
  absorb_short_runs(runs, min_length);
  set_amplitudes(runs, slice, size);
  std::vector<std::vector<Shape_run>> levels{runs};
  while (merge_step(runs)) levels.push_back(runs);
  return levels;
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
