// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file fit_geodesic_dome.h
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
/// Stopping rule per level: the mean node-to-match distance relative to the
/// cloud's bounding-box diagonal falls below `tolerance`, or has not improved by
/// 0.1 % for 8 iterations, or `max_iterations` is reached.
#ifndef CGAL_SPHERICAL_WAVELET_FIT_GEODESIC_DOME_H
#define CGAL_SPHERICAL_WAVELET_FIT_GEODESIC_DOME_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/internal/cloud_searcher.h>
#include <CGAL/Spherical_wavelet/internal/concurrency.h>
#include <CGAL/Spherical_wavelet/internal/directional_distance.h>
#include <CGAL/Spherical_wavelet/internal/dome_embedding.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/Spherical_wavelet/internal/nearest_surface_pull.h>
#include <CGAL/Spherical_wavelet/name_tables.h>
#include <CGAL/Spherical_wavelet/parameters.h>
#include <CGAL/Spherical_wavelet/validate_point_cloud.h>

#include <CGAL/Eigen_diagonalize_traits.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/K_neighbor_search.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <memory>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {

/// How a node chooses its point (DESIGN §6).
enum class Matching {
  Directional, ///< eq. 11, exact minimum of the directional distance (default)
  Euclidean    ///< nearest point (paper Fig. 4b)
};

/// Run-time names of the matchings (the tool's `--matching`; name_tables.h).
inline const Name_table<Matching>& matching_names() {
  static const Name_table<Matching> t{{"directional", Matching::Directional}, {"euclidean", Matching::Euclidean}};
  return t;
}

/// How the dome is pulled onto the cloud (DESIGN §6).
enum class Fitting_method {
  /// Beyond the paper (default): every input point pulls the nearest place of the
  /// dome's surface (data → model, `Data_attraction`), every node is pulled to its
  /// nearest point (model → data), and the nodes are redistributed tangentially,
  /// so that points of a limb that no node has reached still pull the dome out.
  Surface_attraction,
  /// The paper's deformable model (§4): node → point matching (eq. 11, or
  /// Euclidean) plus a curvature force.
  Deformable_model
};

/// Run-time names of the fitting methods (the tool's `--method`; name_tables.h).
inline const Name_table<Fitting_method>& fitting_method_names() {
  static const Name_table<Fitting_method> t{{"attraction", Fitting_method::Surface_attraction},
                                            {"paper", Fitting_method::Deformable_model}};
  return t;
}

/// Where, with `Fitting_method::Surface_attraction`, each input point pulls the
/// dome (data → model).
enum class Data_attraction {
  /// Default: the nearest place of the level's closed surface (a point of a
  /// triangle, found in a box hierarchy that is the icosahedral hierarchy itself,
  /// internal/nearest_surface_pull.h); the residual is shared by the nodes that
  /// shape the triangle in proportion to their barycentric weight. A flat
  /// triangle spanning a gap is pulled in by the points behind it, wherever on it
  /// they project, so that the surface enters concavities.
  Nearest_surface_point,
  /// The nearest node (a Lloyd step: each node moves towards the centroid of the
  /// points it claims). A large triangle claims nothing in its interior, so the
  /// points behind it pull only its corners.
  Nearest_node
};

/// Why a level's iterations stopped.
enum class Stop_reason {
  Converged,     ///< mean error below the tolerance, every node matched
  Stalled,       ///< the mean error stopped decreasing (no 0.1 % gain in `patience` iterations)
  Max_iterations ///< the iteration budget ran out
};

/// "converged", "stalled" or "max-iterations" (the fit report's spelling).
inline const char* to_string(Stop_reason r) {
  return r == Stop_reason::Converged ? "converged" : r == Stop_reason::Stalled ? "stalled" : "max-iterations";
}

/// What happened at one level of the fit.
struct Fit_level_report {
  int level = 0;         ///< the level j fitted
  std::size_t nodes = 0; ///< its nodes, F_j = 20·4^j
  int iterations = 0;    ///< iterations run at this level
  double mean_error = 0;  ///< mean node-to-match distance / bbox diagonal, last iteration
  std::size_t unmatched = 0; ///< nodes without a point in range (directional matching)
  Stop_reason reason = Stop_reason::Max_iterations;
  /// Faces of this level's surface and of the coarser ones (as the analysis
  /// averages them) that cross another face of their level when the level
  /// stopped: 0 when every level up to this one is embedded; -1 when not checked
  /// (the paper's model). A start that could not be untangled leaves some.
  long crossing_faces = -1;
};

/// \brief Progress and cancellation, in the style of
/// `Surface_mesh_simplification`'s visitor: derive and override what you need.
/// Returning false from `on_iteration` cancels the fit (it throws `Cancelled`).
struct Fit_visitor_base {
  /// Before the first iteration of a level.
  void on_level_started(int /*level*/, std::size_t /*nodes*/) {}
  /// After each iteration; false cancels the fit.
  bool on_iteration(int /*level*/, int /*iteration*/, double /*mean_error*/) { return true; }
  /// When a level stops, with its report.
  void on_level_finished(const Fit_level_report&) {}
};

/// \brief The result of the fit: node positions of level `level` (the finest
/// scaling coefficients λ_J,k) and what is needed to go on.
template <class K>
struct Fitted_dome {
  using Point_3 = typename K::Point_3;
  int level = 0;
  std::vector<Point_3> nodes;        ///< F_J node positions, hierarchical order
  std::vector<std::size_t> matches;  ///< matched point per node (npos: none in range)
  std::vector<std::size_t> nearest;  ///< nearest input point per node (attributes)
  Point_3 center;                    ///< center of mass of the cloud
  double radius = 0;                 ///< radius of the initial enclosing sphere
  std::array<double, 6> bbox{{0, 0, 0, 0, 0, 0}};
  std::size_t input_points = 0;      ///< points given, repeats included
  std::size_t repeated_points = 0;   ///< points at a position an earlier point has (fitted once)
  std::vector<Fit_level_report> history; ///< one entry per fitted level, coarse to fine
  static constexpr std::size_t npos = std::size_t(-1);
};

