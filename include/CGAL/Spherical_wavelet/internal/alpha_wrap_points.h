// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// CGAL's alpha wrap of a point set, with the point set's two frequent queries
// answered from a uniform grid.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_ALPHA_WRAP_POINTS_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_ALPHA_WRAP_POINTS_H

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/alpha_wrap_3.h>
#include <CGAL/version.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

// The grid oracle plugs into CGAL's internal Alpha_wrap_3 class, whose oracle
// interface is that of CGAL 5.5; on other versions CGAL's own function runs.
#if CGAL_VERSION_NR >= 1050500000 && CGAL_VERSION_NR < 1050600000
#define CGAL_SPHERICAL_WAVELET_GRID_WRAP_ORACLE 1
#endif

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

#ifdef CGAL_SPHERICAL_WAVELET_GRID_WRAP_ORACLE
/// CGAL's point set oracle for `Alpha_wraps_3::internal::Alpha_wrap_3`, with its
/// two queries of the flood fill (does a ball contain a point, does a Delaunay
/// cell meet a point) answered by scanning the cells of a uniform grid that the
/// query's box meets; the closest-point queries, and cells whose box spans many
/// grid cells, go to CGAL's AABB tree as before. The answers are the same: each
/// point the grid leaves in is tested with the predicate the tree's traversal
/// calls (`Alpha_wrap_AABB_traits::Do_intersect_3`), and whether some point
/// passes does not depend on the order they are tested in. With CGAL's oracle
/// the two queries take about 70 % of a wrap's time on CGAL's data clouds, most
/// of it in the tree's box-against-triangle tests.
class Grid_point_set_oracle : public CGAL::Alpha_wraps_3::internal::Point_set_oracle<CGAL::Epick> {
  using Base = CGAL::Alpha_wraps_3::internal::Point_set_oracle<CGAL::Epick>;
  using Point = CGAL::Epick::Point_3;
  using Ball = CGAL::Alpha_wraps_3::internal::Ball_3<CGAL::Epick>;

public:
  using Geom_traits = Base::Geom_traits;

