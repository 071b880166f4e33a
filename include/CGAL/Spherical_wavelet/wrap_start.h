// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file wrap_start.h
/// \brief A start for the fit that already has the object's parts: the cloud's
/// alpha wrap (CGAL's `alpha_wrap_3`), mapped onto the sphere and resampled at
/// the facet directions of the icosahedral hierarchy.
///
/// \code
///   namespace SW = CGAL::Spherical_wavelet;
///   namespace SWP = SW::parameters;
///   const int start = std::min(J, 4);
///   const auto wrap = SW::compute_wrap_start(points, start);
///   auto dome = SW::fit_geodesic_dome(points, SWP::level(J).coarse_level(start).initial_nodes(wrap.nodes));
/// \endcode
///
/// A dome shrunk from a sphere closes over the gap between two parts (arms and
/// head, legs) at its coarse levels, and the finer levels keep that web
/// (doc/fitting.md §0). The alpha wrap of the cloud is a closed surface that
/// enters every gap wider than its alpha; it is parameterized on the sphere
/// without folds and with its area spread evenly (internal/spherical_parameterization.h),
/// so that a limb gets its share of the nodes. The fit then pulls these nodes
/// onto the points. The wrap's alpha starts at 1/50 of the bounding-box diagonal
/// and grows by 1.5 until the wrap is one closed genus-0 surface: a smaller alpha
/// slips between the points of a sparse cloud and opens handles into it.
///
/// The wrap (one to six of them) and the descent (sequential) take longer than the
/// fit itself; results and where the start loses: doc/fitting.md §0.
#ifndef CGAL_SPHERICAL_WAVELET_WRAP_START_H
#define CGAL_SPHERICAL_WAVELET_WRAP_START_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/spherical_parameterization.h>
#include <CGAL/Spherical_wavelet/parameters.h>
#include <CGAL/Spherical_wavelet/validate_point_cloud.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {

/// \brief The nodes of a start at one level, and the wrap they come from.
template <class K>
struct Wrap_start {
  int level = 0;                          ///< level of the nodes
  std::vector<typename K::Point_3> nodes; ///< F_level node positions, hierarchical order
  double alpha = 0;                       ///< the wrap's alpha, absolute
  double relative_alpha = 0;              ///< alpha / bounding-box diagonal
  std::size_t wrap_vertices = 0;          ///< vertices of the genus-0 wrap
  int attempts = 0;                       ///< wraps computed until one had genus 0
};

/// \brief Computes a start for `fit_geodesic_dome` at `level` from the cloud's
/// alpha wrap (see the file's comment).
///
/// \param points the cloud (any range; `point_map` names its points)
/// \param level the level of the start, 0..`maximum_supported_level`; pass it to
///   the fit as `coarse_level`
/// \param np `point_map`
/// \returns the start's nodes (pass them as `initial_nodes`) and its wrap
/// \throws Invalid_input for a cloud `validate_point_cloud` refuses, a level out
///   of range, or when no alpha up to 1/50 × 1.5⁵ of the diagonal gives a
///   genus-0 wrap
template <class PointRange, class NamedParameters = parameters::Default_named_parameters>
auto compute_wrap_start(const PointRange& points, int level,
                        const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using PointMap = typename CGAL::GetPointMap<PointRange, NamedParameters>::const_type;
  PointMap pmap = choose_parameter<PointMap>(get_parameter(np, CGAL::internal_np::point_map));
  using Point = typename boost::property_traits<PointMap>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using EK = CGAL::Exact_predicates_inexact_constructions_kernel;

  if (level < 0 || level > maximum_supported_level)
    throw Invalid_input("compute_wrap_start: level " + std::to_string(level) + " not in [0, " +
                        std::to_string(maximum_supported_level) + "]");
  std::vector<EK::Point_3> cloud;
  for (const auto& p : internal::validated_points(points, pmap)) cloud.emplace_back(p[0], p[1], p[2]);
  const CGAL::Bbox_3 b = CGAL::bbox_3(cloud.begin(), cloud.end());
  const double diag = std::sqrt((b.xmax() - b.xmin()) * (b.xmax() - b.xmin()) + (b.ymax() - b.ymin()) * (b.ymax() - b.ymin()) +
                                (b.zmax() - b.zmin()) * (b.zmax() - b.zmin()));

  Wrap_start<K> out;
  out.level = level;
  internal::Closed_mesh wrap;
  double relative = 1.0 / 50;
  for (int attempt = 1; attempt <= 6; ++attempt, relative *= 1.5) {
    CGAL::Surface_mesh<EK::Point_3> w;
    const double alpha = relative * diag;
    // the offset CGAL's manual suggests (alpha / 30): close to the points
    CGAL::alpha_wrap_3(cloud, alpha, alpha / 30, w);
    out.attempts = attempt;
    const long chi = long(w.number_of_vertices()) - long(w.number_of_edges()) + long(w.number_of_faces());
    if (chi != 2 || w.is_empty() || !CGAL::is_closed(w) || !CGAL::is_triangle_mesh(w)) continue;
    // one component: χ = 2 of the whole could also be two spheres and a torus
    wrap = internal::Closed_mesh();
    std::vector<std::size_t> index(w.number_of_vertices() + w.number_of_removed_vertices());
    for (auto v : w.vertices()) {
      index[v] = wrap.points.size();
      const auto& p = w.point(v);
      wrap.points.push_back({p.x(), p.y(), p.z()});
    }
    for (auto f : w.faces()) {
      std::array<std::size_t, 3> t{};
      std::size_t i = 0;
      for (auto v : CGAL::vertices_around_face(w.halfedge(f), w)) t[i++] = index[v];
      wrap.faces.push_back(t);
    }
    if (!internal::connected(wrap)) continue;
    out.alpha = alpha;
    out.relative_alpha = relative;
    out.wrap_vertices = wrap.points.size();
    break;
  }
  if (out.wrap_vertices == 0)
    throw Invalid_input("compute_wrap_start: no alpha wrap of genus 0 (alpha up to " + std::to_string(relative / 1.5) +
                        " of the diagonal): the cloud has a handle or is too sparse");
  const auto S = internal::parameterize_on_sphere(wrap);
  const Icosahedral_hierarchy h(level);
  for (const auto& p : internal::resample_on_hierarchy(wrap, S, h, level)) out.nodes.emplace_back(p[0], p[1], p[2]);
  return out;
}

} // namespace Spherical_wavelet
} // namespace CGAL

#endif
