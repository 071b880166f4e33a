// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Area_error_rugosity.h
/// \ingroup PkgSphericalWaveletRugosity
/// \brief The increase of the area-integrated distance of the level-J surface to the active triangles'
/// planes when the parent replaces its 4 children, over D³: the greedy choice for the mean
/// distance.
///
/// A model of `RugosityMeasure` (selective_fusion.h).
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_AREA_ERROR_RUGOSITY_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_AREA_ERROR_RUGOSITY_H

#include <CGAL/Spherical_wavelet/internal/Selective_fusion/rugosity.h>

#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletRugosity
 *  @{ */

/// The increase of the area-integrated distance of the level-J surface to the active triangles'
/// planes when the parent replaces its 4 children, over D³: the greedy choice for the mean
/// distance.
/// \cgalModels{RugosityMeasure}
struct Area_error_rugosity {
  /// Rugosity of every parent of the levels `coarsest`..J−1 of `model` (`result[j]`,
  /// size J, empty below `coarsest`); `h` reaches level J and `coarsest` < J.
  template <class K>
  std::vector<std::vector<double>> operator()(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                                              int coarsest) const {
    return internal::fusion::patch_rugosity_levels(model, h, coarsest, true);
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
