// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file internal/dome_embedding.h
/// \brief Self-intersection tests of the closed surfaces of a dome (DESIGN §5:
/// vertex v of level j at the mean of the 5 or 6 nodes around it), used by the
/// fit to keep every level embedded: a node's move is taken back when a triangle
/// it shapes would cross another one.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_DOME_EMBEDDING_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_DOME_EMBEDDING_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/internal/hierarchy_boxes.h>
#include <CGAL/Spherical_wavelet/internal/spherical_area_double.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intersections_3/Segment_3_Triangle_3.h>
#include <CGAL/Intersections_3/Triangle_3_Triangle_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <utility>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// The sign of CGAL's `orientation(a, b, c, s)` for the points s tested against
/// one plane (a, b, c), where doubles decide it: the determinant
/// s − a · ((b − a) × (c − a)) (the plane's normal computed once) with the error
/// bound of CGAL's static filter for `Orientation_3`, whose determinant has the
/// same operations in another order. 0 when the bound does not decide (the
/// caller then asks CGAL's exact predicate), as for coplanar points.
class Plane_sign {
public:
  template <class Point>
  Plane_sign(const Point& a, const Point& b, const Point& c) : a_{a.x(), a.y(), a.z()} {
    const double u[3] = {b.x() - a_[0], b.y() - a_[1], b.z() - a_[2]};
    const double v[3] = {c.x() - a_[0], c.y() - a_[1], c.z() - a_[2]};
    n_[0] = u[1] * v[2] - u[2] * v[1];
    n_[1] = u[2] * v[0] - u[0] * v[2];
    n_[2] = u[0] * v[1] - u[1] * v[0];
    for (int i = 0; i < 3; ++i) m_[i] = std::max(std::abs(u[i]), std::abs(v[i]));
  }
  /// +1 or -1 when certain, else 0.
  template <class Point>
  int operator()(const Point& s) const {
    const double w[3] = {s.x() - a_[0], s.y() - a_[1], s.z() - a_[2]};
    const double mx = std::max(m_[0], std::abs(w[0])), my = std::max(m_[1], std::abs(w[1])),
                 mz = std::max(m_[2], std::abs(w[2]));
    const double lo = std::min(mx, std::min(my, mz)), hi = std::max(mx, std::max(my, mz));
    // CGAL's ranges: eps must not underflow, the determinant must not overflow
    if (!(lo >= 1e-97 && hi < 1e102)) return 0;
    const double eps = 5.1107127829973299e-15 * mx * my * mz;
    const double det = w[0] * n_[0] + w[1] * n_[1] + w[2] * n_[2];
    return det > eps ? 1 : det < -eps ? -1 : 0;
  }

private:
  double a_[3], n_[3], m_[3];
};

/// Two faces of a level (f ≤ g).
using Face_pair = std::pair<std::uint32_t, std::uint32_t>;

/// The faces of `pairs`, sorted, each once.
inline std::vector<std::uint32_t> faces_of_pairs(const std::vector<Face_pair>& pairs) {
  std::vector<std::uint32_t> r;
  r.reserve(2 * pairs.size());
  for (const Face_pair& p : pairs) r.push_back(p.first), r.push_back(p.second);
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  return r;
}

/// The closed surface of one level, rebuilt in place from node positions, and
/// its self-intersection test (exact predicates: a near-degenerate pair must
/// not be missed, or a fold could pass). The topology is the hierarchy's, fixed:
/// triangles that share an edge cross only when folded flat onto each other,
/// triangles that share a corner when an opposite side pierces the other one
/// (the rules of CGAL::Polygon_mesh_processing::self_intersections); a
/// degenerate (collinear) triangle counts as a crossing of its own.
class Level_surface_check {
  using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
public:
  /// `parallel`: the exact tests of a large level run on TBB's threads (the
  /// result does not depend on it).
  Level_surface_check(const Icosahedral_hierarchy& h, int level, bool parallel = false)
      : level_(level), parallel_(parallel), vf_(h.vertex_facets(level)), facets_(h.facets(level)),
        points_(number_of_vertices(level), EK::Point_3(0, 0, 0)) {
    areas_.resize(facets_.size());
    for (std::size_t k = 0; k < facets_.size(); ++k)
      areas_[k] = spherical_triangle_area(h.vertex(facets_[k][0]), h.vertex(facets_[k][1]), h.vertex(facets_[k][2]));
  }

