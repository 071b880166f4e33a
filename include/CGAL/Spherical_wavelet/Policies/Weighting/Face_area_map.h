// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Face_area_map.h
/// \ingroup PkgSphericalWaveletWeighting
/// \brief A `WeightingPolicy` (weighting.h): α = a user's positive values on the finest level, summed upwards.
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_WEIGHTING_FACE_AREA_MAP_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_WEIGHTING_FACE_AREA_MAP_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletWeighting
 *  @{ */

/// \brief User-supplied measure: a readable property map from the hierarchical
/// facet index (`std::size_t`, or a `Surface_mesh::Face_index` of the finest-level
/// mesh, whose index equals it) of level `finest_level` to a positive `double`.
/// Coarser levels get the sums of their children, so the measure is additive
/// like an area.
/// \cgalModels{WeightingPolicy}
template <class FaceAreaMap>
struct Face_area_map {
  static constexpr bool is_uniform = false; ///< needs areas
  FaceAreaMap map;  ///< facet index of `finest_level` → weight
  int finest_level; ///< the level the map's keys index
  /// Wraps `m`, whose keys are the facets of level `finest`.
  Face_area_map(FaceAreaMap m, int finest) : map(m), finest_level(finest) {}
  /// "user"
  std::string name() const { return "user"; }
  /// The map's values at `finest_level`, summed over descendants for a coarser `level`.
  /// \throws Invalid_input if `level` > `finest_level` or a value is not positive and finite.
  std::vector<double> facet_areas(const Icosahedral_hierarchy&, int level) const {
    if (level > finest_level)
      throw Invalid_input("Face_area_map: level " + std::to_string(level) + " is finer than the map's level " +
                          std::to_string(finest_level));
    using Key = typename boost::property_traits<FaceAreaMap>::key_type;
    std::vector<double> a(number_of_facets(finest_level));
    for (std::size_t k = 0; k < a.size(); ++k) {
      a[k] = double(get(map, Key(k)));
      if (!(a[k] > 0) || !std::isfinite(a[k]))
        throw Invalid_input("Face_area_map: facet " + std::to_string(k) + " has a non-positive or non-finite weight");
    }
    for (int j = finest_level; j > level; --j) {
      std::vector<double> p(number_of_facets(j - 1));
      for (std::size_t k = 0; k < p.size(); ++k) p[k] = a[4 * k] + a[4 * k + 1] + a[4 * k + 2] + a[4 * k + 3];
      a.swap(p);
    }
    return a;
  }
};

/// Convenience: `Face_area_map<FaceAreaMap>(m, finest_level)`.
template <class FaceAreaMap>
Face_area_map<FaceAreaMap> make_face_area_map(FaceAreaMap m, int finest_level) {
  return Face_area_map<FaceAreaMap>(m, finest_level);
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
