// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Offset_placement.h
/// \ingroup PkgSphericalWaveletPlacement
/// \brief Every vertex of a fused facet moved along its normal (the area-weighted
/// normal of the level-J triangles inside the active facets around it) by a
/// `fraction` of the least-squares offset to those triangles' planes, capped at a
/// tenth of the region's radius. A model of `AdaptiveVertexPlacement`
/// (selective_fusion.h).
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_OFFSET_PLACEMENT_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_SELECTIVE_FUSION_OFFSET_PLACEMENT_H

#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Adaptive_surface_input.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/vertex_placement.h>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletPlacement
 *  @{ */

/// Each vertex on its own, part of the way to the planes of the triangles around it.
/// \cgalModels{AdaptiveVertexPlacement}
struct Offset_placement {
  /// Of the least-squares offset, the part applied; 0.5 by default
  /// (doc/simplification.md).
  double fraction = 0.5;
  /// Half of the least-squares offset.
  Offset_placement() = default;
  /// `f` of it. \throws Invalid_input unless 0 < f ≤ 1.
  explicit Offset_placement(double f) : fraction(f) {
    if (!(f > 0 && f <= 1)) throw Invalid_input("Offset_placement: the fraction must be in (0, 1]");
  }
  /// Positions of every hierarchy vertex of level J.
  template <class K>
  std::vector<std::array<double, 3>> operator()(const Adaptive_surface_input<K>& in) const {
    return internal::fusion::normal_offset_positions(in.hierarchy(), in.facets(), in.state(), in.finest_positions(),
                                                     {}, false, fraction);
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