/// Points per node kept when fitting the coarse levels of coarse-to-fine.
constexpr int coarse_points_per_node = 16;

/// Points-per-node ratio r of the automatic level with the paper's deformable
/// model (nodes ≈ points / r): best measured on noisy and irregular clouds.
constexpr double default_points_per_node = 4.0;

/// Points-per-node ratio of the automatic level with surface attraction, and the
/// level below which it does not go for clouds of `dense_cloud_points` or more:
/// finer domes fit real shapes better even with fewer points than nodes (CGAL's
/// cactus, 620 points: mean error 0.12 % of the diagonal at level 4, 0.87 % at
/// level 2; benchmark/README.md, fitting suite).
constexpr double attraction_points_per_node = 2.0;
constexpr int attraction_minimum_level = 4;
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

namespace internal {


template <bool parallel, class F>
void fit_for(std::size_t n, const F& f) {
#ifdef CGAL_LINKED_WITH_TBB
  if (parallel && n >= 512) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
    return;
  }
#endif
  for (std::size_t i = 0; i < n; ++i) f(i);
}

inline double dist(const Fit_point& a, const Fit_point& b) { return distance(a, b); }

inline Fit_point dome_normal(const Fit_point& a, const Fit_point& b, const Fit_point& c, const Fit_point& fallback);

/// Unit normal of the plane through a node's 3 neighbors (counter-clockwise
/// around it), oriented away from the center (the paper's model works with
/// star-shaped domes); the radial direction when the neighbors are degenerate
/// (e.g. just after subdivision).
inline void node_normal(const Fit_point& p, const Fit_point& a, const Fit_point& b, const Fit_point& c,
                        const Fit_point& center, double* n) {
  const Fit_point R = {p[0] - center[0], p[1] - center[1], p[2] - center[2]};
  const double len = std::sqrt(R[0] * R[0] + R[1] * R[1] + R[2] * R[2]);
  const Fit_point fb = len > 0 ? Fit_point{R[0] / len, R[1] / len, R[2] / len} : Fit_point{0, 0, 1};
  Fit_point d = dome_normal(a, b, c, fb);
  if (d[0] * R[0] + d[1] * R[1] + d[2] * R[2] < 0) d = {-d[0], -d[1], -d[2]};
  n[0] = d[0], n[1] = d[1], n[2] = d[2];
}

struct Fit_settings {
  Fitting_method method = Fitting_method::Surface_attraction;
  Data_attraction data_attraction = Data_attraction::Nearest_surface_point;
  double data_weight = 0.7;       // surface attraction: share of the data → model pull (0.5 with Nearest_node)
  double smoothing = 0.5;         // surface attraction: tangential redistribution
  double normal_smooth = 0.1;     // surface attraction: smoothing across the surface
  double step_limit = 0.5;        // surface attraction: largest step / mean edge length at the node
  double move_tolerance = 2e-4;   // surface attraction: mean step / diagonal that ends a level
  bool keep_embedded = true;      // surface attraction: take back moves that make the level's surface self-intersect
  int projection_neighbors = 8;  // surface attraction, Nearest_node: points of the plane each node ends on (0: none)
  double outlier_ratio = 3.0;     // surface attraction: isolation of a point that counts as an outlier (0: keep all)
  int untangle_rounds = 50;       // surface attraction: smoothing rounds allowed to untangle a level
  double normal_smoothing = 0.3;   // fraction of F_c's normal component kept (1: the paper)
  Matching matching = Matching::Directional;
  double directional_weight = 0.2; // eq. 11; 1.0 covers tips better, is worse on noise (doc/fitting.md §3)
  double a = 0.5;                  // approximation force
  double c = 0.2;                  // curvature force
  double d = 0.3;                  // damping (momentum)
  int max_iterations = 150;
  double tolerance = 1e-3;
  int smoothing_after_subdivision = 3;
  int patience = 8; // iterations without 0.1 % progress before 'stalled'
};

/// Iterates the dome of `level` until a stopping rule holds.
template <bool parallel, class Visitor>
Fit_level_report fit_level(const Icosahedral_hierarchy& h, int level, const Cloud_searcher& search, const Fit_point& center, double diag,
                           const Fit_settings& s, std::vector<Fit_point>& P, std::vector<std::size_t>& match,
                           Visitor& visitor) {
  const std::size_t n = P.size();
  const auto& N = h.neighbors(level);
  std::vector<Fit_point> prev = P, next(n);
  std::vector<double> err(n);
  match.assign(n, std::size_t(-1));
  Fit_level_report rep;
  rep.level = level;
  rep.nodes = n;
  visitor.on_level_started(level, n);
  double best = std::numeric_limits<double>::max();
  int since_best = 0;
  for (int it = 1; it <= s.max_iterations; ++it) {
    fit_for<parallel>(n, [&](std::size_t k) {
      const Fit_point& p = P[k];
      const Fit_point &a = P[N[k][0]], &b = P[N[k][1]], &c = P[N[k][2]];
      std::size_t m;
      if (s.matching == Matching::Euclidean) {
        m = search.nearest(p);
      } else {
        Directional_query q;
        q.p = p;
        q.w = s.directional_weight;
        const Fit_point R = {p[0] - center[0], p[1] - center[1], p[2] - center[2]};
        q.range = std::sqrt(R[0] * R[0] + R[1] * R[1] + R[2] * R[2]);
        double nn[3];
        node_normal(p, a, b, c, center, nn);
        q.n = {nn[0], nn[1], nn[2]};
        m = (q.range > 0) ? search.directional(q) : std::size_t(-1);
      }
      match[k] = m == std::size_t(-1) ? m : search.original(m);
      Fit_point f{0, 0, 0};
      if (m != std::size_t(-1)) {
        const Fit_point& t = search.point(m);
        err[k] = dist(t, p);
        for (int i = 0; i < 3; ++i) f[i] += s.a * (t[i] - p[i]); // F_a
      } else {
        err[k] = -1;
      }
      // F_c: towards the neighbors' mean; its component along the node's normal is
      // scaled by normal_smoothing (1 = the paper's Laplacian, which also shrinks tips)
      double lap[3], nrm[3];
      node_normal(p, a, b, c, center, nrm);
      for (int i = 0; i < 3; ++i) lap[i] = (a[i] + b[i] + c[i]) / 3.0 - p[i];
      const double ln = lap[0] * nrm[0] + lap[1] * nrm[1] + lap[2] * nrm[2];
      for (int i = 0; i < 3; ++i) {
        f[i] += s.c * (lap[i] - (1.0 - s.normal_smoothing) * ln * nrm[i]);
        next[k][i] = p[i] + f[i] + s.d * (p[i] - prev[k][i]);  // damping term
      }
    });
    double sum = 0;
    std::size_t cnt = 0;
    for (double e : err)
      if (e >= 0) {
        sum += e;
        ++cnt;
      }
    rep.unmatched = n - cnt;
    rep.iterations = it;
    rep.mean_error = cnt ? sum / double(cnt) / diag : 1.0;
    prev.swap(P);  // prev = P_t
    P.swap(next);  // P = P_t+1
    if (!visitor.on_iteration(level, it, rep.mean_error)) throw Cancelled("fit cancelled by the visitor");
    if (rep.mean_error < s.tolerance && rep.unmatched == 0) {
      rep.reason = Stop_reason::Converged;
      break;
    }
    if (rep.mean_error < best * (1 - 1e-3)) {
      best = rep.mean_error;
      since_best = 0;
    } else if (++since_best >= s.patience) {
      rep.reason = Stop_reason::Stalled;
      break;
    }
  }
  visitor.on_level_finished(rep);
  return rep;
}

