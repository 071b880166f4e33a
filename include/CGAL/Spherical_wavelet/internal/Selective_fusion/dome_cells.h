// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// The adaptive dome's cells (selective_fusion.h, `adaptive_dome`): the dual of
// the conforming subdivision of a balanced active set.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_DOME_CELLS_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_DOME_CELLS_H

#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/Active_state.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {
namespace fusion {

/// One cell per vertex of the conforming subdivision (corners and split-edge
/// midpoints): the indices in `facets.facets` of the active facets around it,
/// counter-clockwise seen from outside.
/// \throws Invalid_input if an active facet meets one two levels finer
inline std::vector<std::vector<std::size_t>> dome_cells(const Active_state& st, const Adaptive_facets& facets) {
  const Icosahedral_hierarchy& h = st.hierarchy();
  const int J = facets.finest_level;
  // each active facet as a polygon with its split-edge midpoints, CCW
  std::unordered_map<std::uint64_t, std::uint32_t> owner; // directed edge (a, b) → facet
  std::vector<std::vector<std::uint32_t>> poly(facets.facets.size());
  for (std::size_t i = 0; i < facets.facets.size(); ++i) {
    const Active_facet& f = facets.facets[i];
    if (st.violates_balance(f.level, f.index))
      throw Invalid_input("adaptive dome: active facet (" + std::to_string(f.level) + ", " +
                          std::to_string(f.index) + ") meets a facet two levels finer (balance it first)");
    const auto& F = h.facet(f.level, f.index);
    for (int e = 0; e < 3; ++e) {
      poly[i].push_back(F[e]);
      if (f.level < J && st.split(f.level, f.index, e))
        poly[i].push_back(h.facet(f.level + 1, 4 * std::size_t(f.index) + 1 + std::size_t(e))[1]);
    }
    const auto& P = poly[i];
    for (std::size_t t = 0; t < P.size(); ++t)
      owner[(std::uint64_t(P[t]) << 32) | P[(t + 1) % P.size()]] = std::uint32_t(i);
  }
  // one cell per subdivision vertex: walk the facets around it, CCW from outside:
  // in polygon (…, y, v, …) the next facet holds the directed edge (v, y)
  std::vector<char> done(number_of_vertices(J), 0);
  std::vector<std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < poly.size(); ++i)
    for (std::uint32_t v : poly[i]) {
      if (done[v]) continue;
      done[v] = 1;
      std::vector<std::size_t> cell;
      std::uint32_t f = std::uint32_t(i);
      do {
        cell.push_back(f);
        const auto& P = poly[f];
        const std::size_t t = std::size_t(std::find(P.begin(), P.end(), v) - P.begin());
        const std::uint32_t y = P[(t + P.size() - 1) % P.size()];
        const auto it = owner.find((std::uint64_t(v) << 32) | y);
        if (it == owner.end()) throw Error("adaptive dome: open subdivision around vertex " + std::to_string(v));
        f = it->second;
      } while (f != i && cell.size() <= poly.size());
      cells.push_back(std::move(cell));
    }
  return cells;
}

} // namespace fusion
} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
