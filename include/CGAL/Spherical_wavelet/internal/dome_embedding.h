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
#include <CGAL/Spherical_wavelet/internal/spherical_area_double.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Intersections_3/Segment_3_Triangle_3.h>
#include <CGAL/Intersections_3/Triangle_3_Triangle_3.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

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
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t,
                                                        CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;

public:
  Level_surface_check(const Icosahedral_hierarchy& h, int level)
      : level_(level), vf_(h.vertex_facets(level)), facets_(h.facets(level)),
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
    if (shared == 0)
      return CGAL::do_intersect(EK::Triangle_3(P(a[0]), P(a[1]), P(a[2])), EK::Triangle_3(P(b[0]), P(b[1]), P(b[2])));
    if (shared == 1) {
      // an intersection other than the corner: a side opposite it pierces the other triangle
      return CGAL::do_intersect(EK::Triangle_3(P(a[0]), P(a[1]), P(a[2])),
                                EK::Segment_3(P(b[(ib + 1) % 3]), P(b[(ib + 2) % 3]))) ||
             CGAL::do_intersect(EK::Triangle_3(P(b[0]), P(b[1]), P(b[2])),
                                EK::Segment_3(P(a[(ia + 1) % 3]), P(a[(ia + 2) % 3])));
    }
    if (shared == 2) {
      // a shared edge pq: folded when the opposite corners r, s are coplanar with it, on one side
      int ra = 0, rb = 0;
      while (in_b[ra]) ++ra;
      while (in_a[rb]) ++rb;
      const EK::Point_3 &p = P(a[(ra + 1) % 3]), &q = P(a[(ra + 2) % 3]), &r = P(a[ra]), &t = P(b[rb]);
      return CGAL::coplanar(p, q, r, t) && CGAL::coplanar_orientation(p, q, r, t) == CGAL::POSITIVE;
    }
    return false; // the same corners: not a pair of the closed surface
  }

  std::vector<Face_pair> crossing_pairs(const std::vector<std::uint32_t>* among) const {
    std::vector<Face_pair> r;
    std::vector<Box> boxes;
    boxes.reserve(facets_.size());
    std::vector<char> degenerate(facets_.size(), 0);
    for (std::uint32_t f = 0; f < facets_.size(); ++f) {
      const EK::Point_3 &p = points_[facets_[f][0]], &q = points_[facets_[f][1]], &s = points_[facets_[f][2]];
      if (CGAL::collinear(p, q, s))
        degenerate[f] = 1;
      else
        boxes.emplace_back(p.bbox() + q.bbox() + s.bbox(), f);
    }
    const auto report = [&](const Box* x, const Box* y) {
      if (x->info() != y->info() && cross(x->info(), y->info()))
        r.emplace_back(std::min(x->info(), y->info()), std::max(x->info(), y->info()));
    };
    std::vector<const Box*> all;
    all.reserve(boxes.size());
    for (const Box& b : boxes) all.push_back(&b);
    if (among) {
      for (std::uint32_t f : *among)
        if (degenerate[f]) r.emplace_back(f, f);
      std::vector<char> in(facets_.size(), 0);
      for (std::uint32_t f : *among) in[f] = 1;
      std::vector<const Box*> some;
      for (const Box* b : all)
        if (in[b->info()]) some.push_back(b);
      if (!some.empty()) CGAL::box_intersection_d(some.begin(), some.end(), all.begin(), all.end(), report, std::ptrdiff_t(256));
    } else {
      for (std::uint32_t f = 0; f < facets_.size(); ++f)
        if (degenerate[f]) r.emplace_back(f, f);
      CGAL::box_self_intersection_d(all.begin(), all.end(), report, std::ptrdiff_t(256));
    }
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    return r;
  }

  int level_;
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