  /// Spherical areas of the level's facets (eq. 12's weights, in doubles).
  const std::vector<double>& areas() const { return areas_; }

  int level() const { return level_; }

  /// Places the surface's vertices from the F_level node positions `P`.
  template <class Point>
  void place(const std::vector<Point>& P) {
    const auto V = surface_vertices_from_facet_values(vf_, P);
    for (std::size_t v = 0; v < points_.size(); ++v) points_[v] = EK::Point_3(V[v][0], V[v][1], V[v][2]);
  }

  /// Faces (= node indices of this level) in a self-intersecting pair.
  std::vector<std::uint32_t> intersecting_faces() const { return faces_of_pairs(crossing_pairs(nullptr)); }

  /// The self-intersecting pairs (f < g; (f, f) for a degenerate face f), sorted.
  std::vector<Face_pair> intersecting_pairs() const { return crossing_pairs(nullptr); }

  /// The same, for the pairs with at least one face in `among` (sorted, unique):
  /// after a change of those faces only, the pairs it can have made.
  std::vector<Face_pair> intersecting_pairs_among(const std::vector<std::uint32_t>& among) const {
    return crossing_pairs(&among);
  }

  /// The nodes whose positions shape face f: the nodes around its 3 vertices.
  template <class F>
  void for_each_node_of_face(std::uint32_t f, const F& fn) const {
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t v = facets_[f][i];
      for (const std::uint32_t* g = vf_.begin(v); g != vf_.end(v); ++g) fn(*g);
    }
  }

