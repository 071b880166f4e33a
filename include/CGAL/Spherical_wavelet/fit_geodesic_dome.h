// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file fit_geodesic_dome.h
/// \ingroup PkgSphericalWaveletFitting
/// \brief Deformable fitting of the geodesic dome to a point cloud (paper §4,
/// DESIGN §6): the first stage of the pipeline, cloud → fitted dome.
///
/// \code
///   namespace SWP = CGAL::Spherical_wavelet::parameters;
///   auto dome = CGAL::Spherical_wavelet::fit_geodesic_dome(points, SWP::level(6));
///   auto dome2 = CGAL::Spherical_wavelet::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(points);
/// \endcode
///
/// Two methods (`fitting_method`). The default, `Fitting_method::Surface_attraction`
/// (beyond the paper), lets every input point pull the nearest place of the dome's
/// surface and each node its own nearest point, redistributes the nodes tangentially, and keeps the
/// closed surface of every level free of self-intersections (a move that would make
/// two triangles cross is taken back; internal/dome_embedding.h); it starts from the
/// icosahedron (coarse to fine from level 0). See `internal::fit_level_attraction`
/// and doc/fitting.md §0.
///
/// `Fitting_method::Deformable_model`, the paper's §4. The dome of level J has one
/// node per facet (F_J = 20·4^J), each with exactly 3 neighbors. Nodes start on a
/// sphere around the center of mass that encloses the cloud (node k at center +
/// R·direction of facet k), then move by
/// \code
///   P_t+1 = P_t + F_a + F_c + d·(P_t − P_t−1)
///   F_a = a·(q − P_t)                 q: the point matched to the node
///   F_c = c·(mean of the 3 neighbors − P_t)
/// \endcode
/// Matching is `Matching::Directional` (eq. 11: d_φ = |n × l| + w·|l| for
/// |l| < |P − center|, with n the normal of the plane through the node's
/// neighbors, l = q − P), found exactly by a kd-tree search whose pruning uses a
/// lower bound of d_φ over each box; or `Matching::Euclidean` (the nearest point,
/// paper Fig. 4b), for comparison. All nodes move at once (Jacobi), so the result
/// does not depend on the number of threads.
///
/// Coarse to fine (default on): the dome is fitted at `coarse_level` (0 with surface
/// attraction, 3 with the paper's model), subdivided and fitted again, up to level J.
/// Coarse levels see a random subset of the cloud (16 points per node at most).
/// With surface attraction the 4 children start on their parent's triangle of the
/// coarser surface; with the paper's model at their parent's position (synthesis
/// with zero details), spread by a few curvature-only steps.
///
/// Stopping rule per level: with the paper's model, the mean node-to-match distance
/// relative to the cloud's bounding-box diagonal falls below `tolerance`, or has not
/// improved by 0.1 % for 8 iterations; with surface attraction, the nodes' mean step
/// falls below 2e-4 of the diagonal (`step_tolerance` at level J), or the
/// mean distance has not improved by 0.1 % for 16 iterations; or `max_iterations`
/// is reached.
#ifndef CGAL_SPHERICAL_WAVELET_FIT_GEODESIC_DOME_H
#define CGAL_SPHERICAL_WAVELET_FIT_GEODESIC_DOME_H

