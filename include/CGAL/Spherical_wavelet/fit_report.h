// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file fit_report.h
/// \ingroup PkgSphericalWaveletLevels
/// \brief How well each level of a model approximates the cloud it was fitted
/// to: per level j, the distance from every input point to the closed surface
/// of level j (DESIGN §5), summarised as mean, RMS, 99th percentile and max,
/// absolute and relative to the cloud's bounding-box diagonal.
///
/// \code
///   Fit_report r = compute_fit_report(model, cloud.points);
///   print_fit_report(std::cout, r);
/// \endcode
///
/// Distances come from a CGAL `AABB_tree` over the level's `Surface_mesh`
/// (`AABB_face_graph_triangle_primitive`, one `squared_distance` per point),
/// queried in parallel with TBB when the package is built with it. The result
/// does not depend on the thread count: every distance is computed
/// independently and the sums are taken in point order afterwards.
///
/// Clouds larger than `default_report_points` are measured on a sample of
/// that many points, spread evenly in space (every k-th point along a Hilbert
/// curve): the mean, RMS and 99th percentile of a 100,000-point sample are
/// within a fraction of a percent of the whole cloud's, at a cost that no
/// longer grows with the cloud; the maximum is the sample's. The report says
/// when it was sampled (`Fit_report::number_of_input_points`).
///
/// This header pulls in `Surface_mesh` and the AABB tree (slow to compile);
/// the report type and its table are in the light `fit_report_table.h`.
#ifndef CGAL_SPHERICAL_WAVELET_FIT_REPORT_H
#define CGAL_SPHERICAL_WAVELET_FIT_REPORT_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/fit_report_table.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/internal/cloud_searcher.h>
#include <CGAL/Spherical_wavelet/internal/concurrency.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/Spherical_wavelet/parameters.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletLevels
 *  @{ */

/// Points measured by `compute_fit_report` unless `maximum_points` says otherwise.
constexpr std::size_t default_report_points = 100000;

namespace internal {

using Report_kernel = CGAL::Simple_cartesian<double>;
using Report_mesh = CGAL::Surface_mesh<Report_kernel::Point_3>;

/// Summary of a set of distances; `d` is reordered (nth_element).
inline Level_fit_error summarise_distances(std::vector<double>& d) {
  Level_fit_error e;
  if (d.empty()) return e;
  double s = 0, s2 = 0, mx = 0;
  for (double x : d) { // in point order: the same sums whatever the thread count
    s += x;
    s2 += x * x;
    mx = std::max(mx, x);
  }
  const double n = double(d.size());
  e.mean = s / n;
  e.rms = std::sqrt(s2 / n);
  e.max = mx;
  // Nearest-rank 99th percentile: the ⌈0.99·n⌉-th smallest value.
  std::size_t rank = std::size_t(std::ceil(0.99 * n));
  rank = std::min(std::max<std::size_t>(rank, 1), d.size());
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(rank - 1), d.end());
  e.p99 = d[rank - 1];
  return e;
}

/// Distance from each point to the triangle mesh `mesh`.
inline std::vector<double> distances_to_mesh(const std::vector<Report_kernel::Point_3>& points,
                                             const std::vector<std::size_t>& order, const Report_mesh& mesh,
                                             bool parallel) {
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Report_mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Report_kernel, Primitive>>;
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.build();
  // Build the internal kd-tree now: it is otherwise built lazily by the first
  // query, under a lock, which would serialise the parallel loop's start.
  tree.accelerate_distance_queries();
  std::vector<double> d(points.size());
  auto run = [&](std::size_t b, std::size_t e) {
    for (std::size_t r = b; r < e; ++r) {
      const std::size_t i = order[r];
      d[i] = std::sqrt(tree.squared_distance(points[i]));
    }
  };
#ifdef CGAL_LINKED_WITH_TBB
  if (parallel && points.size() >= 2048) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 1024),
                      [&](const tbb::blocked_range<std::size_t>& r) { run(r.begin(), r.end()); });
    return d;
  }
#else
  (void)parallel;
#endif
  run(0, points.size());
  return d;
}

} // namespace internal