/// Indices of the points that are not isolated outliers, increasing. A point is
/// an outlier when the mean distance to its k = 8 nearest neighbors exceeds
/// `ratio` times the median of the same measure over those neighbors: a
/// comparison with its own neighborhood, so that a sparsely sampled region
/// (irregular density) is kept while a spike off the surface is not. Repeated
/// points are kept (their neighbors are the nearest other positions). Returns all points when fewer than 10 remain otherwise.
template <bool parallel>
std::vector<std::size_t> inliers(const std::vector<Fit_point>& cloud, double ratio) {
  std::vector<std::size_t> all(cloud.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  constexpr unsigned k = 8;
  if (!(ratio > 0) || cloud.size() < 4 * k) return all;
  const Cloud_searcher search = Cloud_searcher::make<parallel>(cloud);
  std::vector<double> spread(cloud.size());
  std::vector<std::vector<std::uint32_t>> nb(cloud.size());
  fit_for<parallel>(cloud.size(), [&](std::size_t i) {
    std::vector<std::size_t> q;
    search.k_nearest(cloud[i], k + 1, q);
    double t = 0;
    unsigned c = 0;
    for (std::size_t l : q) {
      const std::size_t j = search.original(l);
      const double d = dist(cloud[i], cloud[j]);
      if (d > 0 && c < k) t += d, ++c, nb[i].push_back(std::uint32_t(j)); // i's own position is not a neighbor
    }
    spread[i] = c ? t / double(c) : 0.0;
  });
  std::vector<std::size_t> keep;
  keep.reserve(cloud.size());
  std::vector<double> around;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    around.clear();
    for (std::uint32_t j : nb[i]) around.push_back(spread[j]);
    std::nth_element(around.begin(), around.begin() + std::ptrdiff_t(around.size() / 2), around.end());
    const double med = around.empty() ? 0.0 : around[around.size() / 2];
    if (!(spread[i] > ratio * med) || med == 0) keep.push_back(i);
  }
  return keep.size() >= 10 ? keep : all;
}

/// Outward unit normal of a node from its 3 neighbors, counter-clockwise
/// seen from outside (the dome's own orientation, valid for shapes that are
/// not star-shaped); `fallback` when they are degenerate.
inline Fit_point dome_normal(const Fit_point& a, const Fit_point& b, const Fit_point& c, const Fit_point& fallback) {
  return triangle_normal_or(a, b, c, fallback);
}

/// Marks (in `mark`) the level-`level` nodes that shape both faces of the
/// crossing pairs `bad` of level jj, less the pairs `tolerated` lists for jj;
/// returns whether any pair was left. Taking back the nodes of both faces gives
/// the pair its shape in the state that `tolerated` describes: it then crosses
/// only if tolerated, so that taking back ends.
inline bool mark_nodes_of_pairs(const Level_surface_check& chk, int jj, int level, std::vector<Face_pair> bad,
                                const std::vector<std::vector<Face_pair>>* tolerated, std::vector<char>& mark) {
  if (tolerated) {
    const auto& t = (*tolerated)[std::size_t(jj)];
    std::vector<Face_pair> fresh;
    std::set_difference(bad.begin(), bad.end(), t.begin(), t.end(), std::back_inserter(fresh));
    bad.swap(fresh);
  }
  const std::size_t span = std::size_t(1) << (2 * (level - jj));
  for (const Face_pair& p : bad)
    for (std::uint32_t f : {p.first, p.second})
      chk.for_each_node_of_face(f, [&](std::uint32_t g) {
        for (std::size_t k = g * span; k < (g + 1) * span; ++k) mark[k] = 1;
      });
  return !bad.empty();
}

/// Marks in `dirty` (one flag per face of level jj) the faces that moving the
/// level-`level` nodes with `moved[k]` changes, as the analysis averages level jj:
/// the faces around each coarser node whose descendants moved.
inline void mark_changed_faces(const Level_surface_check& chk, int jj, int level, const std::vector<char>& moved,
                               std::vector<char>& dirty) {
  const std::size_t span = std::size_t(1) << (2 * (level - jj)); // descendants of a level-jj node
  for (std::uint32_t g = 0; std::size_t(g) * span < moved.size(); ++g) {
    const auto first = moved.begin() + std::ptrdiff_t(std::size_t(g) * span);
    if (std::any_of(first, first + std::ptrdiff_t(span), [](char c) { return c != 0; }))
      chk.for_each_node_of_face(g, [&](std::uint32_t f) { dirty[f] = 1; });
  }
}