private:
  /// Whether faces f and g (distinct) cross, given the corners they share.
  bool cross(std::uint32_t f, std::uint32_t g) const {
    const auto &a = facets_[f], &b = facets_[g];
    int shared = 0, ia = 0, ib = 0;
    bool in_b[3] = {false, false, false}, in_a[3] = {false, false, false};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (a[i] == b[j]) ++shared, ia = i, ib = j, in_b[i] = true, in_a[j] = true;
    const auto P = [&](std::uint32_t v) -> const EK::Point_3& { return points_[v]; };
    // Most pairs lie apart from each other's plane: the planes' signs, when
    // doubles certify them, reject such a pair before CGAL's exact tests (whose
    // answer a certified sign cannot change), which decide the others.
    const auto one_side = [](int s0, int s1) { return s0 != 0 && s0 == s1; };
    if (shared == 0) {
      const Plane_sign pa(P(a[0]), P(a[1]), P(a[2]));
      const int s0 = pa(P(b[0]));
      if (one_side(s0, pa(P(b[1]))) && one_side(s0, pa(P(b[2])))) return false;
      const Plane_sign pb(P(b[0]), P(b[1]), P(b[2]));
      const int t0 = pb(P(a[0]));
      if (one_side(t0, pb(P(a[1]))) && one_side(t0, pb(P(a[2])))) return false;
      return CGAL::do_intersect(EK::Triangle_3(P(a[0]), P(a[1]), P(a[2])), EK::Triangle_3(P(b[0]), P(b[1]), P(b[2])));
    }
    if (shared == 1) {
      // an intersection other than the corner: a side opposite it pierces the other triangle
      const EK::Point_3 &b1 = P(b[(ib + 1) % 3]), &b2 = P(b[(ib + 2) % 3]);
      const EK::Point_3 &a1 = P(a[(ia + 1) % 3]), &a2 = P(a[(ia + 2) % 3]);
      const Plane_sign pa(P(a[0]), P(a[1]), P(a[2])), pb(P(b[0]), P(b[1]), P(b[2]));
      return (!one_side(pa(b1), pa(b2)) &&
              CGAL::do_intersect(EK::Triangle_3(P(a[0]), P(a[1]), P(a[2])), EK::Segment_3(b1, b2))) ||
             (!one_side(pb(a1), pb(a2)) &&
              CGAL::do_intersect(EK::Triangle_3(P(b[0]), P(b[1]), P(b[2])), EK::Segment_3(a1, a2)));
    }
    if (shared == 2) {
      // a shared edge pq: folded when the opposite corners r, s are coplanar with it, on one side
      int ra = 0, rb = 0;
      while (in_b[ra]) ++ra;
      while (in_a[rb]) ++rb;
      const EK::Point_3 &p = P(a[(ra + 1) % 3]), &q = P(a[(ra + 2) % 3]), &r = P(a[ra]), &t = P(b[rb]);
      if (Plane_sign(p, q, r)(t) != 0) return false; // certainly not coplanar
      return CGAL::coplanar(p, q, r, t) && CGAL::coplanar_orientation(p, q, r, t) == CGAL::POSITIVE;
    }
    return false; // the same corners: not a pair of the closed surface
  }

  static constexpr std::size_t chunk = std::size_t(1) << 16;

  // Broad phase on the hierarchy itself (internal/hierarchy_boxes.h): the box
  // of facet k of level l < level_ bounds its children 4k..4k+3, so a
  // pair of patches whose boxes are apart has no crossing pair of faces below
  // it. Every pair of faces is reached once, below the two children of their
  // lowest common patch; the fixed topology needs no sorting. With `among`,
  // only patches holding a face of `among` are entered.
  struct Broad_phase {
    const std::vector<std::vector<double>>& box;
    const std::vector<std::vector<char>>* dirty;
    int leaf;
    std::vector<Face_pair>& out;
    const std::function<void()>& flush; // empties `out` when it holds `chunk` pairs

    static bool apart(const double* p, const double* q) {
      return p[0] > q[3] || q[0] > p[3] || p[1] > q[4] || q[1] > p[4] || p[2] > q[5] || q[2] > p[5];
    }
    bool apart(int l, std::uint32_t a, std::uint32_t b) const {
      return apart(&box[std::size_t(l)][6 * std::size_t(a)], &box[std::size_t(l)][6 * std::size_t(b)]);
    }
    void collide(int l, std::uint32_t a, std::uint32_t b) const {
      if (dirty && !(*dirty)[std::size_t(l)][a] && !(*dirty)[std::size_t(l)][b]) return;
      if (apart(l, a, b)) return;
      if (l == leaf) {
        out.emplace_back(std::min(a, b), std::max(a, b));
        if (out.size() == chunk) flush();
        return;
      }
      // a child apart from the other patch's box is apart from all its children:
      // the same pairs, in the same order, for 8 box tests instead of 16
      const double *ba = &box[std::size_t(l)][6 * std::size_t(a)], *bb = &box[std::size_t(l)][6 * std::size_t(b)];
      const double* below = box[std::size_t(l) + 1].data();
      std::uint32_t ca[4], cb[4];
      int na = 0, nb = 0;
      for (std::uint32_t i = 0; i < 4; ++i) {
        if (!apart(below + 6 * std::size_t(4 * a + i), bb)) ca[na++] = 4 * a + i;
        if (!apart(below + 6 * std::size_t(4 * b + i), ba)) cb[nb++] = 4 * b + i;
      }
      if (l + 1 < leaf) {
        for (int i = 0; i < na; ++i)
          for (int j = 0; j < nb; ++j) collide(l + 1, ca[i], cb[j]);
        return;
      }
      // the leaves' pairs here, as collide(leaf, …) would emit them
      const std::vector<char>* d = dirty ? &(*dirty)[std::size_t(leaf)] : nullptr;
      for (int i = 0; i < na; ++i)
        for (int j = 0; j < nb; ++j) {
          const std::uint32_t f = ca[i], g = cb[j];
          if ((d && !(*d)[f] && !(*d)[g]) || apart(below + 6 * std::size_t(f), below + 6 * std::size_t(g))) continue;
          out.emplace_back(std::min(f, g), std::max(f, g));
          if (out.size() == chunk) flush();
        }
    }
    void self(int l, std::uint32_t k) const {
      if (l == leaf || (dirty && !(*dirty)[std::size_t(l)][k])) return;
      for (std::uint32_t i = 0; i < 4; ++i) self(l + 1, 4 * k + i);
      for (std::uint32_t i = 0; i < 4; ++i)
        for (std::uint32_t j = i + 1; j < 4; ++j) collide(l + 1, 4 * k + i, 4 * k + j);
    }
    void run() const {
      for (std::uint32_t k = 0; k < 20; ++k) self(0, k);
      for (std::uint32_t a = 0; a < 20; ++a)
        for (std::uint32_t b = a + 1; b < 20; ++b) collide(0, a, b);
    }
  };

  std::vector<Face_pair> crossing_pairs(const std::vector<std::uint32_t>* among) const {
    const std::size_t F = facets_.size();
    const std::vector<std::vector<double>> box = hierarchy_boxes(level_, facets_, points_);
    std::vector<std::vector<char>> dirty;
    if (among) {
      dirty.resize(std::size_t(level_) + 1);
      dirty[std::size_t(level_)].assign(F, 0);
      for (std::uint32_t f : *among) dirty[std::size_t(level_)][f] = 1;
      for (int l = level_ - 1; l >= 0; --l) {
        const auto& c = dirty[std::size_t(l) + 1];
        auto& d = dirty[std::size_t(l)];
        d.assign(c.size() / 4, 0);
        for (std::size_t k = 0; k < d.size(); ++k) d[k] = char(c[4 * k] | c[4 * k + 1] | c[4 * k + 2] | c[4 * k + 3]);
      }
    }
    // a degenerate (collinear) face is a crossing of its own and takes part in no pair
    std::vector<char> degenerate(F, 0), known(F, 0);
    const auto is_degenerate = [&](std::uint32_t f) {
      if (!known[f]) {
        known[f] = 1;
        degenerate[f] = CGAL::collinear(points_[facets_[f][0]], points_[facets_[f][1]], points_[facets_[f][2]]);
      }
      return degenerate[f] != 0;
    };
    std::vector<Face_pair> r;
    if (among) {
      for (std::uint32_t f : *among)
        if (is_degenerate(f)) r.emplace_back(f, f);
    } else {
      for (std::uint32_t f = 0; f < F; ++f)
        if (is_degenerate(f)) r.emplace_back(f, f);
    }
    // narrow phase: exact predicates on independent pairs (in parallel when
    // allowed), a chunk of candidates at a time so that their memory stays bounded
    std::vector<Face_pair> candidates;
    std::vector<char> hit;
    const auto narrow = [&] {
      for (const Face_pair& p : candidates) is_degenerate(p.first), is_degenerate(p.second);
      hit.assign(candidates.size(), 0);
      const auto test = [&](std::size_t i) {
        const Face_pair& p = candidates[i];
        hit[i] = !degenerate[p.first] && !degenerate[p.second] && cross(p.first, p.second);
      };
#ifdef CGAL_LINKED_WITH_TBB
      if (parallel_ && candidates.size() >= 4096)
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, candidates.size(), 1024),
                          [&](const tbb::blocked_range<std::size_t>& b) {
                            for (std::size_t i = b.begin(); i != b.end(); ++i) test(i);
                          });
      else