#include <CGAL/Spherical_wavelet/Fitted_dome.h>
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/internal/Fit/deformable_model.h>
#include <CGAL/Spherical_wavelet/internal/Fit/surface_attraction.h>
#include <CGAL/Spherical_wavelet/internal/Fit/untangle.h>
#include <CGAL/Spherical_wavelet/internal/cloud_searcher.h>
#include <CGAL/Spherical_wavelet/internal/concurrency.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/Spherical_wavelet/name_tables.h>
#include <CGAL/Spherical_wavelet/parameters.h>
#include <CGAL/Spherical_wavelet/validate_point_cloud.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletFitting
 *  @{ */

/// \brief Progress and cancellation, in the style of
/// `Surface_mesh_simplification`'s visitor: derive and override what you need.
/// Returning false from `on_iteration` cancels the fit (it throws `Cancelled`).
/// \cgalModels{FitVisitor}
struct Fit_visitor_base {
  /// Before the first iteration of a level.
  void on_level_started(int /*level*/, std::size_t /*nodes*/) {}
  /// After each iteration; false cancels the fit.
  bool on_iteration(int /*level*/, int /*iteration*/, double /*mean_error*/) { return true; }
  /// When a level stops, with its report.
  void on_level_finished(const Fit_level_report&) {}
};

/// Points per node kept when fitting the coarse levels of coarse-to-fine.
constexpr int coarse_points_per_node = 16;

/// Points-per-node ratio r of the automatic level with the paper's deformable
/// model (nodes ≈ points / r), chosen on noisy and irregular clouds (doc/fitting.md).
constexpr double default_points_per_node = 4.0;

/// Points-per-node ratio of the automatic level with surface attraction, and the
/// level below which it does not go for clouds of `dense_cloud_points` or more:
/// finer domes fit real shapes better even with fewer points than nodes
/// (benchmark/README.md, fitting suite).
constexpr double attraction_points_per_node = 2.0;
/// the lowest automatic level of a dense cloud (surface attraction)
constexpr int attraction_minimum_level = 4;
/// points from which a cloud counts as dense
constexpr std::size_t dense_cloud_points = 250;

/// \brief The level chosen automatically for n points: the J whose F_J = 20·4^J is
/// closest (in log scale) to n / r, clamped to [1, max_level].
inline int automatic_level(std::size_t n, double points_per_node = default_points_per_node, int max_level = 9) {
  if (!(points_per_node > 0)) throw Invalid_input("points_per_node must be positive");
  const double target = double(n) / points_per_node / 20.0;
  int J = target <= 1 ? 0 : int(std::lround(std::log(target) / std::log(4.0)));
  return std::max(1, std::min(J, max_level));
}

/// \brief The level `fit_geodesic_dome` picks for n points with `method` when no
/// `level` is given: `automatic_level(n, r)` with r = `attraction_points_per_node`
/// (surface attraction, and at least `attraction_minimum_level` for
/// `dense_cloud_points` points or more) or `default_points_per_node` (the paper's
/// model); `points_per_node`, when positive, replaces r.
inline int automatic_fit_level(std::size_t n, Fitting_method method, double points_per_node = 0) {
  const bool attraction = method == Fitting_method::Surface_attraction;
  const double r = points_per_node > 0 ? points_per_node : attraction ? attraction_points_per_node : default_points_per_node;
  int J = automatic_level(n, r);
  if (attraction && n >= dense_cloud_points) J = std::max(J, attraction_minimum_level);
  return J;
}


/// \brief Bytes `fit_geodesic_dome` needs at its peak to fit level `level` to
/// `points` points: the hierarchy, about 630 bytes a node (positions, matches,
/// the node search tree, the embedding checks of every level, the surface
/// pull's grid of triangles, at most 128 bytes a node) and 310 a point
/// (copies of the cloud, its search tree, the outlier test, each point's
/// nearest place of the surface); benchmark/README.md ("Scale") checks the
/// estimate against the peak memory.
/// The fit refuses a level whose estimate exceeds the memory allowed.
inline std::uint64_t fit_memory_needed(int level, std::size_t points) {
  return Icosahedral_hierarchy::memory_needed(level) + 630 * std::uint64_t(number_of_facets(level)) +
         310 * std::uint64_t(points);
}

namespace internal {
/// What a fit from a start that has the object's shape (`fit_geodesic_dome_from_wrap`)
/// hands to `fit_geodesic_dome_impl` beyond the named parameters.
struct Fit_from_start {
  /// When not null, the outlier test's inliers of the distinct validated points
  /// (`inliers` at the default ratio), which the wrap start has computed already.
  const std::vector<std::size_t>* distinct_inliers = nullptr;
  /// With surface attraction, the start has the object's parts already, so that a
  /// level j below J is a step to the finer levels, which refine what it leaves:
  /// it ends when the nodes' mean step falls below `step_tolerance` × 2^(J − j) of
  /// the diagonal (the step relative to its edge length that ends level J), and
  /// sees at most `refining_points_per_node` points per node. From the sphere the
  /// coarse levels grow the parts: they keep 2e-4 and `coarse_points_per_node`.
  bool refines_start = false;
};

/// See `Fit_from_start::refines_start`: on the fitting suite's level-5 fits (24,000
/// to 38,000 points), 3 points per node at level 4 give errors within 5 % of those
/// from every point (the same geometric means), in 0.9× the time.
constexpr int refining_points_per_node = 3;

/// `fit_geodesic_dome`, with what `from` gives.
template <class ConcurrencyTag, class PointRange, class NamedParameters>
auto fit_geodesic_dome_impl(const PointRange& points, const NamedParameters& np, const Fit_from_start& from);
} // namespace internal

/// \brief Fits the geodesic dome to a point cloud.
///
/// Points at the same position are fitted once (`Fitted_dome::repeated_points`
/// counts the others); the automatic level follows the distinct points.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag` (TBB); results are identical.
/// \param points a range of points (any CGAL kernel), read through `point_map`
/// \param np an optional sequence of named parameters among the ones listed below
///        (the package's names from `parameters.h` first, CGAL's after them)
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{level}
///     \cgalParamDescription{the dome level J}
///     \cgalParamType{`int`, in [0, `maximum_supported_level`]}
///     \cgalParamDefault{`automatic_fit_level(n, method, points_per_node)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{points_per_node}
///     \cgalParamDescription{the ratio r of the automatic level (see `automatic_fit_level()`)}
///     \cgalParamType{`double`, positive}
///     \cgalParamDefault{2 with surface attraction, 4 with the paper's model}
///   \cgalParamNEnd
///   \cgalParamNBegin{fitting_method}
///     \cgalParamDescription{surface attraction or the paper's deformable model (§3)}
///     \cgalParamType{`Fitting_method`}
///     \cgalParamDefault{`Fitting_method::Surface_attraction`}
///   \cgalParamNEnd
///   \cgalParamNBegin{data_attraction}
///     \cgalParamDescription{surface attraction only: the nearest surface point or the nearest
///       node (a Lloyd step) as each node's target}
///     \cgalParamType{`Data_attraction`}
///     \cgalParamDefault{`Data_attraction::Nearest_surface_point`}
///   \cgalParamNEnd
///   \cgalParamNBegin{matching}
///     \cgalParamDescription{the paper's model only: how a node finds its point (paper's Fig. 4)}
///     \cgalParamType{`Matching`}
///     \cgalParamDefault{`Matching::Directional`}
///   \cgalParamNEnd
///   \cgalParamNBegin{directional_weight}
///     \cgalParamDescription{the paper's model only: the weight of |l| in eq. 11}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.2}
///   \cgalParamNEnd
///   \cgalParamNBegin{approximation_force}
///     \cgalParamDescription{the weight a of the approximation force F_a (paper §4), both methods}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{curvature_force}
///     \cgalParamDescription{the paper's model only: the weight c of the curvature force F_c (paper §4)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.2}
///   \cgalParamNEnd
///   \cgalParamNBegin{damping}
///     \cgalParamDescription{the paper's model only: the damping d of the node update (paper §4)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.3}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_smoothing}
///     \cgalParamDescription{the paper's model only: the fraction of the curvature force's normal
///       component kept (1: the paper's Laplacian, which also shrinks tips)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.3}
///   \cgalParamNEnd
///   \cgalParamNBegin{tangential_release}
///     \cgalParamDescription{surface attraction from `initial_nodes` only: the tangential
///       smoothing's part against the data's tangential pull (averaged over the node's
///       ring) is cancelled up to this many times that pull, so that the nodes reach a
///       limb's tip (0: the plain Laplacian; doc/fitting.md)}
///     \cgalParamType{`double`, at least 0}
///     \cgalParamDefault{5}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_iterations}
///     \cgalParamDescription{iterations per level, at most}
///     \cgalParamType{`int`}
///     \cgalParamDefault{150}
///   \cgalParamNEnd
///   \cgalParamNBegin{tolerance}
///     \cgalParamDescription{the paper's model only: a level stops when every node is matched and
///       the mean node-to-match distance falls below t, relative to the bounding-box diagonal}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1e-3}
///   \cgalParamNEnd
///   \cgalParamNBegin{step_tolerance}
///     \cgalParamDescription{surface attraction only: level J stops when the nodes' mean step falls below t,
///       relative to the bounding-box diagonal (the coarser levels at 2e-4, as their residue stays in the
///       finest level); a larger t ends the fit sooner with a surface a little farther from the points,
///       a smaller one costs more iterations (doc/fitting.md §0)}
///     \cgalParamType{`double`, in (0, 1)}
///     \cgalParamDefault{2e-4}
///   \cgalParamNEnd
///   \cgalParamNBegin{coarse_to_fine}
///     \cgalParamDescription{fit the levels from `coarse_level` up to J, each starting from the one below}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{coarse_level}
///     \cgalParamDescription{the level j0 where coarse to fine starts}
///     \cgalParamType{`int`}
///     \cgalParamDefault{0 with surface attraction, min(J, 3) with the paper's model}
///   \cgalParamNEnd
///   \cgalParamNBegin{initial_nodes}
///     \cgalParamDescription{the F_j0 node positions of level j0 = `coarse_level` to start from
///       instead of the enclosing sphere, e.g. `compute_wrap_start(points, j0).nodes`
///       (`fit_geodesic_dome_from_wrap()` does both steps); from such a start, which has
///       the object's parts, the tangential smoothing never holds the nodes short of a
///       part the points pull them to (doc/fitting.md)}
///     \cgalParamType{a range of points of any kernel}
///     \cgalParamDefault{the enclosing sphere}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{progress and cancellation, taken by reference (wrap it in `std::ref`)}
///     \cgalParamType{a class with the member functions of `Fit_visitor_base`}
///     \cgalParamDefault{a `Fit_visitor_base`, which does nothing}
///   \cgalParamNEnd
///   \cgalParamNBegin{memory_limit}
///     \cgalParamDescription{bytes the whole fit may take (`fit_memory_needed()`)}
///     \cgalParamType{`std::uint64_t`}
///     \cgalParamDefault{0: the memory the machine has available now}
///   \cgalParamNEnd
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{CGAL's: the point of each element of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the fitted dome of level J
/// \throws Invalid_input on a bad cloud (empty, non-finite, < 4 distinct points,
///  coincident, collinear, coplanar) or bad parameters; Memory_limit_exceeded if
///  `fit_memory_needed(J, n)` exceeds the memory allowed; Cancelled if the visitor stops the fit.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = parameters::Default_named_parameters>
auto fit_geodesic_dome(const PointRange& points, const NamedParameters& np = parameters::default_values()) {
  return internal::fit_geodesic_dome_impl<ConcurrencyTag>(points, np, internal::Fit_from_start());
}

namespace internal {
template <class ConcurrencyTag, class PointRange, class NamedParameters>
auto fit_geodesic_dome_impl(const PointRange& points, const NamedParameters& np, const Fit_from_start& from) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using CGAL::parameters::get_parameter_reference;
  using PointMap = typename CGAL::GetPointMap<PointRange, NamedParameters>::const_type;
  PointMap pmap = choose_parameter<PointMap>(get_parameter(np, CGAL::internal_np::point_map));
  using Point = typename boost::property_traits<PointMap>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;

  constexpr bool parallel = internal::is_parallel<ConcurrencyTag>();

  std::vector<internal::Fit_point> cloud = internal::validated_points(points, pmap);
  // A repeated position (a scanner's `0 0 0` for missed returns, overlapping
  // scans) is fitted once: counted as often as it was recorded it would pull
  // the center and the dome towards it, and the automatic level follows the
  // distinct points. `to_input` maps the distinct points back to the caller's.
  const std::size_t input_count = cloud.size();
  std::vector<std::size_t> to_input;
  {
    const std::vector<char> repeat = internal::Cloud_searcher::repeats(cloud);
    if (std::find(repeat.begin(), repeat.end(), char(1)) != repeat.end()) {
      std::size_t o = 0;
      for (std::size_t i = 0; i < cloud.size(); ++i)
        if (!repeat[i]) cloud[o++] = cloud[i], to_input.push_back(i);
      cloud.resize(o);
    }
  }

  internal::Fit_settings s;
  s.method = choose_parameter(get_parameter(np, internal_np::fitting_method), Fitting_method::Surface_attraction);
  s.matching = choose_parameter(get_parameter(np, internal_np::matching), Matching::Directional);
  s.data_attraction =
      choose_parameter(get_parameter(np, internal_np::data_attraction), Data_attraction::Nearest_surface_point);
  if (s.data_attraction == Data_attraction::Nearest_node) s.data_weight = 0.5;
  s.directional_weight = choose_parameter(get_parameter(np, internal_np::directional_weight), 0.2);
  s.a = choose_parameter(get_parameter(np, internal_np::approximation_force), 0.5);
  s.c = choose_parameter(get_parameter(np, internal_np::curvature_force), 0.2);
  s.d = choose_parameter(get_parameter(np, internal_np::damping), 0.3);
  s.normal_smoothing = choose_parameter(get_parameter(np, internal_np::normal_smoothing), 0.3);
  s.tangential_release = choose_parameter(get_parameter(np, internal_np::tangential_release), s.tangential_release);
  s.max_iterations = choose_parameter(get_parameter(np, internal_np::max_iterations), 150);
  s.tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), 1e-3);
  s.finest_move_tolerance = choose_parameter(get_parameter(np, internal_np::step_tolerance), s.finest_move_tolerance);
  const double ppn = choose_parameter(get_parameter(np, internal_np::points_per_node), 0.0);
  if (!parameters::is_default_parameter<NamedParameters, internal_np::points_per_node_t>::value && !(ppn > 0))
    throw Invalid_input("fit_geodesic_dome: points_per_node must be positive");
  const int J = choose_parameter(get_parameter(np, internal_np::level), automatic_fit_level(cloud.size(), s.method, ppn));
  const bool c2f = choose_parameter(get_parameter(np, internal_np::coarse_to_fine), true);
  // surface attraction starts from the icosahedron: each level then starts from a
  // coarser surface that already has the object's parts, where a sphere shrunk at
  // level 3 spans them (doc/fitting.md §0)
  int J0 = choose_parameter(get_parameter(np, internal_np::coarse_level),
                            s.method == Fitting_method::Surface_attraction ? 0 : std::min(J, 3));
  const std::uint64_t mem = choose_parameter(get_parameter(np, internal_np::memory_limit), std::uint64_t(0));
  Fit_visitor_base default_visitor;
  auto&& visitor = choose_parameter(get_parameter_reference(np, internal_np::visitor), default_visitor);

  if (J < 0 || J > maximum_supported_level)
    throw Invalid_input("fit_geodesic_dome: level " + std::to_string(J) + " not in [0, " +
                        std::to_string(maximum_supported_level) + "]");
  if (!(s.tangential_release >= 0) || !std::isfinite(s.tangential_release))
    throw Invalid_input("fit_geodesic_dome: tangential_release must be finite and at least 0");
  if (!(s.a > 0 && s.a <= 1) || !(s.c >= 0 && s.c <= 1) || !(s.d >= 0 && s.d < 1) || !(s.directional_weight > 0) ||
      s.max_iterations < 1 || !(s.tolerance > 0) || !(s.finest_move_tolerance > 0 && s.finest_move_tolerance < 1))
    throw Invalid_input("fit_geodesic_dome: parameters out of range (need 0 < approximation_force <= 1, "
                        "0 <= curvature_force <= 1, 0 <= damping < 1, directional_weight > 0, "
                        "max_iterations >= 1, tolerance > 0, 0 < step_tolerance < 1)");
  if (!c2f) J0 = J;
  J0 = std::max(0, std::min(J0, J));

  internal::check_memory(fit_memory_needed(J, cloud.size()), mem,
                         "fitting level " + std::to_string(J) + " (" + std::to_string(number_of_facets(J)) +
                             " nodes) to " + std::to_string(cloud.size()) + " points");
  Icosahedral_hierarchy h(J, parameters::memory_limit(mem));

  Fitted_dome<K> out;
  out.level = J;
  out.input_points = input_count;
  out.repeated_points = input_count - cloud.size();
  internal::Fit_point c{0, 0, 0};
  out.bbox = {cloud[0][0], cloud[0][1], cloud[0][2], cloud[0][0], cloud[0][1], cloud[0][2]};
  for (const auto& p : cloud)
    for (int i = 0; i < 3; ++i) {
      c[i] += p[i];
      out.bbox[i] = std::min(out.bbox[i], p[i]);
      out.bbox[3 + i] = std::max(out.bbox[3 + i], p[i]);
    }
  for (int i = 0; i < 3; ++i) c[i] /= double(cloud.size());
  double R = 0;
  for (const auto& p : cloud) R = std::max(R, internal::dist(p, c));
  R *= 1.05; // strictly enclosing
  const double diag = internal::box_diagonal(out.bbox);

  // Coarse levels are fitted to a random subset of the cloud (at most
  // coarse_points_per_node points per node, refining_points_per_node from a start
  // with the object's parts): they cannot resolve more, and the first
  // iterations, far from the cloud, are the most expensive queries.
  // Surface attraction draws the subset from the inliers: every point pulls in
  // that method, and isolated outliers (spikes) would pull nodes off the surface.
  std::vector<std::size_t> pool;
  if (s.method == Fitting_method::Surface_attraction)
    pool = from.distinct_inliers && s.outlier_ratio == internal::Fit_settings().outlier_ratio
               ? *from.distinct_inliers
               : internal::inliers<parallel>(cloud, s.outlier_ratio);
  else {
    pool.resize(cloud.size());
    for (std::size_t i = 0; i < pool.size(); ++i) pool[i] = i;
  }
  std::vector<std::size_t> order = pool;
  {
    std::mt19937_64 rng(0x5eed);
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  }
  std::unique_ptr<internal::Cloud_searcher> full, coarse;
  auto searcher_for_level = [&](int j) -> const internal::Cloud_searcher& {
    const std::size_t m =
        std::size_t(from.refines_start ? internal::refining_points_per_node : coarse_points_per_node) *
        number_of_facets(j);
    if (j == J || m >= pool.size()) {
      if (!full) full.reset(new internal::Cloud_searcher(internal::Cloud_searcher::make<parallel>(cloud, pool)));
      return *full;
    }
    std::vector<std::size_t> sub(order.begin(), order.begin() + std::ptrdiff_t(m));
    std::sort(sub.begin(), sub.end()); // keep the input's spatial coherence
    coarse.reset(new internal::Cloud_searcher(internal::Cloud_searcher::make<parallel>(cloud, sub)));
    return *coarse;
  };
  // initial dome: node k at center + R·direction of facet k, or the caller's
  std::vector<internal::Fit_point> P(number_of_facets(J0));
  if constexpr (parameters::is_default_parameter<NamedParameters, internal_np::initial_nodes_t>::value) {
    for (std::size_t k = 0; k < P.size(); ++k) {
      const auto d = h.facet_direction(J0, k);
      P[k] = {c[0] + R * d[0], c[1] + R * d[1], c[2] + R * d[2]};
    }
  } else {
    const auto& start = get_parameter(np, internal_np::initial_nodes);
    if (std::size_t(std::distance(std::begin(start), std::end(start))) != P.size())
      throw Invalid_input("fit_geodesic_dome: initial_nodes must have the " + std::to_string(P.size()) +
                          " nodes of level " + std::to_string(J0) + " (coarse_level)");
    std::size_t k = 0;
    for (const auto& p : start) {
      P[k] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      if (!std::isfinite(P[k][0]) || !std::isfinite(P[k][1]) || !std::isfinite(P[k][2]))
        throw Invalid_input("fit_geodesic_dome: initial_nodes has a coordinate that is not finite");
      ++k;
    }
  }
  std::vector<std::size_t> match;
  std::vector<internal::Fit_point> flat; // children on their parent's triangle, before the shift
  for (int j = J0; j <= J; ++j) {
    if (j > J0) {
      // subdivide: synthesis with zero details (children = parent), then a few
      // curvature-only steps to separate the coincident children
      std::vector<internal::Fit_point> Q(4 * P.size());
      if (s.method == Fitting_method::Surface_attraction) {
        flat.resize(Q.size());
        // children on the flat triangle of their parent in level j-1's surface:
        // the centroids of its 4 midpoint sub-triangles (center child 0, corner
        // child 1 + i at corner i), so that the new level starts embedded
        const auto V = surface_vertices_from_facet_values(h, j - 1, P);
        for (std::size_t k = 0; k < P.size(); ++k) {
          const auto& f = h.facet(j - 1, k);
          for (int i = 0; i < 3; ++i) Q[4 * k][i] = (V[f[0]][i] + V[f[1]][i] + V[f[2]][i]) / 3.0;
          for (int l = 0; l < 3; ++l) {
            const auto &u = V[f[l]], &v = V[f[(l + 1) % 3]], &w = V[f[(l + 2) % 3]];
            for (int i = 0; i < 3; ++i) Q[4 * k + 1 + std::size_t(l)][i] = (4 * u[i] + v[i] + w[i]) / 6.0;
          }
          // then shifted so that their area-weighted mean (eq. 12) is their
          // parent: the coarser levels, embedded so far, do not move
          double wsum = 0, mean[3] = {0, 0, 0};
          for (std::size_t l = 0; l < 4; ++l) {
            const auto& g = h.facet(j, 4 * k + l);
            const double w = internal::spherical_triangle_area(h.vertex(g[0]), h.vertex(g[1]), h.vertex(g[2]));
            wsum += w;
            for (int i = 0; i < 3; ++i) mean[i] += w * Q[4 * k + l][i];
          }
          for (std::size_t l = 0; l < 4; ++l) {
            flat[4 * k + l] = Q[4 * k + l];
            for (int i = 0; i < 3; ++i) Q[4 * k + l][i] += P[k][i] - mean[i] / wsum;
          }
        }
      } else
      for (std::size_t k = 0; k < Q.size(); ++k) Q[k] = P[k / 4];
      const auto& N = h.neighbors(j);
      std::vector<internal::Fit_point> T(Q.size());
      for (int it = 0; it < (s.method == Fitting_method::Surface_attraction ? 0 : s.smoothing_after_subdivision); ++it) {
        internal::fit_for<parallel>(Q.size(), [&](std::size_t k) {
          for (int i = 0; i < 3; ++i)
            T[k][i] = 0.5 * Q[k][i] + 0.5 * (Q[N[k][0]][i] + Q[N[k][1]][i] + Q[N[k][2]][i]) / 3.0;
        });
        Q.swap(T);
      }
      P.swap(Q);
    }
    const internal::Cloud_searcher& search = searcher_for_level(j);
    if (s.method == Fitting_method::Surface_attraction) {
      // the caller's step tolerance for level J; the coarser levels keep theirs,
      // as their residue stays in the finest one, or from a start with the
      // object's shape the same step relative to their edge length (Fit_from_start)
      internal::Fit_settings at = s;
      // Only a start given with the object's shape (`initial_nodes`) releases the
      // tangential smoothing where it pulls against the data
      // (`Fit_settings::tangential_release`): a sphere shrinking onto the object needs
      // all of it to spread its nodes (with the release, test_denoise.cpp's fits of a
      // noisy ellipsoid and vase from the sphere were farther than their bounds).
      if (parameters::is_default_parameter<NamedParameters, internal_np::initial_nodes_t>::value)
        at.tangential_release = 0;
      if (j == J) at.move_tolerance = s.finest_move_tolerance;
      else if (from.refines_start) at.move_tolerance = s.finest_move_tolerance * double(1 << (J - j));
      out.history.push_back(internal::fit_level_attraction<parallel>(h, j, search, c, diag, at, P, match, visitor,
                                                                      j > J0 ? &flat : nullptr));
    }
    else
      out.history.push_back(internal::fit_level<parallel>(h, j, search, c, diag, s, P, match, visitor));
    // the Lloyd centroids sit inside curved parts: the finest nodes end on local
    // planes. The surface pull puts the surface, not the nodes, on curved data (a
    // node on the data would put the surface inside): only its nodes over flat data
    // end on their plane, which the iterations reach only to their tolerance.
    if (j == J && s.method == Fitting_method::Surface_attraction && s.projection_neighbors > 0)
      internal::project_on_local_planes<parallel>(h, j, search, unsigned(s.projection_neighbors), P, s.keep_embedded,
                                                  s.data_attraction == Data_attraction::Nearest_surface_point);
    if (j == J) {
      out.nearest.resize(P.size());
      internal::fit_for<parallel>(P.size(), [&](std::size_t k) { out.nearest[k] = search.original(search.nearest(P[k])); });
    }
  }

  out.center = typename K::Point_3(c[0], c[1], c[2]);
  out.radius = R;
  out.nodes.reserve(P.size());
  for (const auto& p : P) out.nodes.emplace_back(p[0], p[1], p[2]);
  out.matches = match;
  if (!to_input.empty()) {
    for (auto& i : out.matches) i = i == out.npos ? i : to_input[i];
    for (auto& i : out.nearest) i = to_input[i];
  }
  return out;
}
} // namespace internal


/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