/// The self-intersecting pairs of every level 0..`level` of P, sorted.
inline std::vector<std::vector<Face_pair>> tangled_pairs(
    const std::vector<std::unique_ptr<Level_surface_check>>& checks, int level, const std::vector<Fit_point>& P,
    std::vector<std::vector<Fit_point>>& coarse) {
  average_levels(P, level, checks, coarse);
  std::vector<std::vector<Face_pair>> r(std::size_t(level) + 1);
  for (int jj = level; jj >= 0; --jj) {
    checks[std::size_t(jj)]->place(coarse[std::size_t(jj)]);
    r[std::size_t(jj)] = checks[std::size_t(jj)]->intersecting_pairs();
  }
  return r;
}

/// Takes back (next[k] = P[k]) the moves of the nodes that shape a crossing of
/// `next` at any level, round after round, until `next` has no crossing beyond
/// `tolerated` (nullptr: none). Ends because P itself passes. `reverted` marks
/// the nodes taken back.
/// The first round tests every level in full, finest first, up to the first with
/// a crossing; a later round tests a level in full only if no round has yet, and
/// otherwise only the pairs with a face that a take-back changed since its last
/// test: the faces of a crossing get back their P shape, and the other pairs were
/// tested already.
inline void take_back_tangling_moves(const std::vector<std::unique_ptr<Level_surface_check>>& checks, int level,
                                     const std::vector<Fit_point>& P, std::vector<Fit_point>& next,
                                     std::vector<char>& reverted,
                                     const std::vector<std::vector<Face_pair>>* tolerated = nullptr) {
  std::vector<std::vector<Fit_point>> coarse;
  std::vector<char> taken(P.size());
  std::fill(reverted.begin(), reverted.end(), 0);
  std::vector<char> tested(std::size_t(level) + 1, 0);
  // per level, the faces changed since the level was last tested
  std::vector<std::vector<char>> dirty(std::size_t(level) + 1);
  for (int jj = 0; jj <= level; ++jj) dirty[std::size_t(jj)].assign(number_of_facets(jj), 0);
  for (;;) {
    average_levels(next, level, checks, coarse);
    std::fill(taken.begin(), taken.end(), 0);
    bool found = false;
    for (int jj = level; jj >= 0 && !found; --jj) {
      Level_surface_check& chk = *checks[std::size_t(jj)];
      std::vector<char>& d = dirty[std::size_t(jj)];
      std::vector<std::uint32_t> among;
      if (tested[std::size_t(jj)]) {
        for (std::uint32_t f = 0; f < d.size(); ++f)
          if (d[f]) among.push_back(f);
        if (among.empty()) continue;
      }
      std::fill(d.begin(), d.end(), 0);
      chk.place(coarse[std::size_t(jj)]);
      std::vector<Face_pair> bad = tested[std::size_t(jj)] ? chk.intersecting_pairs_among(among) : chk.intersecting_pairs();
      tested[std::size_t(jj)] = 1;
      found = mark_nodes_of_pairs(chk, jj, level, std::move(bad), tolerated, taken);
    }
    if (!found) return;
    // the nodes taken back in this round, and the faces they change on every level
    std::vector<char> moved(P.size(), 0);
    bool changed_any = false;
    for (std::size_t k = 0; k < P.size(); ++k)
      if (taken[k] && !reverted[k]) next[k] = P[k], reverted[k] = 1, moved[k] = 1, changed_any = true;
    if (!changed_any) return; // cannot happen: P itself passes
    for (int jj = 0; jj <= level; ++jj)
      mark_changed_faces(*checks[std::size_t(jj)], jj, level, moved, dirty[std::size_t(jj)]);
  }
}

/// The crossing pairs of every level 0..`level` of a dome, kept up to date as its
/// nodes move: after a move, only the pairs with a face the move changed (on
/// each level, as the analysis averages it) are tested again.
class Level_crossings {
public:
  Level_crossings(const std::vector<std::unique_ptr<Level_surface_check>>& checks, int level,
                  const std::vector<Fit_point>& P)
      : checks_(checks), level_(level), pairs_(tangled_pairs(checks, level, P, coarse_)) {}

  /// P, of which only the nodes with `moved[k]` changed since the last call.
  void update(const std::vector<Fit_point>& P, const std::vector<char>& moved) {
    average_levels(P, level_, checks_, coarse_);
    for (int jj = level_; jj >= 0; --jj) {
      Level_surface_check& chk = *checks_[std::size_t(jj)];
      std::vector<char> dirty(number_of_facets(jj), 0);
      mark_changed_faces(chk, jj, level_, moved, dirty);
      std::vector<std::uint32_t> among;
      for (std::uint32_t f = 0; f < dirty.size(); ++f)
        if (dirty[f]) among.push_back(f);
      if (among.empty()) continue;
      chk.place(coarse_[std::size_t(jj)]);
      std::vector<Face_pair>& p = pairs_[std::size_t(jj)];
      p.erase(std::remove_if(p.begin(), p.end(), [&](const Face_pair& q) { return dirty[q.first] || dirty[q.second]; }),
              p.end());
      const std::vector<Face_pair> fresh = chk.intersecting_pairs_among(among);
      const std::size_t old = p.size();
      p.insert(p.end(), fresh.begin(), fresh.end());
      std::inplace_merge(p.begin(), p.begin() + std::ptrdiff_t(old), p.end());
    }
  }

  /// Per level, the crossing pairs, sorted.
  const std::vector<std::vector<Face_pair>>& pairs() const { return pairs_; }

  /// Level jj's nodes as the analysis averages them from the last state given.
  const std::vector<Fit_point>& level_points(int jj) const { return coarse_[std::size_t(jj)]; }

  /// The finest level with a crossing, -1 when every level is embedded.
  int finest_tangled() const {
    for (int jj = level_; jj >= 0; --jj)
      if (!pairs_[std::size_t(jj)].empty()) return jj;
    return -1;
  }

