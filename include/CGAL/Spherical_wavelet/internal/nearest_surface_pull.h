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
#include <cmath>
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

/// A uniform grid of a level's triangles (each listed in every cell its box
/// overlaps; a cell about half a triangle wide), for the searches that start
/// from a good hint: a point near the surface, whose nearest triangle the last
/// iteration found, needs the cells within that triangle's distance only, mostly
/// one to four, where the tree visits tens of boxes from its 20 roots down.
class Triangle_grid {
public:
  Triangle_grid(const std::vector<Icosahedral_hierarchy::Facet>& F, const std::vector<Point_3d>& V) : F_(F), V_(V) {
    for (int i = 0; i < 3; ++i) lo_[i] = hi_[i] = V[0][std::size_t(i)];
    for (const Point_3d& v : V)
      for (int i = 0; i < 3; ++i) lo_[i] = std::min(lo_[i], v[std::size_t(i)]), hi_[i] = std::max(hi_[i], v[std::size_t(i)]);
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(lo_[i]) || !std::isfinite(hi_[i])) return; // unusable: every search goes to the tree
    const auto range = [&](std::uint32_t k, int i, double& a, double& b) { // facet k's box along axis i
      const double x = V[F[k][0]][std::size_t(i)], y = V[F[k][1]][std::size_t(i)], z = V[F[k][2]][std::size_t(i)];
      a = std::min(x, std::min(y, z)), b = std::max(x, std::max(y, z));
    };
    double extent = 0; // the triangles' mean largest box side
    for (std::uint32_t k = 0; k < F.size(); ++k) {
      double e = 0;
      for (int i = 0; i < 3; ++i) {
        double a, b;
        range(k, i, a, b);
        e = std::max(e, b - a);
      }
      extent += e;
    }
    // at most 8 cells a facet (on a compact surface the cells are wider than
    // half a triangle); a surface of no extent: one cell
    const double side = std::max(hi_[0] - lo_[0], std::max(hi_[1] - lo_[1], hi_[2] - lo_[2]));
    double h = 0.5 * extent / double(F.size());
    if (!(h > 0) || !(side > 0)) h = side > 0 ? side : 1.0;
    for (;;) {
      double cells = 1;
      for (int i = 0; i < 3; ++i) cells *= std::max(1.0, std::ceil((hi_[i] - lo_[i]) / h));
      if (cells <= 8 * double(F.size()) + 64) break;
      h *= 1.5;
    }
    for (int i = 0; i < 3; ++i) n_[i] = std::max<std::int64_t>(1, std::int64_t(std::ceil((hi_[i] - lo_[i]) / h)));
    inv_ = 1 / h;
    h_ = h;
    // cell c along axis i holds [lo + c·h, lo + (c + 1)·h] up to the rounding of
    // cell(): a bound far above it, relative to the coordinates and to h
    double far = 0;
    for (int i = 0; i < 3; ++i) far = std::max(far, std::max(std::abs(lo_[i]), std::abs(hi_[i])));
    margin_ = 1e-12 * far + 1e-9 * h;
    const auto span = [&](std::uint32_t k, std::int64_t* a, std::int64_t* b) { // the cells of facet k's box
      std::int64_t count = 1;
      for (int i = 0; i < 3; ++i) {
        double x, y;
        range(k, i, x, y);
        a[i] = cell(x, i), b[i] = cell(y, i);
        count *= b[i] - a[i] + 1;
      }
      return count;
    };
    // A few large triangles across many cells (triangles of very unequal sizes)
    // would fill the lists: beyond 16 entries a facet (or beyond what 32-bit
    // offsets hold), the grid is left empty and every search goes to the tree.
    const std::int64_t most = std::min<std::int64_t>(16 * std::int64_t(F.size()) + 64,
                                                     std::numeric_limits<std::uint32_t>::max());
    std::int64_t entries = 0;
    for (std::uint32_t k = 0; k < F.size() && entries <= most; ++k) {
      std::int64_t a[3], b[3];
      entries += span(k, a, b);
    }
    if (entries > most) return;
    usable_ = true;
    first_.assign(std::size_t(n_[0] * n_[1] * n_[2]) + 1, 0);
    const auto each_cell = [&](std::uint32_t k, const auto& fn) {
      std::int64_t a[3], b[3];
      span(k, a, b);
      for (std::int64_t u = a[0]; u <= b[0]; ++u)
        for (std::int64_t v = a[1]; v <= b[1]; ++v)
          for (std::int64_t w = a[2]; w <= b[2]; ++w) fn(index(u, v, w));
    };
    for (std::uint32_t k = 0; k < F.size(); ++k) each_cell(k, [&](std::size_t c) { ++first_[c + 1]; });
    for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
    std::vector<std::uint32_t> at(first_.begin(), first_.end() - 1);
    list_.resize(first_.back());
    for (std::uint32_t k = 0; k < F.size(); ++k) each_cell(k, [&](std::size_t c) { list_[at[c]++] = k; });
  }

  /// The facet nearest to x, as `Hierarchy_triangle_tree::nearest`, when the
  /// cells within the distance of facet `hint` (-1: of the nearest facet listed in
  /// x's cell) are at most `max_cells`; else returns false and leaves the
  /// outputs as they were. Of those cells, the ones farther from x than the
  /// nearest facet found so far are skipped: none of their facets can be nearer
  /// (and a tie does not replace it), so that a block of 3 × 3 × 3 cells, around a
  /// point a cell or more from the surface (noisy data), costs little more than the
  /// few cells it reaches.
  bool nearest(const Point_3d& x, std::int64_t hint, double& best, std::uint32_t& face, double& b1, double& b2,
               std::int64_t max_cells = 27) const {
    if (!usable_) return false;
    double u = 0, v = 0, e = std::numeric_limits<double>::infinity();
    std::uint32_t f = 0;
    // A facet is listed in every cell its box meets, so that a search meets many
    // facets more than once: each is tested once (its distance is the same each
    // time, and a tie does not replace the nearest: the answer is the same).
    Tested seen;
    const auto scan = [&](std::size_t c) { // the triangles listed in cell c
      for (std::uint32_t t = first_[c]; t < first_[c + 1]; ++t) {
        const std::uint32_t k = list_[t];
        if (!seen.first_visit(k)) continue;
        double s, z;
        const double d = closest_point_on_triangle(x, V_[F_[k][0]], V_[F_[k][1]], V_[F_[k][2]], s, z);
        if (d < e) e = d, f = k, u = s, v = z;
      }
    };
    if (hint >= 0) {
      f = std::uint32_t(hint);
      seen.first_visit(f);
      e = closest_point_on_triangle(x, V_[F_[f][0]], V_[F_[f][1]], V_[F_[f][2]], u, v);
    } else {
      scan(index(cell(x[0], 0), cell(x[1], 1), cell(x[2], 2)));
    }
    const double r = std::sqrt(e);
    if (!std::isfinite(r)) return false;
    std::int64_t a[3], b[3], count = 1;
    for (int i = 0; i < 3; ++i) {
      if (x[std::size_t(i)] + r < lo_[i] || x[std::size_t(i)] - r > hi_[i]) { // no triangle nearer than the hint
        best = e, face = f, b1 = u, b2 = v;
        return true;
      }
      a[i] = cell(x[std::size_t(i)] - r, i), b[i] = cell(x[std::size_t(i)] + r, i);
      count *= b[i] - a[i] + 1;
    }
    if (!(count <= max_cells)) return false;
    for (std::int64_t p = a[0]; p <= b[0]; ++p) {
      const double gp = gap(x, p, 0);
      for (std::int64_t q = a[1]; q <= b[1]; ++q) {
        const double gq = gap(x, q, 1);
        for (std::int64_t w = a[2]; w <= b[2]; ++w) {
          const double gw = gap(x, w, 2);
          if (gp * gp + gq * gq + gw * gw < e) scan(index(p, q, w));
        }
      }
    }
    best = e, face = f, b1 = u, b2 = v;
    return true;
  }

