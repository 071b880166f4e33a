// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file parameters.h
/// \ingroup PkgSphericalWaveletNamedParameters
/// \brief Named parameters of the package, chainable in the CGAL way.
///
/// \code
///   namespace SWP = CGAL::Spherical_wavelet::parameters;
///   // points: std::vector<std::pair<Point_3, Vector_3>>
///   fit_geodesic_dome(points, SWP::level(6).damping(0.3).point_map(CGAL::First_of_pair_property_map<Pair>()));
/// \endcode
/// The package's own names chain with each other in any order, and CGAL's own
/// names (`point_map`, `geom_traits`, ...) may follow them. CGAL's names cannot
/// be followed by ours: start the chain with the package's names.
/// The full list is in `internal/parameters_interface.h`.
#ifndef CGAL_SPHERICAL_WAVELET_PARAMETERS_H
#define CGAL_SPHERICAL_WAVELET_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletNamedParameters
 *  @{ */

namespace internal_np {
/// One tag per name of internal/parameters_interface.h.
#define CGAL_SW_add_named_parameter(X, Y, Z) enum X { Y };
#include <CGAL/Spherical_wavelet/internal/parameters_interface.h>
#undef CGAL_SW_add_named_parameter
} // namespace internal_np

/// A CGAL named-parameter pack that also offers the package's own names as
/// member functions. It *is a* `CGAL::Named_function_parameters`, so
/// `CGAL::parameters::get_parameter()` reads it and CGAL's names chain after it.
/// The names, their types and the functions that read them are listed on
/// \ref SWNamedParameters.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base> {
  using Cgal_base = CGAL::Named_function_parameters<T, Tag, Base>; ///< the CGAL pack it extends
  using self = Named_parameters<T, Tag, Base>;                      ///< this type
  /// A pack holding only `v` under `Tag`.
  Named_parameters(const T& v) : Cgal_base(v) {}
  /// `v` under `Tag`, chained in front of `b`.
  Named_parameters(const T& v, const Base& b) : Cgal_base(v, b) {}

/// One chaining member per name: `.Z(value)` adds the name to the pack.
#define CGAL_SW_add_named_parameter(X, Y, Z)                                     \
  template <typename K>                                                          \
  Named_parameters<K, internal_np::X, self> Z(const K& k) const {                \
    return Named_parameters<K, internal_np::X, self>(k, *this);                  \
  }
#include <CGAL/Spherical_wavelet/internal/parameters_interface.h>
#undef CGAL_SW_add_named_parameter
};

namespace parameters {

using CGAL::parameters::choose_parameter;
using CGAL::parameters::default_values;
using CGAL::parameters::get_parameter;
using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::is_default_parameter;

/// One free function per name: `parameters::Z(value)` starts a pack.
#define CGAL_SW_add_named_parameter(X, Y, Z)                                     \
  template <typename K>                                                          \
  Named_parameters<K, internal_np::X> Z(const K& k) {                            \
    return Named_parameters<K, internal_np::X>(k);                               \
  }
#include <CGAL/Spherical_wavelet/internal/parameters_interface.h>
#undef CGAL_SW_add_named_parameter

} // namespace parameters
/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