/// \brief The fit report of `model` against `points`: for every level j from
/// `coarsest_level` to `finest_level` of the model, the closed level-j surface
/// (`surface_from_facet_values` of the level-j node positions) and the distance
/// of every point to it.
///
/// \param model  the model
/// \param points the input cloud (a range of points with `x()`, `y()`, `z()`
///               or, with `CGAL::parameters::point_map(pm)`, of anything `pm` maps to a point)
/// \param np     an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{CGAL's: the point of each element of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map`}
///   \cgalParamNEnd
///   \cgalParamNBegin{level}
///     \cgalParamDescription{measure only the levels ≤ j}
///     \cgalParamType{`int`}
///     \cgalParamDefault{the model's finest level: all levels}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{1 runs on one thread; any other value runs in parallel with TBB when
///       available (cap the threads with `tbb::global_control`)}
///     \cgalParamType{`int`}
///     \cgalParamDefault{-1: in parallel when TBB is available}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_points}
///     \cgalParamDescription{measure at most n points, an even sample of the cloud beyond; 0: all}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{`default_report_points`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns one row per level, coarsest first; the diagonal is the points' bounding box's
/// \throws Invalid_input when `points` is empty or holds a non-finite coordinate
/// \throws Memory_limit_exceeded when the model's hierarchy does not fit in memory
template <class K, class PointRange, class NamedParameters = parameters::Default_named_parameters>
Fit_report compute_fit_report(const Multiresolution_model<K>& model, const PointRange& points,
                              const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using P = internal::Report_kernel::Point_3;
  using Range_value = typename std::iterator_traits<decltype(std::begin(points))>::value_type;
  const auto pmap = choose_parameter(get_parameter(np, CGAL::internal_np::point_map),
                                     CGAL::Identity_property_map<Range_value>());
  const int finest = choose_parameter(get_parameter(np, internal_np::level), model.finest_level());
  const int threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), -1);
  const std::size_t max_points =
      choose_parameter(get_parameter(np, internal_np::maximum_points), default_report_points);
  if (finest < model.coarsest_level() || finest > model.finest_level())
    throw Invalid_input("compute_fit_report: level " + std::to_string(finest) + " not in [" +
                        std::to_string(model.coarsest_level()) + ", " + std::to_string(model.finest_level()) + "]");

  std::vector<P> pts;
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for (const auto& item : points) {
    const auto& p = get(pmap, item);
    const P q(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(q[c]))
        throw Invalid_input("compute_fit_report: point " + std::to_string(pts.size()) + " is not finite");
      lo[c] = std::min(lo[c], q[c]);
      hi[c] = std::max(hi[c], q[c]);
    }
    pts.push_back(q);
  }
  if (pts.empty()) throw Invalid_input("compute_fit_report: no points");

  Fit_report report;
  report.number_of_points = pts.size();
  report.bbox_diagonal = internal::box_diagonal(lo, hi);
  // Queries in a spatially coherent order (Hilbert curve) keep the tree's hot
  // nodes in cache; results are stored by point index, so they do not change.
  std::vector<std::size_t> order(pts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  {
    using Pmap = CGAL::Pointer_property_map<P>::const_type;
    using Traits = CGAL::Spatial_sort_traits_adapter_3<internal::Report_kernel, Pmap>;
    CGAL::spatial_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(std::as_const(pts))));
  }
  report.number_of_input_points = pts.size();
  if (max_points > 0 && pts.size() > max_points) {
    // every k-th point along the Hilbert curve: an even sample of the cloud
    std::vector<P> sample;
    sample.reserve(max_points);
    for (std::size_t r = 0; r < max_points; ++r) sample.push_back(pts[order[r * pts.size() / max_points]]);
    pts.swap(sample);
    order.resize(pts.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i; // the sample is in Hilbert order already
    report.number_of_points = pts.size();
  }
  const Icosahedral_hierarchy h(finest);
  for (int j = model.coarsest_level(); j <= finest; ++j) {
    internal::Report_mesh mesh;
    surface_from_facet_values(h, j, model.level_points(j), mesh);
    std::vector<double> d = internal::distances_to_mesh(pts, order, mesh, threads != 1);
    Level_fit_error e = internal::summarise_distances(d);
    e.level = j;
    e.faces = mesh.number_of_faces();
    e.set_relative(report.bbox_diagonal);
    report.levels.push_back(e);
  }
  return report;
}

