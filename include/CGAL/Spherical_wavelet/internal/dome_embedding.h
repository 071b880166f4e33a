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
#include <CGAL/Spherical_wavelet/internal/spherical_area_double.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// The closed surface of one level, rebuilt in place from node positions, and
/// its self-intersection test (exact predicates: a near-degenerate pair must
/// not be missed, or a fold could pass).
class Level_surface_check {
  using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<EK::Point_3>;

public:
  Level_surface_check(const Icosahedral_hierarchy& h, int level) : level_(level), vf_(h.vertex_facets(level)) {
    const std::size_t nv = number_of_vertices(level);
    for (std::size_t v = 0; v < nv; ++v) mesh_.add_vertex(EK::Point_3(0, 0, 0));
    for (const auto& f : h.facets(level))
      mesh_.add_face(Mesh::Vertex_index(f[0]), Mesh::Vertex_index(f[1]), Mesh::Vertex_index(f[2]));
    facets_ = h.facets(level);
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
    for (std::size_t v = 0; v < mesh_.number_of_vertices(); ++v) {
      double s[3] = {0, 0, 0};
      for (const std::uint32_t* f = vf_.begin(v); f != vf_.end(v); ++f)
        for (int c = 0; c < 3; ++c) s[c] += P[*f][c];
      const double inv = 1.0 / double(vf_.valence(v));
      mesh_.point(Mesh::Vertex_index(std::uint32_t(v))) = EK::Point_3(s[0] * inv, s[1] * inv, s[2] * inv);
    }
  }

  /// Faces (= node indices of this level) in a self-intersecting pair.
  std::vector<std::uint32_t> intersecting_faces() const {
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    CGAL::Polygon_mesh_processing::self_intersections(mesh_, std::back_inserter(pairs));
    std::vector<std::uint32_t> r;
    r.reserve(2 * pairs.size());
    for (const auto& p : pairs) r.push_back(std::uint32_t(p.first)), r.push_back(std::uint32_t(p.second));
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    return r;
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
  int level_;
  Vertex_facets vf_;
  std::vector<Icosahedral_hierarchy::Facet> facets_;
  std::vector<double> areas_;
  Mesh mesh_;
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
