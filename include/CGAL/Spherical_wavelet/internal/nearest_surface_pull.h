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
#include <CGAL/Spherical_wavelet/internal/hierarchy_boxes.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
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

using Point_3d = std::array<double, 3>;

/// The point y of triangle (a, b, c) nearest to p, as y = a + b1·(b − a) + b2·(c − a)
/// with b1, b2 ≥ 0, b1 + b2 ≤ 1; returns |p − y|². The Voronoi regions of the
/// corners, then of the sides, then the interior, in that order (Ericson, *Real-Time
/// Collision Detection*, §5.1.5); a degenerate side or triangle (collinear corners,
/// to 1e-12 relative) falls back to a corner or a side, never divides by zero.
inline double closest_point_on_triangle(const Point_3d& p, const Point_3d& a, const Point_3d& b, const Point_3d& c,
                                        double& b1, double& b2) {
  const auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  double ab[3], ac[3], ap[3], bp[3], cp[3];
  for (int i = 0; i < 3; ++i)
    ab[i] = b[i] - a[i], ac[i] = c[i] - a[i], ap[i] = p[i] - a[i], bp[i] = p[i] - b[i], cp[i] = p[i] - c[i];
  const double d1 = dot(ab, ap), d2 = dot(ac, ap), d3 = dot(ab, bp), d4 = dot(ac, bp), d5 = dot(ab, cp),
               d6 = dot(ac, cp);
  const double va = d3 * d6 - d5 * d4, vb = d5 * d2 - d1 * d6, vc = d1 * d4 - d3 * d2;
  if (d1 <= 0 && d2 <= 0) b1 = 0, b2 = 0;                                      // corner a
  else if (d3 >= 0 && d4 <= d3) b1 = 1, b2 = 0;                                // corner b
  else if (d6 >= 0 && d5 <= d6) b1 = 0, b2 = 1;                                // corner c
  else if (vc <= 0 && d1 >= 0 && d3 <= 0) b1 = d1 - d3 > 0 ? d1 / (d1 - d3) : 0, b2 = 0; // side ab
  else if (vb <= 0 && d2 >= 0 && d6 <= 0) b1 = 0, b2 = d2 - d6 > 0 ? d2 / (d2 - d6) : 0; // side ac
  else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {                         // side bc
    const double den = (d4 - d3) + (d5 - d6);
    b2 = den > 0 ? (d4 - d3) / den : 0, b1 = 1 - b2;
  } else if (va + vb + vc > 1e-12 * dot(ab, ab) * dot(ac, ac)) { // |ab × ac|², relative
    const double inv = 1 / (va + vb + vc);
    b1 = vb * inv, b2 = vc * inv;
  } else {
    // a triangle whose corners are collinear (to rounding): the nearest of its sides
    double best = std::numeric_limits<double>::max();
    const Point_3d* q[3] = {&a, &b, &c};
    for (int s = 0; s < 3; ++s) {
      const Point_3d &u = *q[s], &v = *q[(s + 1) % 3];
      double uv[3], up[3];
      for (int i = 0; i < 3; ++i) uv[i] = v[i] - u[i], up[i] = p[i] - u[i];
      const double l = dot(uv, uv);
      const double t = l > 0 ? std::min(1.0, std::max(0.0, dot(up, uv) / l)) : 0.0;
      double e = 0;
      for (int i = 0; i < 3; ++i) e += (up[i] - t * uv[i]) * (up[i] - t * uv[i]);
      if (e < best) {
        best = e;
        const double w[3] = {s == 0 ? 1 - t : s == 2 ? t : 0, s == 0 ? t : s == 1 ? 1 - t : 0, s == 1 ? t : s == 2 ? 1 - t : 0};
        b1 = w[1], b2 = w[2];
      }
    }
  }
  double e = 0;
  for (int i = 0; i < 3; ++i) {
    const double d = ap[i] - b1 * ab[i] - b2 * ac[i];
    e += d * d;
  }
  return e;
}

/// The nearest-surface search on a level's closed surface, over the boxes of
/// `hierarchy_boxes` (the icosahedral hierarchy as bounding-volume hierarchy).
class Hierarchy_triangle_tree {
public:
  Hierarchy_triangle_tree(const Icosahedral_hierarchy& h, int level, const std::vector<Point_3d>& V)
      : level_(level), F_(h.facets(level)), V_(V), boxes_(hierarchy_boxes(level, F_, V)) {}

