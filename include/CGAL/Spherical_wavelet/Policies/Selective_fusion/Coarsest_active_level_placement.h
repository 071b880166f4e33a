// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Coarsest_active_level_placement.h
/// \ingroup PkgSphericalWaveletPlacement
/// \brief Every vertex of the adaptive surface at the level-L surface position, L
/// the coarsest level of an active facet with it as a corner: the wavelet
/// approximation of level L, which shrinks curved parts. A model of
/// `AdaptiveVertexPlacement` (selective_fusion.h), kept for comparison.
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_COARSEST_ACTIVE_LEVEL_PLACEMENT_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_COARSEST_ACTIVE_LEVEL_PLACEMENT_H

#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Adaptive_surface_input.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/vertex_placement.h>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletPlacement
 *  @{ */

/// The level-L surface positions, L the coarsest active level around the vertex.
/// \cgalModels{AdaptiveVertexPlacement}
struct Coarsest_active_level_placement {
  /// Positions of every hierarchy vertex of level J (NaN for those of no active facet).
  /// \throws Invalid_input if an active facet lies below the model's coarsest level
  template <class K>
  std::vector<std::array<double, 3>> operator()(const Adaptive_surface_input<K>& in) const {
    return internal::fusion::coarsest_level_positions(in.model(), in.hierarchy(), in.facets());
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
