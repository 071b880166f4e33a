// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Relative_rugosity.h
/// \ingroup PkgSphericalWaveletRugosity
/// \brief Σ|n·γ_l| / (4 s): the parent's details normal to the plane of its neighbors, over the parent's
/// size s (the paper's scale-free flatness, the default of a threshold).
///
/// A model of `RugosityMeasure` (selective_fusion.h).
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_RELATIVE_RUGOSITY_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_RELATIVE_RUGOSITY_H

#include <CGAL/Spherical_wavelet/internal/Selective_fusion/rugosity.h>

#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletRugosity
 *  @{ */

/// Σ|n·γ_l| / (4 s): the parent's details normal to the plane of its neighbors, over the parent's
/// size s (the paper's scale-free flatness, the default of a threshold).
/// \cgalModels{RugosityMeasure}
struct Relative_rugosity {
  /// Rugosity of every parent of the levels `coarsest`..J−1 of `model` (`result[j]`,
  /// size J, empty below `coarsest`); `h` reaches level J and `coarsest` < J.
  template <class K>
  std::vector<std::vector<double>> operator()(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                                              int coarsest) const {
    return internal::fusion::detail_rugosity_levels(model, h, coarsest, {true, false});
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
