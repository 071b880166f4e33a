// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file internal/hierarchy_boxes.h
/// \brief The icosahedral hierarchy as a bounding-volume hierarchy of a level's
/// closed surface: the box of facet k of level jj < J bounds the boxes of its 4
/// children 4k..4k+3, and the 20 facets of level 0 are the roots. Built
/// bottom-up in O(F_J); no sorting, no pointers. Used by the nearest-surface
/// search and by the self-intersection test of the fit.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_HIERARCHY_BOXES_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_HIERARCHY_BOXES_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// Per level jj = 0..level, the boxes (xmin, ymin, zmin, xmax, ymax, zmax) of
/// its facets: at `level`, of the triangles `F` with corners `V` (anything with
/// `V[v][i]`, i < 3, convertible to double); above, of their descendants.
template <class Vertices>
std::vector<std::vector<double>> hierarchy_boxes(int level, const std::vector<Icosahedral_hierarchy::Facet>& F,
                                                 const Vertices& V) {
  std::vector<std::vector<double>> boxes(std::size_t(level) + 1);
  auto& leaf = boxes[std::size_t(level)];
  leaf.resize(6 * F.size());
  for (std::size_t k = 0; k < F.size(); ++k)
    for (int i = 0; i < 3; ++i) {
      const double x = V[F[k][0]][i], y = V[F[k][1]][i], z = V[F[k][2]][i];
      leaf[6 * k + std::size_t(i)] = std::min(x, std::min(y, z));
      leaf[6 * k + 3 + std::size_t(i)] = std::max(x, std::max(y, z));
    }
  for (int jj = level - 1; jj >= 0; --jj) {
    const auto& c = boxes[std::size_t(jj) + 1];
    auto& b = boxes[std::size_t(jj)];
    b.resize(c.size() / 4);
    for (std::size_t k = 0; k < b.size() / 6; ++k)
      for (std::size_t i = 0; i < 3; ++i) {
        double lo = c[24 * k + i], hi = c[24 * k + 3 + i];
        for (std::size_t l = 1; l < 4; ++l) lo = std::min(lo, c[24 * k + 6 * l + i]), hi = std::max(hi, c[24 * k + 6 * l + 3 + i]);
        b[6 * k + i] = lo, b[6 * k + 3 + i] = hi;
      }
  }
  return boxes;
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
