// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Planar_area.h
/// \ingroup PkgSphericalWaveletWeighting
/// \brief A `WeightingPolicy` (weighting.h): α = the area of the flat triangle through the facet's vertices.
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_WEIGHTING_PLANAR_AREA_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_WEIGHTING_PLANAR_AREA_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletWeighting
 *  @{ */

/// Area of the flat triangle through the facet's 3 vertices. An approximation:
/// the 4 children's flat areas do not sum to the parent's (the gap shrinks about
/// 4× a level).
/// \cgalModels{WeightingPolicy}
struct Planar_area {
  static constexpr bool is_uniform = false; ///< needs areas
  static constexpr bool is_rotation_symmetric = true; ///< a function of the facet's shape only
  /// "planar"
  std::string name() const { return "planar"; }
  /// Flat areas of the F_level facets of `level`.
  std::vector<double> facet_areas(const Icosahedral_hierarchy& h, int level) const {
    std::vector<double> a(number_of_facets(level));
    const auto& V = h.vertices();
    const auto& F = h.facets(level);
    for (std::size_t k = 0; k < a.size(); ++k)
      a[k] = internal::triangle_area(V[F[k][0]], V[F[k][1]], V[F[k][2]]);
    return a;
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
