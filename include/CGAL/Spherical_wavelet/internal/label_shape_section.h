// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file label_shape_section.h
/// \brief 2-D step of the shape labelling: the tag of one slice (circle /
/// ellipse / polygon / irregular) from its points projected on the slice plane.
/// The rules are spelled out in doc/labelling.md.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_LABEL_SHAPE_SECTION_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_LABEL_SHAPE_SECTION_H

#include <CGAL/Spherical_wavelet/Shape_label.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {

namespace internal {

using Point_2d = std::array<double, 2>;

/// Ray-casting radius of a convex polygon containing the origin, in direction (c, s).
inline double convex_radius(const std::vector<Point_2d>& poly, double c, double s) {
  double best = HUGE_VAL;
  for (std::size_t i = 0, m = poly.size(); i < m; ++i) {
    const Point_2d& a = poly[i];
    const Point_2d& b = poly[(i + 1) % m];
    // outward normal of the counter-clockwise edge ab, unnormalised
    const double nx = b[1] - a[1], ny = a[0] - b[0];
    const double along = nx * c + ny * s;
    if (along > 0) best = std::min(best, (nx * a[0] + ny * a[1]) / along);
  }
  return best;
}

inline double segment_distance(const Point_2d& p, const Point_2d& a, const Point_2d& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

/// Douglas–Peucker on indices a..b: marks in `keep` every index the recursion
/// keeps, `deviation(k, a, b)` being the distance of k from the chord a–b.
template <class Deviation>
void douglas_peucker(std::size_t a, std::size_t b, double tol, const Deviation& deviation, std::vector<char>& keep) {
  std::vector<std::pair<std::size_t, std::size_t>> todo{{a, b}}; // explicit stack: no deep recursion
  while (!todo.empty()) {
    std::tie(a, b) = todo.back();
    todo.pop_back();
    double worst = tol;
    std::size_t w = a;
    for (std::size_t k = a + 1; k < b; ++k) {
      const double d = deviation(k, a, b);
      if (d > worst) worst = d, w = k;
    }
    if (w != a) {
      keep[w] = 1;
      todo.push_back({a, w});
      todo.push_back({w, b});
    }
  }
}

/// Corners of a closed polygon (centerd on the origin): Douglas–Peucker from two
/// far-apart vertices, then corners closer than `tol` to the chord of their neighbors are
/// dropped (the start vertex of the recursion need not be a corner).
inline std::vector<Point_2d> polygon_corners(const std::vector<Point_2d>& hull, double tol) {
  const std::size_t m = hull.size();
  // far-apart start vertices in O(m): farthest from the center, then farthest from it
  const auto farthest = [&](const Point_2d& from) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < m; ++i)
      if (std::hypot(hull[i][0] - from[0], hull[i][1] - from[1]) >
          std::hypot(hull[best][0] - from[0], hull[best][1] - from[1]))
        best = i;
    return best;
  };
  std::size_t i0 = farthest({0, 0}), i1 = farthest(hull[i0]);
  if (i1 < i0) std::swap(i0, i1);
  // indices beyond m wrap around, so the second chain is i1..i0 + m
  std::vector<char> wrapped(2 * m, 0);
  const auto deviation = [&](std::size_t k, std::size_t a, std::size_t b) {
    return segment_distance(hull[k % m], hull[a % m], hull[b % m]);
  };
  douglas_peucker(i0, i1, tol, deviation, wrapped);
  douglas_peucker(i1, i0 + m, tol, deviation, wrapped);
  std::vector<char> keep(m, 0);
  keep[i0] = keep[i1] = 1;
  for (std::size_t k = 0; k < 2 * m; ++k)
    if (wrapped[k]) keep[k % m] = 1;
  std::vector<Point_2d> corners;
  for (std::size_t i = 0; i < m; ++i)
    if (keep[i]) corners.push_back(hull[i]);
  for (bool changed = true; changed && corners.size() > 3;) {
    changed = false;
    for (std::size_t i = 0; i < corners.size() && corners.size() > 3; ++i) {
      const std::size_t n = corners.size();
      if (segment_distance(corners[i], corners[(i + n - 1) % n], corners[(i + 1) % n]) < tol) {
        corners.erase(corners.begin() + std::ptrdiff_t(i));
        changed = true;
      }
    }
  }
  return corners;
}

