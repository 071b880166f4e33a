// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file internal/nearest_surface_pull.h
/// \brief The data → model pull of `Data_attraction::Nearest_surface_point`: every
/// input point pulls the nearest place of a level's closed surface, and the pull is
/// shared by the nodes that shape it.
///
/// The level-j surface has one vertex per hierarchy vertex, at the mean of the nodes
/// (facet values) around it, and one triangle per facet. A point x whose nearest
/// surface point is y = Σ b_c·V_c (barycentric weights b_c on triangle f) moves
/// y by r = x − y if every node around corner c moves by r, times b_c / valence(c):
/// those are the weights with which r is added to each node. The node's pull is
/// the weighted mean of its residuals.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_NEAREST_SURFACE_PULL_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_NEAREST_SURFACE_PULL_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// Where one input point meets the surface: its triangle, the barycentric
/// weights of corners 1 and 2 (corner 0 has the rest) and the residual x − y.
struct Surface_hit {
  std::uint32_t face;
  float b1, b2;
  double r[3];
};

/// Barycentric weights (b1, b2) of `y` in triangle (t0, t1, t2), clamped to the
/// triangle; (1/3, 1/3) for a degenerate triangle.
inline std::array<double, 2> barycentric_weights(const std::array<double, 3>& t0, const std::array<double, 3>& t1,
                                                 const std::array<double, 3>& t2, const std::array<double, 3>& y) {
  double u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) u[i] = t1[i] - t0[i], v[i] = t2[i] - t0[i], w[i] = y[i] - t0[i];
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], uv = u[0] * v[0] + u[1] * v[1] + u[2] * v[2],
               vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2], wu = w[0] * u[0] + w[1] * u[1] + w[2] * u[2],
               wv = w[0] * v[0] + w[1] * v[1] + w[2] * v[2];
  const double den = uu * vv - uv * uv;
  if (!(den > 1e-300)) return {1.0 / 3, 1.0 / 3};
  double b1 = std::max(0.0, (vv * wu - uv * wv) / den), b2 = std::max(0.0, (uu * wv - uv * wu) / den);
  const double s = b1 + b2;
  if (s > 1) b1 /= s, b2 /= s;
  return {b1, b2};
}

/// Sums, for every node of `level` with positions `P`, the residuals of the input
/// points whose nearest surface place its corners shape: `sum[k]` (weighted
/// residuals) and `weight[k]` (their weights; 0 when no point pulls node k).
/// `point(i)` gives input point i of `m`; `pfor(m, f)` runs f(i) for i < m, in
/// parallel or not. The sums run in point order: the result does not depend on
/// the number of threads. `vf` is the level's `h.vertex_facets(level)`; `hits` is
/// scratch storage, reused between calls.
template <class PointAt, class ParallelFor>
void nearest_surface_pull(const Icosahedral_hierarchy& h, int level, const Vertex_facets& vf,
                          const std::vector<std::array<double, 3>>& P,
                          std::size_t m, const PointAt& point, const ParallelFor& pfor,
                          std::vector<std::array<double, 3>>& sum, std::vector<double>& weight,
                          std::vector<Surface_hit>& hits) {
  using SK = CGAL::Simple_cartesian<double>;
  using Triangle = SK::Triangle_3;
  using Iterator = std::vector<Triangle>::const_iterator;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<SK, CGAL::AABB_triangle_primitive<SK, Iterator>>>;
  const auto V = surface_vertices_from_facet_values(vf, P);
  const auto& F = h.facets(level);
  const auto pt = [&](std::uint32_t v) { return SK::Point_3(V[v][0], V[v][1], V[v][2]); };
  std::vector<Triangle> triangles;
  triangles.reserve(F.size());
  for (const auto& f : F) triangles.emplace_back(pt(f[0]), pt(f[1]), pt(f[2]));
  Tree tree(triangles.cbegin(), triangles.cend());
  tree.build(); // before the parallel queries
  tree.accelerate_distance_queries();
  hits.resize(m);
  pfor(m, [&](std::size_t i) {
    const std::array<double, 3>& x = point(i);
    const auto cp = tree.closest_point_and_primitive(SK::Point_3(x[0], x[1], x[2]));
    const std::uint32_t f = std::uint32_t(cp.second - triangles.cbegin());
    const std::array<double, 3> y = {cp.first.x(), cp.first.y(), cp.first.z()};
    const auto b = barycentric_weights(V[F[f][0]], V[F[f][1]], V[F[f][2]], y);
    hits[i] = {f, float(b[0]), float(b[1]), {x[0] - y[0], x[1] - y[1], x[2] - y[2]}};
  });
  sum.assign(P.size(), {0, 0, 0});
  weight.assign(P.size(), 0.0);
  for (const Surface_hit& t : hits) { // sequential: sums in point order, bitwise reproducible
    const double b[3] = {1.0 - double(t.b1) - double(t.b2), double(t.b1), double(t.b2)};
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = F[t.face][c];
      const double w = b[c] / double(vf.valence(v));
      if (!(w > 0)) continue;
      for (const std::uint32_t* g = vf.begin(v); g != vf.end(v); ++g) {
        for (int i = 0; i < 3; ++i) sum[*g][i] += w * t.r[i];
        weight[*g] += w;
      }
    }
  }
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