  /// The coarsest level with a crossing, -1 when every level is embedded.
  int coarsest_tangled() const {
    for (int jj = 0; jj <= level_; ++jj)
      if (!pairs_[std::size_t(jj)].empty()) return jj;
    return -1;
  }

  /// The crossing faces on all levels, and on the levels coarser than `level`:
  /// the order in which untangling compares states (fewer in all, then fewer on
  /// the coarser levels, which every finer level inherits).
  std::pair<std::size_t, std::size_t> counts() const {
    std::size_t below = 0;
    for (int jj = 0; jj < level_; ++jj) below += faces_of_pairs(pairs_[std::size_t(jj)]).size();
    return {below + faces_of_pairs(pairs_[std::size_t(level_)]).size(), below};
  }

private:
  const std::vector<std::unique_ptr<Level_surface_check>>& checks_;
  int level_;
  std::vector<std::vector<Fit_point>> coarse_;
  std::vector<std::vector<Face_pair>> pairs_;
};

/// Untangles a dome whose surfaces self-intersect: the nodes of the crossing
/// triangles (and one ring around them) move half-way to the mean of their 3
/// neighbors, round after round, until every level is embedded, `max_rounds`
/// have passed, or 10 rounds have not reduced the nodes to move. P becomes the
/// better of itself and the last round's state (`Level_crossings::counts`: fewer
/// crossings in all, then on the coarser levels), whose `Level_crossings::counts` are
/// returned (first 0: embedded). A crossing of a coarser level is smoothed on
/// that level, its moves carried down to every node below. Each round smooths
/// the finest tangled level (its crossings are the most local), or with
/// `coarsest_first` the coarsest: smoothing a fine level moves the means of the
/// coarser ones, and in a narrow place that can keep tangling a coarse level
/// again and again.
inline std::pair<std::size_t, std::size_t> untangle(const Icosahedral_hierarchy& h, int level,
                            const std::vector<std::unique_ptr<Level_surface_check>>& checks,
                            std::vector<Fit_point>& P, int max_rounds, bool coarsest_first = false) {
  const auto& N = h.neighbors(level);
  Level_crossings crossings(checks, level, P);
  const auto start = crossings.counts();
  if (start.first == 0) return start;
  std::vector<Fit_point> R = P, Q;
  std::vector<char> mark(P.size()), moved(P.size());
  std::size_t fewest = std::numeric_limits<std::size_t>::max();
  for (int r = 0, since = 0; r < max_rounds && since < 10; ++r, ++since) {
    const int at = coarsest_first ? crossings.coarsest_tangled() : crossings.finest_tangled();
    if (at < 0) {
      P.swap(R);
      return {0, 0};
    }
    std::fill(mark.begin(), mark.end(), 0);
    std::fill(moved.begin(), moved.end(), 0);
    mark_nodes_of_pairs(*checks[std::size_t(at)], at, level, crossings.pairs()[std::size_t(at)], nullptr, mark);
    const std::size_t marked = std::size_t(std::count(mark.begin(), mark.end(), char(1)));
    if (marked < fewest) fewest = marked, since = 0;
    if (at < level) {
      // A crossing of a coarser level: smoothing the finest nodes hardly moves
      // their means, so the smoothing is done on level `at`, and every node of
      // `level` below a moved node moves with it (its mean moves as much).
      const auto& Nc = h.neighbors(at);
      const std::vector<Fit_point>& C = crossings.level_points(at);
      const std::size_t span = std::size_t(1) << (2 * (level - at));
      std::vector<char> grown(C.size(), 0);
      for (std::size_t g = 0; g < C.size(); ++g)
        if (mark[g * span]) grown[g] = grown[Nc[g][0]] = grown[Nc[g][1]] = grown[Nc[g][2]] = 1;
      for (std::size_t g = 0; g < C.size(); ++g) {
        if (!grown[g]) continue;
        double d[3];
        for (int i = 0; i < 3; ++i) d[i] = 0.5 * ((C[Nc[g][0]][i] + C[Nc[g][1]][i] + C[Nc[g][2]][i]) / 3.0 - C[g][i]);
        for (std::size_t k = g * span; k < (g + 1) * span; ++k) {
          for (int i = 0; i < 3; ++i) R[k][i] += d[i];
          moved[k] = 1;
        }
      }
    } else {
      std::vector<char>& grown = moved;
      grown = mark;
      for (std::size_t k = 0; k < R.size(); ++k)
        if (mark[k]) grown[N[k][0]] = grown[N[k][1]] = grown[N[k][2]] = 1;
      Q = R;
      for (std::size_t k = 0; k < R.size(); ++k)
        if (grown[k])
          for (int i = 0; i < 3; ++i) Q[k][i] = 0.5 * R[k][i] + 0.5 * (R[N[k][0]][i] + R[N[k][1]][i] + R[N[k][2]][i]) / 3.0;
      R.swap(Q);
    }
    crossings.update(R, moved);
  }
  const auto left = crossings.counts();
  if (!(left < start)) return start;
  P.swap(R);
  return left;
}

/// Untangles the start of a level of the surface attraction, P, which the fit
/// needs embedded to check its moves against. A subdivision's children carry
/// their parent's offset from the coarser surface (the coarser levels stay as
/// fitted), which in a narrow gap (between legs) can push the two sides through
/// each other. Tried in turn until one is embedded, each followed by smoothing
/// (`untangle`, `rounds`): the start as it is; with `flat` (the children on
/// their parent's triangle; the coarser levels then follow the children), the
/// children with half the offset, then on `flat`. If none is, the same again,
/// untangled coarsest level first. P becomes the candidate with the fewest
/// crossings in all, then on the coarser levels; returns its counts (first 0:
/// embedded).
inline std::pair<std::size_t, std::size_t> untangle_level_start(
    const Icosahedral_hierarchy& h, int level, const std::vector<std::unique_ptr<Level_surface_check>>& checks,
    std::vector<Fit_point>& P, int rounds, const std::vector<Fit_point>* flat = nullptr) {
  const int candidates = flat ? 3 : 1;
  const auto candidate = [&](int c) {
    std::vector<Fit_point> Q = P;
    if (c > 0)
      for (std::size_t k = 0; k < P.size(); ++k)
        for (int i = 0; i < 3; ++i) Q[k][i] = (*flat)[k][i] + (c == 1 ? 0.5 : 0.0) * (P[k][i] - (*flat)[k][i]);
    return Q;
  };
  // untangle keeps P when it does not reduce the crossings: the first try's
  // result is P's own score at worst
  std::vector<Fit_point> best = P;
  auto best_score = untangle(h, level, checks, best, rounds);
  for (int attempt = 1; attempt < 2 * candidates && best_score.first > 0; ++attempt) {
    std::vector<Fit_point> Q = candidate(attempt % candidates);
    const auto sc = untangle(h, level, checks, Q, rounds, attempt >= candidates);
    if (sc < best_score) best.swap(Q), best_score = sc;
  }
  P.swap(best);
  return best_score;
}

