// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file hierarchy_meshes.h
/// \ingroup PkgSphericalWaveletHierarchy
/// \brief Level j of the hierarchy as a polygon mesh (any `MutableFaceGraph`,
/// e.g. `CGAL::Surface_mesh`), and its dual, the geodesic dome (DESIGN §2, §5).
///
/// - `level_to_face_graph`: the triangles of level j, on the unit sphere or at given
///   vertex positions. Faces are added in hierarchical order, so in a fresh
///   `Surface_mesh` the face index equals the hierarchical facet index.
/// - `surface_from_facet_values`: the closed surface of level j of a model: vertex v
///   at the mean of λ_j,f over the 5 or 6 facets f around v (DESIGN §5; paper Figs 5, 7).
/// - `dome_to_face_graph`: the dome (dual mesh): one vertex per facet (node k at
///   λ_j,k, or at the facet direction), one face per primal vertex, 12 pentagons
///   and the rest hexagons, all outward. Vertex index equals facet index in a fresh
///   `Surface_mesh`; the face of primal vertex v has index v.
#ifndef CGAL_SPHERICAL_WAVELET_HIERARCHY_MESHES_H
#define CGAL_SPHERICAL_WAVELET_HIERARCHY_MESHES_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/errors.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletHierarchy
 *  @{ */

namespace internal {
inline void check_level(const Icosahedral_hierarchy& h, int level, const char* who) {
  if (level < 0 || level > h.max_level())
    throw Invalid_input(std::string(who) + ": level " + std::to_string(level) + " not in [0, " +
                        std::to_string(h.max_level()) + "]");
}

/// Adds `points` as vertices and `polys` (indices into them) as faces; returns the
/// vertices added, in the order of `points`.
template <class FaceGraph, class PointRange>
std::vector<typename boost::graph_traits<FaceGraph>::vertex_descriptor>
add_polygons(FaceGraph& g, const PointRange& points, const std::vector<std::vector<std::size_t>>& polys) {
  using GT = boost::graph_traits<FaceGraph>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using Point = typename boost::property_traits<
      typename boost::property_map<FaceGraph, CGAL::vertex_point_t>::type>::value_type;
  auto vpm = get(CGAL::vertex_point, g);
  std::vector<vertex_descriptor> vd;
  vd.reserve(points.size());
  for (const auto& p : points) {
    vertex_descriptor v = add_vertex(g);
    put(vpm, v, Point(p[0], p[1], p[2]));
    vd.push_back(v);
  }
  std::vector<vertex_descriptor> f;
  for (const auto& poly : polys) {
    f.clear();
    for (std::size_t i : poly) f.push_back(vd[i]);
    if (CGAL::Euler::add_face(f, g) == GT::null_face())
      throw Error("could not add a face to the output mesh (is it empty on entry?)");
  }
  return vd;
}

template <class P>
std::array<double, 3> to_array3(const P& p) {
  return {double(p[0]), double(p[1]), double(p[2])};
}
} // namespace internal

/// \brief Writes level `level` of `h` into `g` (which should be empty), vertices
/// on the unit sphere.
template <class FaceGraph>
void level_to_face_graph(const Icosahedral_hierarchy& h, int level, FaceGraph& g) {
  internal::check_level(h, level, "level_to_face_graph");
  const std::size_t nv = number_of_vertices(level);
  std::vector<std::array<double, 3>> pts(h.vertices().begin(), h.vertices().begin() + std::ptrdiff_t(nv));
  std::vector<std::vector<std::size_t>> polys;
  polys.reserve(number_of_facets(level));
  for (const auto& f : h.facets(level)) polys.push_back({f[0], f[1], f[2]});
  internal::add_polygons(g, pts, polys);
}

namespace internal {
/// The vertex means of `surface_vertices_from_facet_values` with the level's
/// vertex → facets table `vf` given (built once by a caller that needs it often).
template <class PointRange>
std::vector<std::array<double, 3>> surface_vertices_from_facet_values(const Vertex_facets& vf,
                                                                      const PointRange& values) {
  const std::size_t nv = vf.offsets.size() - 1;
  std::vector<std::array<double, 3>> pts(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    std::array<double, 3> s{0, 0, 0};
    for (const std::uint32_t* f = vf.begin(v); f != vf.end(v); ++f) {
      const auto p = to_array3(values[*f]);
      for (int c = 0; c < 3; ++c) s[c] += p[c];
    }
    const double inv = 1.0 / double(vf.valence(v));
    pts[v] = {s[0] * inv, s[1] * inv, s[2] * inv};
  }
  return pts;
}
} // namespace internal

/// \brief Vertex positions of the closed surface of level j: vertex v is the mean
/// of the values of its 5 or 6 incident facets (DESIGN §5).
/// \param h      a hierarchy with `h.max_level() ≥ level`
/// \param level  the level j
/// \param values F_j facet values with `operator[]` for x, y, z (e.g. `Point_3`)
template <class PointRange>
std::vector<std::array<double, 3>> surface_vertices_from_facet_values(const Icosahedral_hierarchy& h, int level,
                                                                      const PointRange& values) {
  internal::check_level(h, level, "surface_from_facet_values");
  if (std::size_t(values.size()) != number_of_facets(level))
    throw Invalid_input("surface_from_facet_values: " + std::to_string(values.size()) + " values for level " +
                        std::to_string(level) + ", which has " + std::to_string(number_of_facets(level)) + " facets");
  return internal::surface_vertices_from_facet_values(h.vertex_facets(level), values);
}

/// \brief Closed triangle surface of level j from the level-j scaling
/// coefficients (`values`, F_j points): face k is facet k.
template <class PointRange, class FaceGraph>
void surface_from_facet_values(const Icosahedral_hierarchy& h, int level, const PointRange& values, FaceGraph& g) {
  auto pts = surface_vertices_from_facet_values(h, level, values);
  std::vector<std::vector<std::size_t>> polys;
  polys.reserve(number_of_facets(level));
  for (const auto& f : h.facets(level)) polys.push_back({f[0], f[1], f[2]});
  internal::add_polygons(g, pts, polys);
}

/// \brief The dome (dual) of level j with node k at `values[k]`.
template <class PointRange, class FaceGraph>
void dome_to_face_graph(const Icosahedral_hierarchy& h, int level, const PointRange& values, FaceGraph& g) {
  internal::check_level(h, level, "dome_to_face_graph");
  if (std::size_t(values.size()) != number_of_facets(level))
    throw Invalid_input("dome_to_face_graph: " + std::to_string(values.size()) + " values for level " +
                        std::to_string(level) + ", which has " + std::to_string(number_of_facets(level)) + " facets");
  std::vector<std::array<double, 3>> pts;
  pts.reserve(values.size());
  for (const auto& p : values) pts.push_back(internal::to_array3(p));
  const Vertex_facets vf = h.vertex_facets(level);
  std::vector<std::vector<std::size_t>> polys(number_of_vertices(level));
  for (std::size_t v = 0; v < polys.size(); ++v) polys[v].assign(vf.begin(v), vf.end(v));
  internal::add_polygons(g, pts, polys);
}

/// \brief The dome of level j with its nodes at the facet directions (unit sphere).
template <class FaceGraph>
void dome_to_face_graph(const Icosahedral_hierarchy& h, int level, FaceGraph& g) {
  internal::check_level(h, level, "dome_to_face_graph");
  std::vector<std::array<double, 3>> pts(number_of_facets(level));
  for (std::size_t k = 0; k < pts.size(); ++k) pts[k] = h.facet_direction(level, k);
  dome_to_face_graph(h, level, pts, g);
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
