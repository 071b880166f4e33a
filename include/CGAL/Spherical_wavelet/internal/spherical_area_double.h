// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// Spherical and planar triangle areas in doubles (DESIGN §3).
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_SPHERICAL_AREA_DOUBLE_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_SPHERICAL_AREA_DOUBLE_H

#include <CGAL/Spherical_wavelet/internal/geometry.h>

#include <array>
#include <cmath>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// Spherical excess of the triangle (a, b, c) of unit vectors, Van Oosterom–Strackee:
/// tan(E/2) = a·(b×c) / (1 + a·b + b·c + c·a), with the numerator in its edge form
/// a·((b−a)×(c−a)): equal in exact arithmetic, but the differences are exact-ish for
/// close points, so the triple product does not cancel (doc/DESIGN.md §3 compares the two
/// forms; the double vertices' own rounding adds ≈ 2^j·2^-52:
/// Policies/Weighting/Spherical_area.h).
inline double spherical_triangle_area(const V3& a, const V3& b, const V3& c) {
  const double num = dot(a, cross(sub(b, a), sub(c, a)));
  const double den = 1.0 + dot(a, b) + dot(b, c) + dot(c, a);
  return 2.0 * std::atan2(num, den);
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