/// Classifies one slice from its projected points (coordinates in the slice plane).
/// Fills every field of `Slice_label` except `position` and `center`; the hull
/// centroid goes to `center` in plane coordinates.
inline Slice_label classify_section(const std::vector<Point_2d>& pts, std::size_t min_points, Point_2d& center) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  Slice_label out;
  out.number_of_points = pts.size();
  if (pts.size() < std::max<std::size_t>(min_points, 3)) return out;

  // Work relative to the mean: the slice may lie far from the origin.
  double mx = 0, my = 0;
  for (const Point_2d& p : pts) mx += p[0], my += p[1];
  mx /= double(pts.size()), my /= double(pts.size());
  std::vector<K::Point_2> in;
  in.reserve(pts.size());
  for (const Point_2d& p : pts) in.emplace_back(p[0] - mx, p[1] - my);
  std::vector<K::Point_2> h;
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(h)); // counter-clockwise
  const std::size_t m = h.size();
  if (m < 3) return out;

  // Area moments of the hull polygon (filled), so that a filled slice (a cap)
  // and a ring of points of the same outline get the same size and ellipse.
  double A = 0, cx = 0, cy = 0, sxx = 0, syy = 0, sxy = 0, P = 0, extent = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const double x0 = h[i].x(), y0 = h[i].y(), x1 = h[(i + 1) % m].x(), y1 = h[(i + 1) % m].y();
    const double a = x0 * y1 - x1 * y0;
    A += a;
    cx += (x0 + x1) * a;
    cy += (y0 + y1) * a;
    sxx += (x0 * x0 + x0 * x1 + x1 * x1) * a;
    syy += (y0 * y0 + y0 * y1 + y1 * y1) * a;
    sxy += (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * a;
    P += std::hypot(x1 - x0, y1 - y0);
    extent = std::max(extent, std::hypot(x0, y0));
  }
  A /= 2;
  if (!(A > 1e-12 * extent * extent)) return out; // collinear points: no outline
  cx /= 6 * A, cy /= 6 * A;
  const double cxx = sxx / (12 * A) - cx * cx, cyy = syy / (12 * A) - cy * cy,
               cxy = sxy / (24 * A) - cx * cy;
  // eigen-decomposition of the 2x2 covariance [cxx cxy; cxy cyy]
  const double half_tr = (cxx + cyy) / 2, det_root = std::hypot((cxx - cyy) / 2, cxy);
  const double l1 = half_tr + det_root, l2 = std::max(half_tr - det_root, 0.0);
  const double ang = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  const double ux = std::cos(ang), uy = std::sin(ang);
  // an ellipse of semi-axes a, b has area variances a^2/4, b^2/4
  const double sa = 2 * std::sqrt(l1), sb = 2 * std::sqrt(l2);

  out.area = A;
  out.perimeter = P;
  out.radius = std::sqrt(A / CGAL_PI);
  out.axis_ratio = sb / sa;
  center = {cx + mx, cy + my};

  // Points and hull mapped so that the hull's inertia ellipse is the unit circle:
  // any ellipse becomes a circle and any polygon stays a polygon with as many corners.
  const auto normalise = [&](const K::Point_2& p) {
    const double x = p.x() - cx, y = p.y() - cy;
    return Point_2d{(x * ux + y * uy) / sa, (-x * uy + y * ux) / sb};
  };
  std::vector<Point_2d> all(in.size()), q(m);
  std::transform(in.begin(), in.end(), all.begin(), normalise);
  std::transform(h.begin(), h.end(), q.begin(), normalise);
  const int K_dirs = Section_rules::radial_samples;
  std::vector<double> rho(K_dirs);
  double mean = 0;
  for (int k = 0; k < K_dirs; ++k) {
    const double t = 2 * CGAL_PI * k / K_dirs;
    rho[k] = convex_radius(q, std::cos(t), std::sin(t));
    mean += rho[k] / K_dirs;
  }
  double e = 0;
  for (double r : rho) e += (r / mean - 1) * (r / mean - 1);
  const double ellipse_error = std::sqrt(e / K_dirs);

  // A concave outline (or a sector without points) leaves hull edges whose middle
  // is far from every point: no convex primitive describes it.
  double gap = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Point_2d &a = q[i], &b = q[(i + 1) % m];
    // the edge's ends are points, so only an edge longer than 2 x max_gap can qualify
    if (std::hypot(b[0] - a[0], b[1] - a[1]) <= 2 * Section_rules::max_gap) continue;
    const Point_2d mid{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
    double nearest = HUGE_VAL;
    for (const Point_2d& p : all) nearest = std::min(nearest, std::hypot(p[0] - mid[0], p[1] - mid[1]));
    gap = std::max(gap, nearest);
  }
  if (gap > Section_rules::max_gap) {
    out.shape = Section_shape::irregular;
    out.fit_error = ellipse_error;
    return out;
  }
  if (ellipse_error <= Section_rules::ellipse_tolerance) {
    out.shape = out.axis_ratio >= Section_rules::circle_ratio ? Section_shape::circle : Section_shape::ellipse;
    out.fit_error = ellipse_error;
    return out;
  }
  const std::vector<Point_2d> corners = polygon_corners(q, Section_rules::polygon_tolerance);
  if (int(corners.size()) <= Section_rules::max_polygon_sides) {
    double s = 0;
    for (const Point_2d& p : q) {
      double d = HUGE_VAL;
      for (std::size_t i = 0, n = corners.size(); i < n; ++i)
        d = std::min(d, segment_distance(p, corners[i], corners[(i + 1) % n]));
      s += d * d;
    }
    out.shape = Section_shape::polygon;
    out.sides = int(corners.size());
    out.fit_error = std::sqrt(s / double(m));
    return out;
  }
  out.shape = Section_shape::irregular;
  out.fit_error = ellipse_error;
  return out;
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