#endif
        for (std::size_t i = 0; i < candidates.size(); ++i) test(i);
      for (std::size_t i = 0; i < candidates.size(); ++i)
        if (hit[i]) r.push_back(candidates[i]);
      candidates.clear();
    };
    candidates.reserve(chunk);
    const std::function<void()> flush = narrow;
    Broad_phase{box, among ? &dirty : nullptr, level_, candidates, flush}.run();
    narrow();
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    return r;
  }

  int level_;
  bool parallel_ = false;
  Vertex_facets vf_;
  std::vector<Icosahedral_hierarchy::Facet> facets_;
  std::vector<double> areas_;
  std::vector<EK::Point_3> points_;
};

/// The coarser levels' nodes as the analysis gives them from the finest ones:
/// spherical-area weighted means of the 4 children (eq. 12, the package's
/// default weighting; the other weightings differ from it by far less than a
/// node spacing). `levels[j]` holds level j; `checks[j]` supplies level j's areas.
template <class Point, class Checks>
void average_levels(const std::vector<Point>& finest, int J, const Checks& checks,
                    std::vector<std::vector<Point>>& levels) {
  levels.resize(std::size_t(J) + 1);
  levels[std::size_t(J)] = finest;
  for (int j = J; j > 0; --j) {
    const auto& c = levels[std::size_t(j)];
    const std::vector<double>& a = checks[std::size_t(j)]->areas();
    auto& p = levels[std::size_t(j) - 1];
    p.resize(c.size() / 4);
    for (std::size_t k = 0; k < p.size(); ++k) {
      const double s = a[4 * k] + a[4 * k + 1] + a[4 * k + 2] + a[4 * k + 3];
      for (int i = 0; i < 3; ++i) {
        double t = 0;
        for (std::size_t l = 0; l < 4; ++l) t += a[4 * k + l] * c[4 * k + l][i];
        p[k][i] = t / s;
      }
    }
  }
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