/// One level of `Fitting_method::Surface_attraction`. Each iteration, with all
/// nodes moving at once (Jacobi: independent of the thread count):
/// - data → model (`Data_attraction::Nearest_surface_point`, the default): every
///   point x of the cloud pulls the nearest place y of the level's surface;
///   C_k = P_k + the weighted mean of the residuals x − y that node k shapes
///   (internal/nearest_surface_pull.h). With `Nearest_node`, x is claimed by its
///   nearest node and C_k is the centroid of the points node k claims (a Lloyd step);
/// - model → data: q_k, the point nearest to node k;
/// - the node moves by a·(T_k − P_k) with T_k = w·C_k + (1 − w)·q_k (q_k alone if no
///   point pulls it), plus s·L_t + s_n·L_n, the tangential and normal parts of
///   L = mean of its 3 neighbors − P_k;
/// - the step is capped at `step_limit` × the node's mean edge length, so that
///   no node jumps over its neighbors (the cause of folds).
template <bool parallel, class Visitor>
Fit_level_report fit_level_attraction(const Icosahedral_hierarchy& h, int level, const Cloud_searcher& search,
                                      const Fit_point& center, double diag, const Fit_settings& s,
                                      std::vector<Fit_point>& P, std::vector<std::size_t>& match, Visitor& visitor,
                                      const std::vector<Fit_point>* flat = nullptr) {
  const std::size_t n = P.size(), m = search.size();
  const auto& N = h.neighbors(level);
  std::vector<Fit_point> next(n), sum(n);
  std::vector<double> weight(n);
  std::vector<Surface_hit> hits;
  const bool to_surface = s.data_attraction == Data_attraction::Nearest_surface_point;
  const Vertex_facets vf = to_surface ? h.vertex_facets(level) : Vertex_facets();
  std::vector<double> err(n), step(n), pace(n, 1.0);
  std::vector<char> reverted(n);
  std::vector<std::unique_ptr<Level_surface_check>> checks;
  std::vector<std::vector<Fit_point>> coarse;
  if (s.keep_embedded)
    for (int jj = 0; jj <= level; ++jj) checks.emplace_back(new Level_surface_check(h, jj, parallel));
  // the moves are checked against an embedded start (untangle_level_start)
  bool embedded = checks.empty() || untangle_level_start(h, level, checks, P, s.untangle_rounds, flat).first == 0;
  std::vector<std::uint32_t> owner(to_surface ? 0 : m);
  match.assign(n, std::size_t(-1));
  Fit_level_report rep;
  rep.level = level;
  rep.nodes = n;
  visitor.on_level_started(level, n);
  double best = std::numeric_limits<double>::max();
  int since_best = 0;
  for (int it = 1; it <= s.max_iterations; ++it) {
    if (to_surface) {
      // data → model: each point pulls the nearest place of the level's surface
      nearest_surface_pull(
          h, level, vf, P, m, [&](std::size_t i) -> const Fit_point& { return search.point(i); },
          [](std::size_t count, const auto& f) { fit_for<parallel>(count, f); }, sum, weight, hits);
    } else {
      // data → model: each point is claimed by its nearest node
      const Cloud_searcher nodes = Cloud_searcher::make<parallel>(P);
      fit_for<parallel>(m, [&](std::size_t i) { owner[i] = std::uint32_t(nodes.original(nodes.nearest(search.point(i)))); });
      std::fill(sum.begin(), sum.end(), Fit_point{0, 0, 0});
      std::fill(weight.begin(), weight.end(), 0.0);
      for (std::size_t i = 0; i < m; ++i) { // sequential: sums in point order, bitwise reproducible
        const Fit_point& x = search.point(i);
        Fit_point& t = sum[owner[i]];
        t[0] += x[0], t[1] += x[1], t[2] += x[2];
        weight[owner[i]] += 1;
      }
    }
    fit_for<parallel>(n, [&](std::size_t k) {
      const Fit_point& p = P[k];
      const Fit_point &a = P[N[k][0]], &b = P[N[k][1]], &c = P[N[k][2]];
      const std::size_t qi = search.nearest(p);
      const Fit_point& q = search.point(qi);
      match[k] = search.original(qi);
      err[k] = dist(q, p);
      Fit_point T = q;
      if (weight[k] > 0) {
        // the data's target: the node moved by its mean residual, or the centroid it claims
        const double inv = 1.0 / weight[k];
        for (int i = 0; i < 3; ++i)
          T[i] = s.data_weight * (to_surface ? p[i] + sum[k][i] * inv : sum[k][i] * inv) + (1 - s.data_weight) * q[i];
      }
      const Fit_point radial = {p[0] - center[0], p[1] - center[1], p[2] - center[2]};
      const double rl = std::sqrt(radial[0] * radial[0] + radial[1] * radial[1] + radial[2] * radial[2]);
      const Fit_point fb = rl > 0 ? Fit_point{radial[0] / rl, radial[1] / rl, radial[2] / rl} : Fit_point{0, 0, 1};
      const Fit_point nrm = dome_normal(a, b, c, fb);
      double L[3], D[3];
      for (int i = 0; i < 3; ++i) L[i] = (a[i] + b[i] + c[i]) / 3.0 - p[i];
      const double ln = L[0] * nrm[0] + L[1] * nrm[1] + L[2] * nrm[2];
      const double ell = (dist(a, p) + dist(b, p) + dist(c, p)) / 3.0;
      for (int i = 0; i < 3; ++i)
        D[i] = s.a * (T[i] - p[i]) + s.smoothing * (L[i] - ln * nrm[i]) + s.normal_smooth * ln * nrm[i];
      double len = std::sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]);
      const double cap = s.step_limit * ell * pace[k];
      if (len > cap && len > 0) {
        for (int i = 0; i < 3; ++i) D[i] *= cap / len;
        len = cap;
      }
      step[k] = len;
      for (int i = 0; i < 3; ++i) next[k][i] = p[i] + D[i];
    });
    if (!checks.empty()) {
      // Every move that makes a triangle of this level (or of a coarser level,
      // as the analysis averages it) cross another is taken back. P is
      // embedded, so taking back all of them ends the loop. A node taken back
      // moves at half its pace next time and recovers it when it moves freely.
      // When the start could not be untangled, the defects P has are tolerated
      // and only new ones are taken back, so that they never grow.
      std::vector<std::vector<Face_pair>> had;
      if (!embedded) had = tangled_pairs(checks, level, P, coarse);
      take_back_tangling_moves(checks, level, P, next, reverted, embedded ? nullptr : &had);
      for (std::size_t k = 0; k < n; ++k)
        if (reverted[k]) step[k] = 0;
      for (std::size_t k = 0; k < n; ++k) pace[k] = reverted[k] ? 0.5 * pace[k] : std::min(1.0, 1.5 * pace[k]);
    }
    P.swap(next);
    // a start that could not be untangled is tried again as the fit moves it (the
    // data, embedded, pulls the folded parts apart); a try that leaves more
    // crossings is not kept, so that they never spread
    if (!checks.empty() && !embedded) embedded = untangle(h, level, checks, P, 5).first == 0;
    double e = 0, mv = 0;
    for (std::size_t k = 0; k < n; ++k) e += err[k], mv += step[k];
    rep.unmatched = 0;
    rep.iterations = it;
    rep.mean_error = e / double(n) / diag;
    const double mean_step = mv / double(n) / diag;
    if (!visitor.on_iteration(level, it, rep.mean_error)) throw Cancelled("fit cancelled by the visitor");
    if (mean_step < s.move_tolerance) {
      rep.reason = Stop_reason::Converged;
      break;
    }
    if (rep.mean_error < best * (1 - 1e-3)) {
      best = rep.mean_error;
      since_best = 0;
    } else if (++since_best >= 2 * s.patience) {
      rep.reason = Stop_reason::Stalled;
      break;
    }
  }
  if (!checks.empty()) rep.crossing_faces = embedded ? 0 : long(Level_crossings(checks, level, P).counts().first);
  visitor.on_level_finished(rep);
  return rep;
}