  /// `points` not empty; `cell` the grid's cell size (> 0), enlarged when the
  /// grid would have more than `max_cells` cells
  Grid_point_set_oracle(const std::vector<Point>& points, double cell, std::size_t max_cells = std::size_t(1) << 22)
      : Base(CGAL::Epick()) {
    this->add_point_set(points);
    const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
    double hi[3];
    for (int c = 0; c < 3; ++c) lo_[c] = box.min(c), hi[c] = box.max(c);
    const double side = std::max(hi[0] - lo_[0], std::max(hi[1] - lo_[1], hi[2] - lo_[2]));
    h_ = cell > 0 && std::isfinite(cell) ? cell : side > 0 ? side : 1.0;
    for (;;) { // counted in doubles: a tiny cell must not overflow the counts
      double total = 1;
      for (int c = 0; c < 3; ++c) total *= std::floor((hi[c] - lo_[c]) / h_) + 1;
      if (total <= double(max_cells)) break;
      h_ *= std::max(1.25, std::cbrt(total / double(max_cells)));
    }
    for (int c = 0; c < 3; ++c) {
      n_[c] = std::int64_t(std::floor((hi[c] - lo_[c]) / h_)) + 1;
      // a point whose `index` is k lies in [lo + k·h, lo + (k + 1)·h] up to the
      // rounding of (x − lo) / h and of these bounds: far less than this
      slack_[c] = 1e-6 * h_ + 1e-13 * std::max(std::abs(lo_[c]), std::abs(lo_[c] + double(n_[c]) * h_));
    }
    // counting sort of the points by cell
    std::vector<std::uint32_t> key(points.size());
    start_.assign(std::size_t(n_[0] * n_[1] * n_[2]) + 1, 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::int64_t k[3];
      for (int c = 0; c < 3; ++c) k[c] = index(points[i][c], c);
      key[i] = std::uint32_t((k[2] * n_[1] + k[1]) * n_[0] + k[0]);
      ++start_[key[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    sorted_.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) sorted_[fill[key[i]]++] = points[i];
  }

  /// does the closed ball contain a point
  bool do_intersect(const Ball& ball) const {
    const auto& s = ball.boundary();
    const double r2 = s.squared_radius();
    // a box a little larger than the ball's: the grid only selects the points to test
    const double r = std::sqrt(r2) * (1 + 1e-9);
    const Point& o = s.center();
    std::int64_t a[3], b[3];
    for (int c = 0; c < 3; ++c) {
      const double rc = r + 1e-12 * std::abs(o[c]); // and the rounding of o ± r
      a[c] = index(o[c] - rc, c), b[c] = index(o[c] + rc, c);
    }
    const auto test = this->geom_traits().do_intersect_3_object();
    for (std::int64_t z = a[2]; z <= b[2]; ++z)
      for (std::int64_t y = a[1]; y <= b[1]; ++y) {
        const std::size_t row = std::size_t((z * n_[1] + y) * n_[0]);
        for (std::uint32_t i = start_[row + std::size_t(a[0])], e = start_[row + std::size_t(b[0]) + 1]; i < e; ++i) {
          const Point& p = sorted_[i];
          const double dx = p.x() - o.x(), dy = p.y() - o.y(), dz = p.z() - o.z();
          // clearly outside: no need of the exact predicate
          if (dx * dx + dy * dy + dz * dz > r2 * (1 + 1e-9)) continue;
          if (test(ball, p)) return true;
        }
      }
    return false;
  }

  /// does the Delaunay cell meet a point (inside it, or on a face not shared with
  /// an outside cell: CGAL's predicate)
  template <class K>
  bool do_intersect(const CGAL::Alpha_wraps_3::internal::Tetrahedron_with_outside_info<K>& q) const {
    const CGAL::Bbox_3& box = q.m_bbox;
    std::int64_t a[3], b[3];
    std::size_t cells = 1;
    for (int c = 0; c < 3; ++c) {
      a[c] = index(box.min(c), c), b[c] = index(box.max(c), c);
      cells *= std::size_t(b[c] - a[c] + 1);
    }
    if (cells > max_scanned_cells) return Base::do_intersect(q);
    // The cell's face planes, oriented towards its inside, to pass over the grid
    // cells that lie clearly outside one of them. The margins bound the rounding
    // of the normal (its terms' magnitudes `mag`) and of the products many times
    // over; a plane whose side is not certain is not used.
    std::array<std::array<double, 4>, 4> plane;
    int planes = 0;
    for (int f = 0; f < 4; ++f) {
      const Point &p = q.m_tet[(f + 1) & 3], &u = q.m_tet[(f + 2) & 3], &v = q.m_tet[(f + 3) & 3], &w = q.m_tet[f];
      const double e1[3] = {u.x() - p.x(), u.y() - p.y(), u.z() - p.z()};
      const double e2[3] = {v.x() - p.x(), v.y() - p.y(), v.z() - p.z()};
      double n[3], mag[3];
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        n[i] = e1[j] * e2[k] - e1[k] * e2[j];
        mag[i] = std::abs(e1[j] * e2[k]) + std::abs(e1[k] * e2[j]);
      }
      double side = 0, side_margin = 0, reach = 0;
      for (int i = 0; i < 3; ++i) {
        side += n[i] * (w[i] - p[i]);
        side_margin += mag[i] * (std::abs(w[i]) + std::abs(p[i]));
        // |x| + |p| along axis i for any x in the grid
        reach += mag[i] * (std::abs(p[i]) + std::max(std::abs(lo_[i]), std::abs(lo_[i] + double(n_[i] + 1) * h_)));
      }
      if (!std::isfinite(side) || !std::isfinite(reach) || !(std::abs(side) > 1e-8 * side_margin)) continue;
      if (side < 0)
        for (double& x : n) x = -x;
      plane[std::size_t(planes++)] = {n[0], n[1], n[2], n[0] * p.x() + n[1] * p.y() + n[2] * p.z() - 1e-8 * reach};
    }
    const auto test = this->geom_traits().do_intersect_3_object();
    for (std::int64_t z = a[2]; z <= b[2]; ++z)
      for (std::int64_t y = a[1]; y <= b[1]; ++y) {
        const std::size_t row = std::size_t((z * n_[1] + y) * n_[0]);
        for (std::int64_t x = a[0]; x <= b[0]; ++x) {
          const std::size_t c = row + std::size_t(x);
          if (start_[c] == start_[c + 1]) continue;
          // the grid cell's corner furthest along each plane's normal, the cell
          // widened by `slack_` against the rounding of `index`
          const double cmin[3] = {lo_[0] + double(x) * h_ - slack_[0], lo_[1] + double(y) * h_ - slack_[1],
                                  lo_[2] + double(z) * h_ - slack_[2]};
          bool outside = false;
          for (int k = 0; k < planes && !outside; ++k) {
            const auto& pl = plane[std::size_t(k)];
            double far = 0;
            for (int i = 0; i < 3; ++i)
              far += pl[std::size_t(i)] * (cmin[i] + (pl[std::size_t(i)] > 0 ? h_ + 2 * slack_[i] : 0.0));
            outside = far < pl[3];
          }
          if (outside) continue;
          for (std::uint32_t i = start_[c]; i < start_[c + 1]; ++i) {
            const Point& x = sorted_[i];
            bool out = false;
            for (int k = 0; k < planes && !out; ++k) {
              const auto& pl = plane[std::size_t(k)];
              out = pl[0] * x.x() + pl[1] * x.y() + pl[2] * x.z() < pl[3];
            }
            if (!out && test(q, x)) return true;
          }
        }
      }
    return false;
  }

private:
  // a cell whose box spans more grid cells than this asks the tree
  static constexpr std::size_t max_scanned_cells = 8192;

  // the grid index along axis c of coordinate x, clamped to the grid: a point
  // of the set at x lies in the cell of that index
  std::int64_t index(double x, int c) const {
    const double t = std::floor((x - lo_[c]) / h_);
    if (!(t > 0)) return 0; // below, or NaN
    if (t >= double(n_[c] - 1)) return n_[c] - 1;
    return std::int64_t(t);
  }

  double lo_[3] = {0, 0, 0};
  double h_ = 1;
  double slack_[3] = {0, 0, 0};
  std::int64_t n_[3] = {1, 1, 1};
  std::vector<std::uint32_t> start_; // the points of cell c: sorted_[start_[c] .. start_[c + 1])
  std::vector<Point> sorted_;
};
#endif

/// `CGAL::alpha_wrap_3(points, alpha, offset, out)`, the same surface, with the
/// grid oracle on CGAL 5.5.
template <class OutputMesh>
void alpha_wrap_points(const std::vector<CGAL::Epick::Point_3>& points, double alpha, double offset, OutputMesh& out) {
#ifdef CGAL_SPHERICAL_WAVELET_GRID_WRAP_ORACLE
  // the grid's lists hold 32-bit offsets; no points: CGAL's empty wrap
  if (points.empty() || points.size() >= std::size_t(std::numeric_limits<std::uint32_t>::max())) {
    CGAL::alpha_wrap_3(points, alpha, offset, out);
    return;
  }
  // cells of alpha: a Delaunay cell of the wrap's size spans one to three per
  // axis, an offset ball one or two (finer cells cost more in the cells' scan
  // than they save in points tested)
  const Grid_point_set_oracle oracle(points, alpha);
  CGAL::Alpha_wraps_3::internal::Alpha_wrap_3<Grid_point_set_oracle> wrap(oracle);
  wrap(alpha, offset, out);
#else
  CGAL::alpha_wrap_3(points, alpha, offset, out);
#endif
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
