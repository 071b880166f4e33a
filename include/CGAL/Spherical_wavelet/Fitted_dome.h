// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Fitted_dome.h
/// \ingroup PkgSphericalWaveletFitting
/// \brief The choices of `fit_geodesic_dome` (fit_geodesic_dome.h: fitting
/// method, matching, data attraction, with their run-time names) and what it
/// returns and the model is made from (`make_multiresolution_model`,
/// Multiresolution_model.h): the fitted node positions, their matches, the
/// input's bounding information and a report per level. Plain data.
#ifndef CGAL_SPHERICAL_WAVELET_FITTED_DOME_H
#define CGAL_SPHERICAL_WAVELET_FITTED_DOME_H

#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/name_tables.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletFitting
 *  @{ */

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
  /// the distinct points it was fitted to: on a coarse level a random subset of
  /// the cloud (`coarse_points_per_node` a node; 3 from the wrap start), with
  /// surface attraction drawn from the inliers
  std::size_t points = 0;
  int iterations = 0;    ///< iterations run at this level
  double mean_error = 0;  ///< mean node-to-match distance / bbox diagonal, last iteration
  std::size_t unmatched = 0; ///< nodes without a point in range (directional matching)
  /// why the level stopped
  Stop_reason reason = Stop_reason::Max_iterations;
  /// Faces of this level's surface and of the coarser ones (as the analysis
  /// averages them) that cross another face of their level when the level
  /// stopped: 0 when every level up to this one is embedded; -1 when not checked
  /// (the paper's model). A start that could not be untangled leaves some.
  long crossing_faces = -1;
};

/// \brief The result of the fit: node positions of level `level` (the finest
/// scaling coefficients λ_J,k) and what is needed to go on.
template <class K>
struct Fitted_dome {
  /// the kernel of the node positions
  using Kernel = K;
  /// the kernel's point type
  using Point_3 = typename K::Point_3;
  /// the level J of the dome
  int level = 0;
  std::vector<Point_3> nodes;        ///< F_J node positions, hierarchical order
  std::vector<std::size_t> matches;  ///< matched point per node (npos: none in range)
  std::vector<std::size_t> nearest;  ///< nearest input point per node (attributes)
  Point_3 center;                    ///< center of mass of the cloud
  double radius = 0;                 ///< radius of the initial enclosing sphere
  /// bounding box of the cloud (xmin, ymin, zmin, xmax, ymax, zmax)
  std::array<double, 6> bbox{{0, 0, 0, 0, 0, 0}};
  std::size_t input_points = 0;      ///< points given, repeats included
  std::size_t repeated_points = 0;   ///< points at a position an earlier point has (fitted once)
  std::vector<Fit_level_report> history; ///< one entry per fitted level, coarse to fine
  /// the value of `matches[k]` when node k matched no point
  static constexpr std::size_t npos = std::size_t(-1);
};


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

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
