// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Uniform.h
/// \ingroup PkgSphericalWaveletWeighting
/// \brief A `WeightingPolicy` (weighting.h): uniform child weights 1/4 (eqs 13 and 17).
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_WEIGHTING_UNIFORM_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_WEIGHTING_UNIFORM_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletWeighting
 *  @{ */

/// Uniform weights 1/4 (eqs 13 and 17 of the paper).
/// \cgalModels{WeightingPolicy}
struct Uniform {
  static constexpr bool is_uniform = true; ///< the transform skips the areas
  /// "uniform"
  std::string name() const { return "uniform"; }
  /// F_level ones (unused by the transform: `is_uniform`).
  std::vector<double> facet_areas(const Icosahedral_hierarchy&, int level) const {
    return std::vector<double>(number_of_facets(level), 1.0);
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
