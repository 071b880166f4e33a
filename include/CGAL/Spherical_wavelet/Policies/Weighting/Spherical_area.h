// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Spherical_area.h
/// \ingroup PkgSphericalWaveletWeighting
/// \brief A `WeightingPolicy` (weighting.h): α = the spherical excess of the facet, in doubles.
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_WEIGHTING_SPHERICAL_AREA_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_WEIGHTING_SPHERICAL_AREA_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/internal/spherical_area_double.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletWeighting
 *  @{ */

/// Spherical excess in doubles (eq. 12/16 with the closed formula of
/// Van Oosterom–Strackee, edge form of the numerator) of the hierarchy's double
/// vertices. Its relative error against the exact area of the ideal facet
/// (`Exact_spherical_area`) grows like 2^j·2^-52 (the test
/// `Weighting.SphericalAreaErrorPerLevelOnDeepFacets` holds it to 4·2^j·2^-52;
/// doc/weighting_study.md gives the measured values). Nearly all of it is the
/// rounding of the vertices seen through edges of length ≈ 2^-j, not the formula
/// (doc/DESIGN.md §3).
/// \cgalModels{WeightingPolicy}
struct Spherical_area {
  static constexpr bool is_uniform = false; ///< needs areas
  static constexpr bool is_rotation_symmetric = true; ///< a function of the facet's shape only
  /// "spherical"
  std::string name() const { return "spherical"; }
  /// Spherical areas (doubles) of the F_level facets of `level`.
  std::vector<double> facet_areas(const Icosahedral_hierarchy& h, int level) const {
    std::vector<double> a(number_of_facets(level));
    const auto& V = h.vertices();
    const auto& F = h.facets(level);
    for (std::size_t k = 0; k < a.size(); ++k)
      a[k] = internal::spherical_triangle_area(V[F[k][0]], V[F[k][1]], V[F[k][2]]);
    return a;
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
