// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Least_squares_placement.h
/// \ingroup PkgSphericalWaveletPlacement
/// \brief Every vertex of a fused facet moved along its normal by the offsets,
/// found all at once, that minimise Σ_p w_p (n_p·(S(p) − p))² over the level-J
/// vertices p (normal n_p, area w_p), S(p) the point of the adaptive surface at p's
/// place in the hierarchy's parametrisation; capped as `Offset_placement`'s.
/// The default of `adaptive_surface`. A model of `AdaptiveVertexPlacement`
/// (selective_fusion.h).
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_LEAST_SQUARES_PLACEMENT_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_LEAST_SQUARES_PLACEMENT_H

#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Adaptive_surface_input.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/vertex_placement.h>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletPlacement
 *  @{ */

/// All vertices at once, so that the triangles straddle the full-resolution surface.
/// \cgalModels{AdaptiveVertexPlacement}
struct Least_squares_placement {
  /// Positions of every hierarchy vertex of level J.
  template <class K>
  std::vector<std::array<double, 3>> operator()(const Adaptive_surface_input<K>& in) const {
    return internal::fusion::normal_offset_positions(in.hierarchy(), in.facets(), in.state(), in.finest_positions(),
                                                     in.triangles(), true, 0.5);
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
