// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// Points on the gaps of a cloud's sampling, for the wrap start's second ladder:
// where a part is sampled much more sparsely than the rest (one side of a scan, a
// flat side a mesh has few vertices on), an alpha small enough for the dense parts
// slips between its samples into the object, and every larger alpha the ladder
// tries loses the thin parts. Points on the cloud's local triangles close those
// gaps for the wrap, not the border of a region without samples, nor the gap
// between two parts farther apart than a few spacings; parts closer than that are
// joined (the fit from the sphere is then compared: wrap_start.h).
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_SAMPLING_GAPS_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_SAMPLING_GAPS_H

#include <CGAL/Spherical_wavelet/internal/cloud_searcher.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/Spherical_wavelet/internal/principal_axes.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// Neighbours each point's umbrella is made of.
constexpr unsigned gap_umbrella_neighbours = 20;
/// Two neighbours consecutive around the point span a triangle when they are less
/// than this far apart in angle (radians, 150°): a point on the border of a hole
/// in the sampling has a wider gap there, and no triangle across the hole.
constexpr double gap_umbrella_max_angle = 150.0 * 3.14159265358979323846 / 180.0;
/// A triangle's edge is at most this many local spacings long (the larger of its
/// ends' distances to their 6th nearest point): longer edges cross from one part
/// of the object to another, or across a hole.
constexpr double gap_edge_spacings = 2.0;

/// Calls `out(p)` for points sampled every `step` (or more finely) on the local
/// triangles of the points of `search`: each point's `gap_umbrella_neighbours`
/// nearest, in angular order around the normal of their best plane, and every pair
/// consecutive in that order within `gap_umbrella_max_angle`, whose edges are at
/// most `gap_edge_spacings` local spacings long. Triangles no longer than `step`
/// give no point. The same place may be given more than once (neighbouring
/// umbrellas overlap): the caller keeps one point per cell.
template <class Out>
void sampling_gap_points(const Cloud_searcher& search, double step, const Out& out) {
  const std::size_t n = search.size();
  if (n < 4 || !(step > 0)) return;
  const unsigned k = unsigned(std::min<std::size_t>(gap_umbrella_neighbours, n - 1));
  std::vector<double> spacing(n);
  std::vector<std::size_t> nb;
  for (std::size_t i = 0; i < n; ++i) {
    search.k_nearest(search.point(i), std::min(7u, k + 1), nb);
    spacing[i] = distance(search.point(i), search.point(nb.back()));
  }
  std::vector<std::pair<double, std::size_t>> around;
  for (std::size_t i = 0; i < n; ++i) {
    const Fit_point& p = search.point(i);
    search.k_nearest(p, k + 1, nb); // the point itself first
    nb.erase(nb.begin());
    Principal_axes axes;
    if (!principal_axes(nb.size(), [&](std::size_t j) { return search.point(nb[j]); }, axes)) continue;
    const double* u = &axes.eigenvectors[6]; // the two largest axes span the tangent plane
    const double* v = &axes.eigenvectors[3];
    around.clear();
    for (std::size_t j : nb) {
      const Fit_point d = sub(search.point(j), p);
      around.emplace_back(std::atan2(d[0] * v[0] + d[1] * v[1] + d[2] * v[2], d[0] * u[0] + d[1] * u[1] + d[2] * u[2]), j);
    }
    if (around.size() < 3) continue;
    std::sort(around.begin(), around.end());
    const auto short_enough = [&](std::size_t a, std::size_t b, double& length) {
      length = distance(search.point(a), search.point(b));
      return length <= gap_edge_spacings * std::max(spacing[a], spacing[b]);
    };
    for (std::size_t m = 0; m < around.size(); ++m) {
      const auto& [ta, a] = around[m];
      const auto& [tb, b] = around[(m + 1) % around.size()];
      double gap = tb - ta;
      if (gap < 0) gap += 2 * 3.14159265358979323846;
      if (gap > gap_umbrella_max_angle) continue;
      double la = 0, lb = 0, lab = 0;
      if (!short_enough(i, a, la) || !short_enough(i, b, lb) || !short_enough(a, b, lab)) continue;
      const double longest = std::max({la, lb, lab});
      if (longest <= step) continue;
      const int s = int(std::ceil(longest / step));
      const Fit_point ea = sub(search.point(a), p), eb = sub(search.point(b), p);
      for (int x = 0; x <= s; ++x)
        for (int y = 0; x + y <= s; ++y)
          out(add(p, add(mul(double(x) / s, ea), mul(double(y) / s, eb))));
    }
  }
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