private:
  // The facets one search has tested, in a small open-addressing set; past 48 of
  // them every facet is tested again (the answer stays the same, only slower).
  class Tested {
  public:
    Tested() { std::fill(std::begin(slot_), std::end(slot_), empty); }
    bool first_visit(std::uint32_t k) {
      if (size_ >= 48) return true;
      std::uint32_t i = (k * 2654435761u) >> 26; // Fibonacci hashing onto 64 slots
      for (; slot_[i] != empty; i = (i + 1) & 63)
        if (slot_[i] == k) return false;
      slot_[i] = k, ++size_;
      return true;
    }

  private:
    static constexpr std::uint32_t empty = std::numeric_limits<std::uint32_t>::max(); // not a facet
    std::uint32_t slot_[64];
    int size_ = 0;
  };

  std::size_t index(std::int64_t u, std::int64_t v, std::int64_t w) const {
    return std::size_t((u * n_[1] + v) * n_[2] + w);
  }
  // x's distance along axis i to the slab of cells c, less the margin (0 when in
  // it); the first and last cells also hold what lies beyond the grid's box
  double gap(const Point_3d& x, std::int64_t c, int i) const {
    const double t = x[std::size_t(i)];
    const double l = c > 0 ? lo_[i] + double(c) * h_ - margin_ : -std::numeric_limits<double>::infinity();
    const double u = c + 1 < n_[i] ? lo_[i] + double(c + 1) * h_ + margin_ : std::numeric_limits<double>::infinity();
    return t < l ? l - t : t > u ? t - u : 0.0;
  }
  std::int64_t cell(double x, int i) const {
    const double t = (x - lo_[i]) * inv_;
    return t > 0 ? std::min<std::int64_t>(n_[i] - 1, std::int64_t(t)) : 0;
  }

  const std::vector<Icosahedral_hierarchy::Facet>& F_;
  const std::vector<Point_3d>& V_;
  double lo_[3], hi_[3], inv_ = 1, h_ = 1, margin_ = 0;
  std::int64_t n_[3] = {1, 1, 1};
  bool usable_ = false;                     // false: the lists would be too long, every search declined
  std::vector<std::uint32_t> first_, list_; // cell c lists list_[first_[c] .. first_[c + 1])
};

