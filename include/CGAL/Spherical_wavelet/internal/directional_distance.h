// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// The directional distance of eq. 11 (DESIGN §6) as a CGAL spatial-searching
// distance, so that `K_neighbor_search` finds its exact minimum: the kd-tree
// prunes a box as soon as a lower bound of d_φ over the box exceeds the best.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_DIRECTIONAL_DISTANCE_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_DIRECTIONAL_DISTANCE_H

#include <CGAL/Dimension.h>
#include <CGAL/Kd_tree_rectangle.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// A node's query: its position p, its unit normal n (the deformation
/// direction), the weight w of the |l| term, and the range |N| = |p − center|.
struct Directional_query {
  std::array<double, 3> p;
  std::array<double, 3> n;
  double w;
  double range;
};

/// d_φ(q) = |n × l| + w·|l| with l = q − p, for |l| < range; +∞ beyond (eq. 11).
/// The first term is the distance from q to the line through p along n.
/// Keys are point indices into `points` (index-based kd-tree).
template <class PointArray>
class Directional_distance {
public:
  using FT = double;
  using D = CGAL::Dimension_tag<3>;
  using Query_item = Directional_query;
  using Point_d = std::size_t;

  static constexpr double infinity() { return std::numeric_limits<double>::max(); }

  explicit Directional_distance(const PointArray* points = nullptr) : pts_(points) {}

  double transformed_distance(const Query_item& q, std::size_t i) const {
    const auto& x = (*pts_)[i];
    const double l[3] = {x[0] - q.p[0], x[1] - q.p[1], x[2] - q.p[2]};
    const double L = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    if (!(L < q.range)) return infinity();
    return line_distance(q, l) + q.w * L;
  }

  /// Lower bound over the box: (distance from the line to the box's bounding
  /// sphere) + w·(distance from p to the box); +∞ when the box is out of range.
  template <class Rect>
  double min_distance_to_rectangle(const Query_item& q, const Rect& r) const {
    double d2 = 0, c[3], h2 = 0;
    for (int i = 0; i < 3; ++i) {
      const double lo = r.min_coord(i), hi = r.max_coord(i);
      const double e = q.p[i] < lo ? lo - q.p[i] : (q.p[i] > hi ? q.p[i] - hi : 0.0);
      d2 += e * e;
      c[i] = 0.5 * (lo + hi) - q.p[i];
      h2 += 0.25 * (hi - lo) * (hi - lo);
    }
    const double dp = std::sqrt(d2);
    if (!(dp < q.range)) return infinity();
    const double dl = line_distance(q, c) - std::sqrt(h2);
    return (dl > 0 ? dl : 0.0) + q.w * dp;
  }

  template <class Rect>
  double max_distance_to_rectangle(const Query_item& q, const Rect& r) const {
    double d2 = 0, c[3], h2 = 0;
    for (int i = 0; i < 3; ++i) {
      const double lo = r.min_coord(i), hi = r.max_coord(i);
      const double e = std::max(std::abs(q.p[i] - lo), std::abs(q.p[i] - hi));
      d2 += e * e;
      c[i] = 0.5 * (lo + hi) - q.p[i];
      h2 += 0.25 * (hi - lo) * (hi - lo);
    }
    return line_distance(q, c) + std::sqrt(h2) + q.w * std::sqrt(d2);
  }

  double transformed_distance(double d) const { return d; }
  double inverse_of_transformed_distance(double d) const { return d; }

private:
  static double line_distance(const Query_item& q, const double* l) {
    const double x = q.n[1] * l[2] - q.n[2] * l[1];
    const double y = q.n[2] * l[0] - q.n[0] * l[2];
    const double z = q.n[0] * l[1] - q.n[1] * l[0];
    return std::sqrt(x * x + y * y + z * z);
  }
  const PointArray* pts_;
};

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
