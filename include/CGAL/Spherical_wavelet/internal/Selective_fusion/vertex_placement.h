// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// The computations behind the vertex placements (Policies/Selective_fusion/):
// normal offsets from the plane quadrics of the level-J triangles, and the
// positions of the coarsest active level around each vertex.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_VERTEX_PLACEMENT_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_VERTEX_PLACEMENT_H

#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/triangulate.h>

#include <CGAL/number_type_config.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {
namespace fusion {

/// The active set must start at the model's finest level, within the hierarchy.
template <class K>
void check_adaptive_inputs(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                           const Adaptive_facets& facets) {
  const int J = model.finest_level();
  if (facets.finest_level != J)
    throw Invalid_input("adaptive surface: the active set starts at level " + std::to_string(facets.finest_level) +
                        ", the model's finest level is " + std::to_string(J));
  if (h.max_level() < J)
    throw Invalid_input("adaptive surface: the hierarchy is coarser than the model");
}

/// The level-J positions `PJ` moved along the area-weighted normals of the level-J
/// triangles inside the active facets around each vertex of a fused facet: by
/// `alpha` times the least-squares offset to those triangles' planes
/// (`least_squares` false), or by the offsets that fit the whole level-J surface at
/// once (`least_squares_offsets`, which needs the crack-free triangles `tris`);
/// either capped at a tenth of the region's radius.
inline std::vector<V3> normal_offset_positions(const Icosahedral_hierarchy& h, const Adaptive_facets& facets,
                                               const Active_state& st, const std::vector<V3>& PJ,
                                               const std::vector<std::array<std::uint32_t, 3>>& tris,
                                               bool least_squares, double alpha) {
  const int J = facets.finest_level;
  auto P = PJ;
  const auto& FJ = h.facets(J);
  // Per active facet, the plane quadric of the level-J triangles it covers (a
  // contiguous index range): area·n nᵀ, area·d·n, the area-weighted normal, the area.
  struct Quadric {
    std::array<double, 6> A{{0, 0, 0, 0, 0, 0}};
    V3 b{{0, 0, 0}}, n{{0, 0, 0}};
    double area = 0;
    void add(const Quadric& q) {
      for (int k = 0; k < 6; ++k) A[k] += q.A[k];
      for (int k = 0; k < 3; ++k) b[k] += q.b[k], n[k] += q.n[k];
      area += q.area;
    }
  };
  std::vector<Quadric> QF(facets.facets.size());
  for (std::size_t i = 0; i < facets.facets.size(); ++i) {
    const Active_facet& f = facets.facets[i];
    const std::size_t m = std::size_t(1) << (2 * (J - f.level));
    Quadric& q = QF[i];
    for (std::size_t t = f.index * m; t < (f.index + 1) * m; ++t) {
      const V3 &p0 = P[FJ[t][0]], &p1 = P[FJ[t][1]], &p2 = P[FJ[t][2]];
      const V3 c = cross(sub(p1, p0), sub(p2, p0));
      const double l = norm(c);
      if (!(l > 0)) continue;
      const V3 u = {c[0] / l, c[1] / l, c[2] / l};
      const double a = 0.5 * l, d = dot(u, p0);
      q.A[0] += a * u[0] * u[0]; q.A[1] += a * u[0] * u[1]; q.A[2] += a * u[0] * u[2];
      q.A[3] += a * u[1] * u[1]; q.A[4] += a * u[1] * u[2]; q.A[5] += a * u[2] * u[2];
      for (int k = 0; k < 3; ++k) q.b[k] += a * d * u[k], q.n[k] += 0.5 * c[k];
      q.area += a;
    }
  }
  // per output vertex: the sum over the active facets around it (corner or split-edge midpoint)
  std::vector<Quadric> QV(number_of_vertices(J));
  // only vertices of a fused facet move: with nothing fused the output is the level-J surface
  std::vector<char> moves(number_of_vertices(J), 0);
  for (std::size_t i = 0; i < facets.facets.size(); ++i) {
    const Active_facet& f = facets.facets[i];
    const auto& F = h.facet(f.level, f.index);
    for (int e = 0; e < 3; ++e) {
      QV[F[e]].add(QF[i]);
      moves[F[e]] |= char(f.level < J);
      if (f.level < J && st.split(f.level, f.index, e)) {
        const std::uint32_t mid = h.facet(f.level + 1, 4 * std::size_t(f.index) + 1 + std::size_t(e))[1];
        QV[mid].add(QF[i]);
        moves[mid] = 1;
      }
    }
  }
  if (least_squares) {
    std::vector<V3> N(P.size(), V3{{0, 0, 0}});
    std::vector<double> cap(P.size(), 0.0);
    for (std::size_t v = 0; v < P.size(); ++v) {
      const Quadric& q = QV[v];
      const double nl = norm(q.n);
      if (!moves[v] || !(nl > 0) || !(q.area > 0)) {
        moves[v] = 0;
        continue;
      }
      N[v] = {q.n[0] / nl, q.n[1] / nl, q.n[2] / nl};
      cap[v] = 0.1 * std::sqrt(q.area / CGAL_PI); // as for `offset`: a tenth of the region's radius
    }
    const std::vector<double> t = least_squares_offsets(st, facets, tris, P, N, moves, cap);
    for (std::size_t v = 0; v < P.size(); ++v)
      for (int c = 0; c < 3; ++c) P[v][c] += t[v] * N[v][c];
    return P;
  }
  for (std::size_t v = 0; v < P.size(); ++v) {
    if (!moves[v]) continue;
    const Quadric& q = QV[v];
    const double nl = norm(q.n);
    if (!(nl > 0) || !(q.area > 0)) continue;
    const V3 n = {q.n[0] / nl, q.n[1] / nl, q.n[2] / nl};
    const auto& A = q.A;
    const V3 An = {A[0] * n[0] + A[1] * n[1] + A[2] * n[2], A[1] * n[0] + A[3] * n[1] + A[4] * n[2],
                   A[2] * n[0] + A[4] * n[1] + A[5] * n[2]};
    const double nAn = dot(n, An);
    if (!(nAn > 0)) continue;
    // least-squares offset along n to the planes, times alpha; at most a tenth of the region's radius
    const double t_ls = (dot(q.b, n) - dot(An, P[v])) / nAn;
    const double cap = 0.1 * std::sqrt(q.area / CGAL_PI);
    const double t = std::max(-cap, std::min(cap, alpha * t_ls));
    for (int c = 0; c < 3; ++c) P[v][c] += t * n[c];
  }
  return P;
}

/// Every vertex at the level-L surface position, L the coarsest level of an active
/// facet with it as a corner (NaN for vertices of no active facet).
template <class K>
std::vector<std::array<double, 3>> coarsest_level_positions(const Multiresolution_model<K>& model,
                                                            const Icosahedral_hierarchy& h,
                                                            const Adaptive_facets& facets) {
  const int J = model.finest_level();
  // coarsest active level having v as a corner; split-edge midpoints are corners of finer facets
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::array<double, 3>> pos(number_of_vertices(J), {nan, nan, nan});
  std::vector<signed char> L(number_of_vertices(J), std::numeric_limits<signed char>::max());
  for (const Active_facet& f : facets.facets)
    for (std::uint32_t v : h.facet(f.level, f.index)) L[v] = std::min<signed char>(L[v], (signed char)f.level);
  for (int j = model.coarsest_level(); j <= J; ++j) {
    bool any = false;
    for (std::size_t v = 0; v < number_of_vertices(j) && !any; ++v) any = L[v] == j;
    if (!any) continue;
    const auto lam = model.level_points(j);
    const Vertex_facets vf = h.vertex_facets(j);
    for (std::size_t v = 0; v < number_of_vertices(j); ++v) {
      if (L[v] != j) continue;
      std::array<double, 3> s{0, 0, 0};
      for (const std::uint32_t* f = vf.begin(v); f != vf.end(v); ++f)
        for (int c = 0; c < 3; ++c) s[c] += CGAL::to_double(lam[*f][c]);
      for (int c = 0; c < 3; ++c) pos[v][c] = s[c] / double(vf.valence(v));
    }
  }
  for (const Active_facet& f : facets.facets)
    for (std::uint32_t v : h.facet(f.level, f.index))
      if (L[v] < model.coarsest_level())
        throw Invalid_input("adaptive surface: active facet below the model's coarsest level");
  return pos;
}

} // namespace fusion
} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