/// \brief The distance from the level-j surface of `model` back to `points`:
/// 4 samples per triangle (the centroids of its midpoint sub-triangles, each with
/// a quarter of its area), each at the distance of its nearest input point.
///
/// \param model  the model
/// \param points the input cloud (as in `compute_fit_report`)
/// \param np     an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{CGAL's: the point of each element of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map`}
///   \cgalParamNEnd
///   \cgalParamNBegin{level}
///     \cgalParamDescription{the level j whose surface is measured}
///     \cgalParamType{`int`}
///     \cgalParamDefault{the model's finest level}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{1 stays on one thread; any other value runs in parallel with TBB when available}
///     \cgalParamType{`int`}
///     \cgalParamDefault{-1: in parallel when TBB is available}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns area-weighted mean, 99th percentile and max, relative to the points'
///          bounding-box diagonal too, and the share of the area farther than
///          `far_distance` from every point: 2 % of that diagonal, or 3 point
///          spacings (median nearest-point distance) in a sparser cloud. The result
///          does not depend on the thread count.
/// \throws Invalid_input when `points` is empty or holds a non-finite coordinate,
///         or the level is not the model's
template <class K, class PointRange, class NamedParameters = parameters::Default_named_parameters>
Surface_to_cloud_distance compute_surface_to_cloud_distance(const Multiresolution_model<K>& model,
                                                            const PointRange& points,
                                                            const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Range_value = typename std::iterator_traits<decltype(std::begin(points))>::value_type;
  const auto pmap = choose_parameter(get_parameter(np, CGAL::internal_np::point_map),
                                     CGAL::Identity_property_map<Range_value>());
  const int j = choose_parameter(get_parameter(np, internal_np::level), model.finest_level());
  const int threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), -1);
  if (j < model.coarsest_level() || j > model.finest_level())
    throw Invalid_input("compute_surface_to_cloud_distance: level " + std::to_string(j) + " not in [" +
                        std::to_string(model.coarsest_level()) + ", " + std::to_string(model.finest_level()) + "]");
  std::vector<internal::Fit_point> pts;
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for (const auto& item : points) {
    const auto& p = get(pmap, item);
    const internal::Fit_point q = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(q[c]))
        throw Invalid_input("compute_surface_to_cloud_distance: point " + std::to_string(pts.size()) +
                            " is not finite");
      lo[c] = std::min(lo[c], q[c]);
      hi[c] = std::max(hi[c], q[c]);
    }
    pts.push_back(q);
  }
  if (pts.empty()) throw Invalid_input("compute_surface_to_cloud_distance: no points");
  const double diag = internal::box_diagonal(lo, hi);
  const bool parallel = threads != 1;
  const internal::Cloud_searcher search = parallel ? internal::Cloud_searcher::make<internal::is_parallel<CGAL::Parallel_if_available_tag>()>(pts)
                                                   : internal::Cloud_searcher::make<false>(pts);

  const Icosahedral_hierarchy h(j);
  const auto V = surface_vertices_from_facet_values(h, j, model.level_points(j));
  const auto& F = h.facets(j);
  // per sample: distance and area weight, in facet order
  std::vector<std::pair<double, double>> s(4 * F.size());
  auto run = [&](std::size_t b, std::size_t e) {
    for (std::size_t f = b; f < e; ++f) {
      const auto &a = V[F[f][0]], &bb = V[F[f][1]], &c = V[F[f][2]];
      const double area = internal::triangle_area(a, bb, c);
      const double w[4][3] = {{1. / 3, 1. / 3, 1. / 3}, {4. / 6, 1. / 6, 1. / 6}, {1. / 6, 4. / 6, 1. / 6},
                              {1. / 6, 1. / 6, 4. / 6}};
      for (int k = 0; k < 4; ++k) {
        internal::Fit_point x;
        for (int i = 0; i < 3; ++i) x[i] = w[k][0] * a[i] + w[k][1] * bb[i] + w[k][2] * c[i];
        const internal::Fit_point& q = search.point(search.nearest(x));
        const double d = std::sqrt((x[0] - q[0]) * (x[0] - q[0]) + (x[1] - q[1]) * (x[1] - q[1]) +
                                   (x[2] - q[2]) * (x[2] - q[2]));
        s[4 * f + std::size_t(k)] = {d, 0.25 * area};
      }
    }
  };
#ifdef CGAL_LINKED_WITH_TBB
  if (parallel && F.size() >= 1024) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, F.size(), 256),
                      [&](const tbb::blocked_range<std::size_t>& r) { run(r.begin(), r.end()); });
  } else
#endif
    run(0, F.size());

  Surface_to_cloud_distance r;
  r.level = j;
  r.faces = F.size();
  // far: beyond 2 % of the diagonal, and beyond 3 spacings of a sparse cloud (the
  // median distance between nearest points, on at most 10,000 of them), so that a
  // surface between the points of an evenly sparse cloud does not count as far
  double spacing = 0;
  if (search.size() > 1) {
    const std::size_t m = std::min<std::size_t>(search.size(), 10000);
    std::vector<double> nn(m);
    std::vector<std::size_t> two;
    for (std::size_t i = 0; i < m; ++i) {
      const internal::Fit_point& x = search.point(i * search.size() / m);
      search.k_nearest(x, 2, two);
      const internal::Fit_point& q = search.point(two.back());
      nn[i] = std::sqrt((x[0] - q[0]) * (x[0] - q[0]) + (x[1] - q[1]) * (x[1] - q[1]) + (x[2] - q[2]) * (x[2] - q[2]));
    }
    std::nth_element(nn.begin(), nn.begin() + std::ptrdiff_t(m / 2), nn.end());
    spacing = nn[m / 2];
  }
  r.far_distance = std::max(0.02 * diag, 3 * spacing);
  double total = 0, sum = 0, far = 0;
  for (const auto& [d, a] : s) { // in facet order: the same sums whatever the thread count
    total += a, sum += a * d, r.max = std::max(r.max, d);
    if (d > r.far_distance) far += a;
  }
  if (total > 0) {
    r.mean = sum / total;
    r.far_area_fraction = far / total;
    // area-weighted 99th percentile: the smallest distance below which 99 % of the area lies
    std::sort(s.begin(), s.end());
    double acc = 0;
    r.p99 = s.back().first;
    for (const auto& [d, a] : s)
      if ((acc += a) >= 0.99 * total) {
        r.p99 = d;
        break;
      }
  }
  const double inv = diag > 0 ? 1.0 / diag : 0.0;
  r.relative_mean = r.mean * inv, r.relative_p99 = r.p99 * inv, r.relative_max = r.max * inv;
  r.relative_far_distance = r.far_distance * inv;
  return r;
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