/// Moves each node onto the plane fitted (PCA) to its k nearest points: the
/// Lloyd centroids of the fit sit inside curved parts of the surface by about
/// (spacing)²/(2·radius), and the plane removes that bias and averages noise.
/// Moves that would tangle a level are taken back, as in the fit.
/// With `flat_only`, only the nodes whose k points lie on a plane (out-of-plane
/// variance ≤ 1e-8 of the total: a CAD part's faces) move; the surface pull puts
/// the surface on curved data with its nodes off it, which a plane would undo.
template <bool parallel>
void project_on_local_planes(const Icosahedral_hierarchy& h, int level, const Cloud_searcher& search, unsigned k,
                             std::vector<Fit_point>& P, bool keep_embedded, bool flat_only = false) {
  const std::size_t n = P.size();
  std::vector<Fit_point> next(n);
  fit_for<parallel>(n, [&](std::size_t i) {
    std::vector<std::size_t> nb;
    search.k_nearest(P[i], k, nb);
    next[i] = P[i];
    if (nb.size() < 3) return;
    double c[3] = {0, 0, 0};
    for (std::size_t q : nb)
      for (int d = 0; d < 3; ++d) c[d] += search.point(q)[d];
    for (double& x : c) x /= double(nb.size());
    std::array<double, 6> cov{{0, 0, 0, 0, 0, 0}};
    for (std::size_t q : nb) {
      const Fit_point& x = search.point(q);
      const double u = x[0] - c[0], v = x[1] - c[1], w = x[2] - c[2];
      cov[0] += u * u, cov[1] += u * v, cov[2] += u * w, cov[3] += v * v, cov[4] += v * w, cov[5] += w * w;
    }
    std::array<double, 3> ev;
    std::array<double, 9> evec;
    CGAL::Eigen_diagonalize_traits<double, 3>::diagonalize_selfadjoint_covariance_matrix(cov, ev, evec);
    if (flat_only && !(ev[0] <= 1e-8 * (ev[0] + ev[1] + ev[2]))) return;
    const double nx = evec[0], ny = evec[1], nz = evec[2]; // smallest eigenvalue first: the normal
    const double t = (P[i][0] - c[0]) * nx + (P[i][1] - c[1]) * ny + (P[i][2] - c[2]) * nz;
    next[i] = {P[i][0] - t * nx, P[i][1] - t * ny, P[i][2] - t * nz};
  });
  if (next == P) return; // nothing moved (with flat_only, curved data): nothing to check
  if (keep_embedded) {
    std::vector<std::unique_ptr<Level_surface_check>> checks;
    for (int j = 0; j <= level; ++j) checks.emplace_back(new Level_surface_check(h, j, parallel));
    std::vector<char> reverted(n, 0);
    // P must be embedded for the moves to be taken back to a clean state
    if (untangle(h, level, checks, P, 0).first != 0) return;
    take_back_tangling_moves(checks, level, P, next, reverted);
  }
  P.swap(next);
}

} // namespace internal

