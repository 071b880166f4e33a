// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// The two fusion orders of selective fusion (selective_fusion.h): one step per
// level below a threshold (the paper's §6.2), and smoothest first to a face budget.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_FUSE_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_FUSE_H

#include <CGAL/Spherical_wavelet/internal/Selective_fusion/Active_state.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <queue>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {
namespace fusion {

/// Step s = 1.. fuses at level J − s, down to `lowest`, every parent whose 4
/// children are active, whose rugosity is below `T` and whose fusion keeps the balance.
inline void fuse_below_threshold(Active_state& st, const std::vector<std::vector<double>>& rugosities, int lowest,
                                 double T) {
  const int J = st.finest_level();
  for (int j = J - 1; j >= lowest; --j) // one step per level (§6.2)
    for (std::size_t k = 0; k < number_of_facets(j); ++k)
      if (rugosities[j][k] < T && st.children_active(j, k) && st.can_fuse(j, k)) st.fuse(j, k);
}

/// Fuses the smoothest candidate first (a priority queue of the parents whose
/// children are active; one that would break the balance waits until the finer
/// neighbor that blocks it is fused) until the crack-free surface has at most
/// `target` triangles, no candidate is left or the smallest rugosity reaches `T`.
/// \returns whether the target was reached
inline bool fuse_to_target(Active_state& st, const std::vector<std::vector<double>>& rugosities, int lowest, double T,
                           std::size_t target) {
  const Icosahedral_hierarchy& h = st.hierarchy();
  const int J = st.finest_level();
  using Entry = std::tuple<double, int, std::uint32_t>; // (rugosity, level, index), smallest first
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> pq;
  std::vector<std::vector<unsigned char>> blocked(std::size_t(J) + 1);
  for (int j = lowest; j < J; ++j) blocked[j].assign(number_of_facets(j), 0);
  if (lowest < J)
    for (std::size_t k = 0; k < number_of_facets(J - 1); ++k) pq.emplace(rugosities[J - 1][k], J - 1, std::uint32_t(k));
  std::size_t faces = number_of_facets(J);
  while (faces > target && !pq.empty()) {
    const auto [r, j, k] = pq.top();
    if (!(r < T)) break; // the smallest left is not smooth enough
    pq.pop();
    if (st.state(j, k) != refined || !st.children_active(j, k)) continue; // stale
    if (!st.can_fuse(j, k)) {
      blocked[j][k] = 1;
      continue;
    }
    faces = std::size_t(long(faces) + st.fusion_delta(j, k));
    st.fuse(j, k);
    if (j - 1 >= lowest) {
      const std::size_t p = Icosahedral_hierarchy::parent(k);
      if (st.children_active(j - 1, p)) pq.emplace(rugosities[j - 1][p], j - 1, std::uint32_t(p));
      // k was an edge child of p: the level-(j−1) neighbors of p it blocked may go on
      for (std::uint32_t m : h.neighbors(j - 1, p))
        if (blocked[j - 1][m]) {
          blocked[j - 1][m] = 0;
          pq.emplace(rugosities[j - 1][m], j - 1, m);
        }
    }
  }
  return faces <= target;
}

} // namespace fusion
} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
