// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file internal/color.h
/// \brief A color channel's value (RGB in [0, 1]) as the value of a vertex color
/// map: `CGAL::IO::Color` (what CGAL's OFF and PLY writers take) or the value itself.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_COLOR_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_COLOR_H

#include <CGAL/IO/Color.h>

#include <array>
#include <cmath>
#include <type_traits>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// RGB in [0, 1] to 8-bit color, rounded; below 0 (and NaN) is 0, above 1 is 255.
inline CGAL::IO::Color to_color(const std::array<double, 3>& c) {
  auto u = [](double x) {
    if (!(x > 0)) return (unsigned char)0; // also NaN
    if (x >= 1) return (unsigned char)255;
    return (unsigned char)std::lround(x * 255.0);
  };
  return CGAL::IO::Color(u(c[0]), u(c[1]), u(c[2]));
}

/// `c` as a value of type `Value`: `CGAL::IO::Color` (`to_color`), or anything
/// constructible from the array itself.
template <class Value>
Value color_value(const std::array<double, 3>& c) {
  if constexpr (std::is_same<Value, CGAL::IO::Color>::value) return to_color(c);
  else return Value(c);
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
