// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file internal/geometry.h
/// \brief The small vector geometry every stage uses, written once: 3-vectors
/// of doubles as `std::array<double, 3>` (the flat arrays the stages exchange),
/// their arithmetic, a triangle's unit normal with a fallback, and the diagonal
/// of a bounding box.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_GEOMETRY_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_GEOMETRY_H

#include <array>
#include <cmath>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// A point or vector of R³ in doubles.
using V3 = std::array<double, 3>;

inline V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 mul(double s, const V3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const V3& a) { return std::sqrt(dot(a, a)); }
/// |a − b|.
inline double distance(const V3& a, const V3& b) { return norm(sub(a, b)); }
/// a / |a| (each coordinate divided: exact for the axes); a non-finite vector for a = 0.
inline V3 unit(const V3& a) {
  const double n = norm(a);
  return {a[0] / n, a[1] / n, a[2] / n};
}
/// The triple product a · (b × c).
inline double det(const V3& a, const V3& b, const V3& c) { return dot(a, cross(b, c)); }
/// Area of the flat triangle (a, b, c).
inline double triangle_area(const V3& a, const V3& b, const V3& c) { return 0.5 * norm(cross(sub(b, a), sub(c, a))); }

/// Whether the triangle (a, b, c) has a normal, and if so its unit normal in `n`,
/// counter-clockwise seen from where it points. It has none when degenerate:
/// |(b−a)×(c−a)| at most 1e-12 of |b−a|² + |c−a|² (scale-free: flat to rounding,
/// whatever the units).
inline bool unit_triangle_normal(const V3& a, const V3& b, const V3& c, V3& n) {
  const V3 u = sub(b, a), v = sub(c, a), m = cross(u, v);
  const double len = norm(m);
  if (!(len > 1e-12 * (dot(u, u) + dot(v, v)))) return false;
  n = {m[0] / len, m[1] / len, m[2] / len};
  return true;
}

/// The unit normal of `unit_triangle_normal`, or `fallback` when there is none.
inline V3 triangle_normal_or(const V3& a, const V3& b, const V3& c, const V3& fallback) {
  V3 n;
  return unit_triangle_normal(a, b, c, n) ? n : fallback;
}

/// Diagonal of the box with corners `lo` and `hi` (any indexable triples).
template <class A, class B>
double box_diagonal(const A& lo, const B& hi) {
  const double dx = double(hi[0]) - double(lo[0]), dy = double(hi[1]) - double(lo[1]), dz = double(hi[2]) - double(lo[2]);
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// Diagonal of a box stored as (xmin, ymin, zmin, xmax, ymax, zmax).
inline double box_diagonal(const std::array<double, 6>& b) {
  return box_diagonal(V3{b[0], b[1], b[2]}, V3{b[3], b[4], b[5]});
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