  /// The facet nearest to x, its barycentric weights (b1, b2) and squared
  /// distance. `hint`, a facet of the level or -1, bounds the search from the
  /// start (the previous iteration's answer). Ties go to the facet met first in
  /// a fixed order: the answer depends on x, the surface and the hint only.
  double nearest(const Point_3d& x, std::int64_t hint, std::uint32_t& face, double& b1, double& b2) const {
    double best = std::numeric_limits<double>::infinity();
    if (hint >= 0) try_facet(x, std::uint32_t(hint), best, face, b1, b2);
    struct Item {
      int level;
      std::uint32_t k;
      double d; // box distance, computed once
    };
    Item stack[4 * 32 + 20];
    int top = 0;
    for (std::uint32_t k = 20; k-- > 0;) stack[top++] = {0, k, box_distance(x, 0, k)};
    while (top > 0) {
      const Item it = stack[--top];
      if (!(it.d < best)) continue;
      if (it.level == level_) { // only a root can be a leaf here (level 0)
        try_facet(x, it.k, best, face, b1, b2);
        continue;
      }
      // children by decreasing box distance: o[3] is the nearest
      double d[4];
      int o[4] = {0, 1, 2, 3};
      for (int l = 0; l < 4; ++l) d[l] = box_distance(x, it.level + 1, 4 * it.k + std::uint32_t(l));
      for (int a = 1; a < 4; ++a)
        for (int b = a; b > 0 && d[o[b]] > d[o[b - 1]]; --b) std::swap(o[b], o[b - 1]);
      if (it.level + 1 == level_) {
        for (int l = 4; l-- > 0;) // nearest first
          if (d[o[l]] < best) try_facet(x, 4 * it.k + std::uint32_t(o[l]), best, face, b1, b2);
        continue;
      }
      for (int l = 0; l < 4; ++l) // pushed farthest first, popped nearest first
        if (d[o[l]] < best) stack[top++] = {it.level + 1, 4 * it.k + std::uint32_t(o[l]), d[o[l]]};
    }
    return best;
  }

private:
  double box_distance(const Point_3d& x, int jj, std::uint32_t k) const {
    const double* b = boxes_[std::size_t(jj)].data() + 6 * std::size_t(k);
    double e = 0;
    for (int i = 0; i < 3; ++i) {
      const double d = x[i] < b[i] ? b[i] - x[i] : x[i] > b[3 + i] ? x[i] - b[3 + i] : 0.0;
      e += d * d;
    }
    return e;
  }

  void try_facet(const Point_3d& x, std::uint32_t k, double& best, std::uint32_t& face, double& b1,
                 double& b2) const {
    double u, v;
    const double e = closest_point_on_triangle(x, V_[F_[k][0]], V_[F_[k][1]], V_[F_[k][2]], u, v);
    if (e < best) best = e, face = k, b1 = u, b2 = v;
  }

  int level_;
  const std::vector<Icosahedral_hierarchy::Facet>& F_;
  const std::vector<Point_3d>& V_;
  std::vector<std::vector<double>> boxes_; // per level: (xmin, ymin, zmin, xmax, ymax, zmax) per facet
};

/// Sums, for every node of `level` with positions `P`, the residuals of the input
/// points whose nearest surface place its corners shape: `sum[k]` (weighted
/// residuals) and `weight[k]` (their weights; 0 when no point pulls node k).
/// `point(i)` gives input point i of `m`; `pfor(m, f)` runs f(i) for i < m, in
/// parallel or not. The sums run in point order: the result does not depend on
/// the number of threads. `vf` is the level's `h.vertex_facets(level)`; `hits`
/// holds the previous call's answers (their facets start the searches when it has
/// `m` of them: pass it back unchanged while the level and the points stay) and
/// receives this call's.
template <class PointAt, class ParallelFor>
void nearest_surface_pull(const Icosahedral_hierarchy& h, int level, const Vertex_facets& vf,
                          const std::vector<std::array<double, 3>>& P,
                          std::size_t m, const PointAt& point, const ParallelFor& pfor,
                          std::vector<std::array<double, 3>>& sum, std::vector<double>& weight,
                          std::vector<Surface_hit>& hits) {
  const auto V = surface_vertices_from_facet_values(vf, P);
  const auto& F = h.facets(level);
  const Hierarchy_triangle_tree tree(h, level, V);
  const bool hinted = hits.size() == m;
  if (!hinted) hits.resize(m);
  pfor(m, [&](std::size_t i) {
    const std::array<double, 3>& x = point(i);
    std::uint32_t f = 0;
    double b1 = 1.0 / 3, b2 = 1.0 / 3;
    tree.nearest(x, hinted ? std::int64_t(hits[i].face) : -1, f, b1, b2);
    const auto &a = V[F[f][0]], &b = V[F[f][1]], &c = V[F[f][2]];
    Surface_hit t{f, float(b1), float(b2), {0, 0, 0}};
    for (int k = 0; k < 3; ++k) t.r[k] = x[k] - (a[k] + b1 * (b[k] - a[k]) + b2 * (c[k] - a[k]));
    hits[i] = t;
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
