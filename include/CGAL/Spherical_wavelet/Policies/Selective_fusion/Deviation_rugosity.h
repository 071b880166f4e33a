// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Deviation_rugosity.h
/// \ingroup PkgSphericalWaveletRugosity
/// \brief The largest distance of the level-J surface's vertices inside the parent to the plane of the
/// parent's corners, over the object's size D: the geometric error of fusing it (the default
/// ranking of `target_faces`).
///
/// A model of `RugosityMeasure` (selective_fusion.h).
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_DEVIATION_RUGOSITY_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_DEVIATION_RUGOSITY_H

#include <CGAL/Spherical_wavelet/internal/Selective_fusion/rugosity.h>

#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletRugosity
 *  @{ */

/// The largest distance of the level-J surface's vertices inside the parent to the plane of the
/// parent's corners, over the object's size D: the geometric error of fusing it (the default
/// ranking of `target_faces`).
/// \cgalModels{RugosityMeasure}
struct Deviation_rugosity {
  /// Rugosity of every parent of the levels `coarsest`..J−1 of `model` (`result[j]`,
  /// size J, empty below `coarsest`); `h` reaches level J and `coarsest` < J.
  template <class K>
  std::vector<std::vector<double>> operator()(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                                              int coarsest) const {
    return internal::fusion::patch_rugosity_levels(model, h, coarsest, false);
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