/// \brief Bytes `fit_geodesic_dome` needs at its peak to fit level `level` to
/// `points` points: the hierarchy, about 500 bytes a node (positions, matches,
/// the node search tree, the embedding checks of every level) and 310 a point
/// (copies of the cloud, its search tree, the outlier test, each point's
/// nearest place of the surface), as measured (benchmark/README.md, "Scale").
/// The fit refuses a level whose estimate exceeds the memory allowed.
inline std::uint64_t fit_memory_needed(int level, std::size_t points) {
  return Icosahedral_hierarchy::memory_needed(level) + 500 * std::uint64_t(number_of_facets(level)) +
         310 * std::uint64_t(points);
}

/// \brief Fits the geodesic dome to a point cloud.
///
/// Points at the same position are fitted once (`Fitted_dome::repeated_points`
/// counts the others); the automatic level follows the distinct points.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag` (TBB); results are identical.
/// \param points a range of points (any CGAL kernel), read through `point_map`
/// \param np optional named parameters (package names from `parameters.h` first):
///  - `level(J)`: dome level (default: `automatic_fit_level(n, method, points_per_node)`)
///  - `points_per_node(r)`: ratio for the automatic level (default 2 with surface
///    attraction, 4 with the paper's model; see `automatic_fit_level`)
///  - `fitting_method(Fitting_method)`: `Surface_attraction` (default) or
///    `Deformable_model` (the paper's); the next four apply to the paper's model only
///  - `data_attraction(Data_attraction)`: surface attraction only: `Nearest_surface_point`
///    (default) or `Nearest_node` (a Lloyd step)
///  - `matching(Matching)`: `Directional` (default) or `Euclidean`
///  - `directional_weight(w)`: weight of |l| in eq. 11 (default 0.2)
///  - `approximation_force(a)` (default 0.5; both methods), `curvature_force(c)` (0.2),
///    `damping(d)` (0.3)
///  - `max_iterations(n)` per level (default 150), `tolerance(t)` (default 1e-3,
///    relative to the bounding-box diagonal)
///  - `coarse_to_fine(bool)` (default true), `coarse_level(j)`: where coarse to fine
///    starts (default 0 with surface attraction, min(J, 3) with the paper's model)
///  - `initial_nodes(range)`: the F_j0 node positions (points of any kernel) of
///    level j0 = `coarse_level` to start from instead of the enclosing sphere, e.g.
///    `compute_wrap_start(points, j0).nodes` (wrap_start.h, whose
///    `fit_geodesic_dome_from_wrap` does both steps)
///  - `visitor(v)`: a `Fit_visitor_base`-like object (by reference: wrap in std::ref)
///  - `memory_limit(bytes)`: for the whole fit, `fit_memory_needed` (default: what the machine has)
///  - CGAL's `point_map(pm)`
/// \returns the fitted dome of level J
/// \throws Invalid_input on a bad cloud (empty, non-finite, < 4 distinct points,
///  coincident, collinear, coplanar) or bad parameters; Memory_limit_exceeded if
///  `fit_memory_needed(J, n)` exceeds the memory allowed; Cancelled if the visitor stops the fit.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = parameters::Default_named_parameters>
auto fit_geodesic_dome(const PointRange& points, const NamedParameters& np = parameters::default_values()) {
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
  s.max_iterations = choose_parameter(get_parameter(np, internal_np::max_iterations), 150);
  s.tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), 1e-3);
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
  if (!(s.a > 0 && s.a <= 1) || !(s.c >= 0 && s.c <= 1) || !(s.d >= 0 && s.d < 1) || !(s.directional_weight > 0) ||
      s.max_iterations < 1 || !(s.tolerance > 0))
    throw Invalid_input("fit_geodesic_dome: parameters out of range (need 0 < approximation_force <= 1, "
                        "0 <= curvature_force <= 1, 0 <= damping < 1, directional_weight > 0, "
                        "max_iterations >= 1, tolerance > 0)");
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
  // coarse_points_per_node points per node): they cannot resolve more, and the
  // first iterations, far from the cloud, are the most expensive queries.
  // Surface attraction draws the subset from the inliers: every point pulls in
  // that method, and isolated outliers (spikes) would pull nodes off the surface.
  std::vector<std::size_t> pool;
  if (s.method == Fitting_method::Surface_attraction)
    pool = internal::inliers<parallel>(cloud, s.outlier_ratio);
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
    const std::size_t m = std::size_t(coarse_points_per_node) * number_of_facets(j);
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
    if (s.method == Fitting_method::Surface_attraction)
      out.history.push_back(internal::fit_level_attraction<parallel>(h, j, search, c, diag, s, P, match, visitor,
                                                                      j > J0 ? &flat : nullptr));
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

/// \brief Per-node attribute from per-point values (color, normal): the value
/// of each node's nearest input point.
template <class K, class T>
std::vector<T> node_attributes(const Fitted_dome<K>& dome, const std::vector<T>& per_point) {
  if (per_point.size() != dome.input_points)
    throw Invalid_input("node_attributes: " + std::to_string(per_point.size()) + " values for " +
                        std::to_string(dome.input_points) + " input points");
  std::vector<T> r(dome.nearest.size());
  for (std::size_t k = 0; k < r.size(); ++k) r[k] = per_point[dome.nearest[k]];
  return r;
}

/// \brief The model of a fitted dome: analysis of its nodes (and channels), plus the
/// dome's bounding information. `weighting` is a policy name (`std::string`, whose
/// weights are built in the call) or precomputed weights shared with the caller
/// (`std::shared_ptr<const Transform_weights>`): the two overloads for node values
/// in Multiresolution_model.h.
template <class K, class Weighting>
Multiresolution_model<K> make_multiresolution_model(
    const Fitted_dome<K>& dome, const Weighting& weighting,
    const std::map<std::string, std::vector<Channel_value>>& channels = {}) {
  Multiresolution_model<K> m = make_multiresolution_model<K>(dome.nodes, weighting, channels);
  m.center = {CGAL::to_double(dome.center.x()), CGAL::to_double(dome.center.y()), CGAL::to_double(dome.center.z())};
  m.radius = dome.radius;
  m.bbox = dome.bbox;
  m.input_points = dome.input_points;
  return m;
}

} // namespace Spherical_wavelet
} // namespace CGAL

#endif