/// Where x meets the level's surface (vertices `V`, facets `F`): the nearest facet,
/// searched on `grid` and, when the grid declines, on `tree`, from facet `hint`
/// (-1: none); its barycentric weights and the residual x − y.
inline Surface_hit nearest_surface_hit(const Triangle_grid& grid, const Hierarchy_triangle_tree& tree,
                                       const std::vector<Icosahedral_hierarchy::Facet>& F,
                                       const std::vector<Point_3d>& V, const Point_3d& x, std::int64_t hint) {
  std::uint32_t f = 0;
  double b1 = 1.0 / 3, b2 = 1.0 / 3, e;
  if (!grid.nearest(x, hint, e, f, b1, b2)) tree.nearest(x, hint, f, b1, b2);
  const auto &a = V[F[f][0]], &b = V[F[f][1]], &c = V[F[f][2]];
  Surface_hit t{f, float(b1), float(b2), {0, 0, 0}};
  for (int k = 0; k < 3; ++k) t.r[k] = x[k] - (a[k] + b1 * (b[k] - a[k]) + b2 * (c[k] - a[k]));
  return t;
}

/// Sums, for every node of `level` with positions `P`, the residuals of the input
/// points whose nearest surface place its corners shape: `sum[k]` (weighted
/// residuals) and `weight[k]` (their weights; 0 when no point pulls node k).
/// `point(i)` gives input point i of `m`; `pfor(m, f)` runs f(i) for i < m, in
/// parallel or not. The sums run in point order: the result does not depend on
/// the number of threads. `vf` is the level's `h.vertex_facets(level)`; `hits`
/// holds the previous call's answers (their facets start the searches when it has
/// `m` of them: pass it back unchanged while the level and the points stay) and
/// receives this call's. A search runs on the grid of the level's triangles
/// (`Triangle_grid`), and on the hierarchy's tree when the grid declines it.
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
  const Triangle_grid grid(F, V);
  pfor(m, [&](std::size_t i) {
    hits[i] = nearest_surface_hit(grid, tree, F, V, point(i), hinted ? std::int64_t(hits[i].face) : -1);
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
