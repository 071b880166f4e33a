// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Adaptive_facets.h
/// \ingroup PkgSphericalWaveletFusion
/// \brief The adaptive set of active facets that selective fusion produces
/// (selective_fusion.h) and the adaptive surface and dome are built from.
#ifndef CGAL_SPHERICAL_WAVELET_ADAPTIVE_FACETS_H
#define CGAL_SPHERICAL_WAVELET_ADAPTIVE_FACETS_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletFusion
 *  @{ */

/// One active facet: facet `index` of level `level`.
struct Active_facet {
  int level = 0;            ///< j
  std::uint32_t index = 0;  ///< k, hierarchical index in level j
  /// Ordered by (level, index).
  friend bool operator<(const Active_facet& a, const Active_facet& b) {
    return a.level != b.level ? a.level < b.level : a.index < b.index;
  }
  /// Same level and index.
  friend bool operator==(const Active_facet& a, const Active_facet& b) {
    return a.level == b.level && a.index == b.index;
  }
};

/// \brief An adaptive set of active facets: a partition of the sphere into facets
/// of levels ≤ J (every level-J facet lies in exactly one active facet).
struct Adaptive_facets {
  int finest_level = 0;              ///< J, the level fusion started from
  std::vector<Active_facet> facets;  ///< sorted by (level, index)
  std::size_t surface_faces = 0;     ///< triangles of the crack-free surface of this set
  bool target_reached = true;        ///< false if `target_faces` could not be reached

  /// Number of active facets of level j.
  std::size_t count(int level) const {
    return std::size_t(std::count_if(facets.begin(), facets.end(),
                                     [level](const Active_facet& f) { return f.level == level; }));
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
