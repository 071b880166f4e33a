// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Value_traits.h
/// \ingroup PkgSphericalWaveletTransform
/// \brief How the transform does arithmetic on the values it carries.
///
/// The transform needs a vector space: `add(a, b)`, `sub(a, b)`, `scale(s, a)`
/// and `zero()`. `Value_traits<T>` gives them for
/// - any type with `+`, `-` and `double * T` (double, `CGAL::Vector_3`, Eigen
///   fixed-size vectors, ...) whose zero is `T{}` or one of the cases of `zero()`,
/// - `std::array<double, N>` (component-wise),
/// - `CGAL::Point_3<K>` (treated as its vector from the origin: the transform
///   only forms affine combinations, whose weights sum to 1).
/// Specialise it for your own type.
#ifndef CGAL_SPHERICAL_WAVELET_VALUE_TRAITS_H
#define CGAL_SPHERICAL_WAVELET_VALUE_TRAITS_H

#include <CGAL/Origin.h>
#include <CGAL/Point_3.h>
#include <CGAL/Vector_3.h>

#include <array>
#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletTransform
 *  @{ */

namespace internal {
/// Fixed-size Eigen vectors and matrices: `T::Zero()` with no size argument.
template <class T, class = void>
struct is_fixed_size_eigen : std::false_type {};
template <class T>
struct is_fixed_size_eigen<T, std::void_t<decltype(T::Zero()), decltype(T::SizeAtCompileTime)>>
    : std::integral_constant<bool, (T::SizeAtCompileTime > 0)> {};
template <class T>
struct is_cgal_vector_3 : std::false_type {};
template <class K>
struct is_cgal_vector_3<CGAL::Vector_3<K>> : std::true_type {};
} // namespace internal

/// Generic case: `T` has `+`, `-` and `double * T`.
/// \cgalModels{ValueTraits}
template <class T>
struct Value_traits {
  /// The additive identity: `T(0)` for arithmetic types, `T::Zero()` for
  /// fixed-size Eigen types, `CGAL::NULL_VECTOR` for `CGAL::Vector_3`, else `T{}`,
  /// which must then be the zero of your type (specialise `Value_traits` if not).
  /// Never `T()` scaled by 0: a default-constructed `Vector_3` or Eigen vector
  /// holds indeterminate coordinates, and 0 · NaN is NaN.
  static T zero() {
    if constexpr (std::is_arithmetic<T>::value) return T(0);
    else if constexpr (internal::is_fixed_size_eigen<T>::value) return T::Zero();
    else if constexpr (internal::is_cgal_vector_3<T>::value) return T(CGAL::NULL_VECTOR);
    else return T{};
  }
  /// a + b.
  static T add(const T& a, const T& b) { return a + b; }
  /// a − b.
  static T sub(const T& a, const T& b) { return a - b; }
  /// s · a.
  static T scale(double s, const T& a) { return s * a; }
};

/// `double`: plain arithmetic.
/// \cgalModels{ValueTraits}
template <>
struct Value_traits<double> {
  /// The additive identity.
  static double zero() { return 0.0; }
  /// a + b.
  static double add(double a, double b) { return a + b; }
  /// a − b.
  static double sub(double a, double b) { return a - b; }
  /// s · a.
  static double scale(double s, double a) { return s * a; }
};

/// `std::array<FT, N>`: component-wise.
/// \cgalModels{ValueTraits}
template <class FT, std::size_t N>
struct Value_traits<std::array<FT, N>> {
  using T = std::array<FT, N>; ///< the value type
  /// The additive identity.
  static T zero() {
    T r;
    r.fill(FT(0));
    return r;
  }
  /// a + b.
  static T add(const T& a, const T& b) {
    T r;
    for (std::size_t i = 0; i < N; ++i) r[i] = a[i] + b[i];
    return r;
  }
  /// a − b.
  static T sub(const T& a, const T& b) {
    T r;
    for (std::size_t i = 0; i < N; ++i) r[i] = a[i] - b[i];
    return r;
  }
  /// s · a.
  static T scale(double s, const T& a) {
    T r;
    for (std::size_t i = 0; i < N; ++i) r[i] = FT(s) * a[i];
    return r;
  }
};

/// `CGAL::Point_3<K>`: coordinates treated as the vector from the origin.
/// \cgalModels{ValueTraits}
template <class K>
struct Value_traits<CGAL::Point_3<K>> {
  using T = CGAL::Point_3<K>; ///< the value type
  /// The additive identity.
  static T zero() { return T(0, 0, 0); }
  /// a + b.
  static T add(const T& a, const T& b) { return T(a.x() + b.x(), a.y() + b.y(), a.z() + b.z()); }
  /// a − b.
  static T sub(const T& a, const T& b) { return T(a.x() - b.x(), a.y() - b.y(), a.z() - b.z()); }
  /// s · a.
  static T scale(double s, const T& a) { return T(s * a.x(), s * a.y(), s * a.z()); }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
