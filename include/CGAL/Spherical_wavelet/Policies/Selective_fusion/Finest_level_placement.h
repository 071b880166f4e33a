// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Finest_level_placement.h
/// \ingroup PkgSphericalWaveletPlacement
/// \brief Every vertex of the adaptive surface where the level-J surface puts it:
/// the output is a sub-triangulation of the full-resolution surface, whose coarse
/// triangles are chords. A model of `AdaptiveVertexPlacement` (selective_fusion.h).
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_FINEST_LEVEL_PLACEMENT_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_FINEST_LEVEL_PLACEMENT_H

#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Adaptive_surface_input.h>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletPlacement
 *  @{ */

/// The level-J surface positions (DESIGN §5 at level J).
/// \cgalModels{AdaptiveVertexPlacement}
struct Finest_level_placement {
  /// `in.finest_positions()`.
  template <class K>
  std::vector<std::array<double, 3>> operator()(const Adaptive_surface_input<K>& in) const {
    return in.finest_positions();
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
