// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file selective_fusion.h
/// \ingroup PkgSphericalWaveletFusion
/// \brief Selective fusion simplification (paper §6.2, Fig. 13; DESIGN §7):
/// a rugosity measure per parent facet from its detail coefficients, fusion of
/// smooth parents into an adaptive set of active facets across levels, and two
/// outputs: the adaptive dome (wireframe) and a closed, crack-free triangle surface.
///
/// \code
///   namespace SWP = CGAL::Spherical_wavelet::parameters;
///   Icosahedral_hierarchy h(model.finest_level());
///   Adaptive_facets a = selective_fusion(model, h, SWP::threshold(0.02).fusion_steps(2));
///   Adaptive_facets b = selective_fusion(model, h, SWP::target_faces(5000));
///   Surface_mesh<Point_3> mesh;
///   adaptive_surface(model, h, a, mesh);      // closed, 2-manifold, no T-junction
///   Surface_mesh<Point_3> dome;
///   adaptive_dome(model, h, a, dome);          // node per active facet at λ_j,k
/// \endcode
///
/// **Rugosity** (`Rugosity_measure::relative`, the default). For parent k of level j
/// with children c_l = 4k + l, the details are γ_l = λ_j+1,c_l − λ_j,k (eq. 14; the
/// center child's γ_0 is the one eq. 16 leaves implicit). With n the unit normal of
/// the plane through the parent's 3 level-j neighbors (the normal of the fitting,
/// DESIGN §6) and s the parent's size, the mean length of its 3 dome edges
/// |λ_j,k − λ_j,N_i|:
/// \code
///   ρ_j,k = Σ_{l=0..3} |n · γ_l| / (4 s)
/// \endcode
/// the mean distance of the children to the parent's tangent plane, in units of
/// the parent's size: 0 on a plane, ≈ s/(8R) on a sphere of radius R, invariant
/// under similarities. Only the normal part of γ is used because the tangential
/// part, the spread of the 4 children around their parent, is ≈ s/2 everywhere
/// and says nothing about flatness (`Rugosity_measure::magnitude`, Σ|γ_l|/(4s),
/// keeps it, for comparison). `Rugosity_measure::absolute` divides by the model's
/// bounding-box diagonal instead of s: a deviation relative to the object.
///
/// **Fusion.** Level J is the start. A parent whose 4 children are all active
/// (leaves) and whose rugosity is below the threshold replaces them. Step s fuses
/// at level J − s, so `fusion_steps(K)` makes J − K the coarsest level (paper:
/// "level 3 is an upper limit" for one step from level 4). With `target_faces(N)`,
/// fusion instead takes the smoothest candidate first (a priority queue, still
/// leaves-only, see `selective_fusion`) until the surface has at most N
/// triangles. "Smoothest" is then
/// `Rugosity_measure::deviation` by default: the largest distance of the level-J
/// surface inside the parent to the plane of its triangle, over the object's size,
/// i.e. the geometric error that fusing it makes (not one level's details: those
/// miss what the finer levels fused before); at a given budget its Hausdorff
/// distance is the lowest of the measures in most cases (doc/simplification.md).
/// With a threshold, `deviation` bounds the distance of every fused patch of the
/// level-J surface to the plane of its corners (before the vertex placement, which
/// moves those corners by at most a tenth of their region's radius).
/// `Rugosity_measure::area_error` ranks instead by what a fusion adds to the
/// area-integrated distance (the fused patch's L1 plane error minus its 4
/// children's): the greedy choice for the *mean* distance, which it lowers at the
/// same budget, for a higher maximum (doc/simplification.md).
///
/// **Balance.** Active facets sharing an edge (or part of one) are at most one
/// level apart. Fusion keeps it: a parent is fused only if no neighbor is more
/// than one level finer along its edges — the same result as fusing and then
/// refining what violates the rule, since the violation depends only on finer
/// levels. `balance_active_facets()` enforces the rule on any set by refinement.
///
/// **Crack-free surface.** With balance, an edge of an active facet has at most
/// one extra vertex, the midpoint created by the finer neighbor. Each active
/// facet is triangulated with the midpoints of its split edges (red-green):
/// 0 → 1 triangle, 1 → 2 (midpoint to the opposite corner), 2 → 3 (corner
/// triangle + quad cut along its better diagonal), 3 → 4 (the 4 children). The
/// result is a conforming triangulation of the sphere mapped to 3-D: closed,
/// 2-manifold, genus 0, oriented as the hierarchy (outward), every vertex used.
///
/// **Vertex positions** (`Vertex_placement`). Every vertex starts where the
/// level-J surface puts it (DESIGN §5: the mean of λ_J over the facets around v),
/// whatever the level of its facets, so neighboring facets of different levels
/// share their vertices exactly. With `finest_level` it stays there: the output
/// is a sub-triangulation of the full-resolution surface, whose coarse triangles
/// are chords, inside convex parts. `offset` moves v along its
/// normal n (the area-weighted normal of the level-J triangles inside the active
/// facets around v) by half the least-squares offset to those triangles' planes,
/// capped at a tenth of the region's radius: coarse triangles straddle the
/// full-resolution surface instead of cutting under it (lower distances on curved
/// shapes, a higher mean on a box's rounded edges: doc/simplification.md). A vertex whose region is planar does not move, so
/// fused flat areas stay as flat as the full-resolution surface; nor does a
/// vertex of level-J facets only (nothing fused: the level-J surface itself).
/// `least_squares` (the default) moves every vertex of a fused facet along the same
/// normal, by offsets found all at once: those minimising Σ_p w_p (n_p·(S(p) − p))²
/// over the level-J vertices p (normal n_p, area w_p), S(p) the point of the
/// adaptive surface at p's place in the hierarchy's parametrisation (p's direction
/// in the triangle of directions that contains it). A linear least-squares problem
/// (conjugate gradients on the normal equations, offsets capped as for `offset`):
/// its triangles straddle the full-resolution surface as well as a fixed vertex
/// count allows (a lower mean distance than `offset`'s in most cases,
/// doc/simplification.md).
/// `coarsest_active_level` puts v at the level-L surface position, L the coarsest
/// level of an active facet with v as a corner (the wavelet approximation of
/// level L); it shrinks curved parts (a larger Hausdorff distance than
/// `finest_level`'s), kept for comparison.
///
/// **Policies.** The rugosity measure and the vertex placement are policies, passed
/// as named parameters the way `edge_collapse` takes its cost and placement:
/// `rugosity_measure(Deviation_rugosity())`, `vertex_placement(Offset_placement(0.4))`.
/// The built-in ones are in `Policies/Selective_fusion/`; the enums
/// `Rugosity_measure` and `Vertex_placement` name them at run time (their name
/// tables are the tool's `--measure` and `--placement`) and are accepted wherever a
/// policy is. A model of the concept `RugosityMeasure` provides
/// \code
///   // rugosity of every parent of levels coarsest..J−1 (result[j], size J; coarsest < J)
///   template <class K> std::vector<std::vector<double>>
///   operator()(const Multiresolution_model<K>&, const Icosahedral_hierarchy&, int coarsest) const;
/// \endcode
/// and a model of `AdaptiveVertexPlacement`
/// \code
///   // a position for every hierarchy vertex of level J that the surface uses
///   template <class K> std::vector<std::array<double, 3>>
///   operator()(const Adaptive_surface_input<K>&) const;
/// \endcode
///
/// | family     | policy (Policies/Selective_fusion/) | run-time name  | default of            |
/// |------------|-------------------------------------|----------------|-----------------------|
/// | rugosity   | `Relative_rugosity`                 | `relative`     | `threshold`           |
/// | rugosity   | `Absolute_rugosity`                 | `absolute`     |                       |
/// | rugosity   | `Magnitude_rugosity`                | `magnitude`    |                       |
/// | rugosity   | `Deviation_rugosity`                | `deviation`    | `target_faces`        |
/// | rugosity   | `Area_error_rugosity`               | `area-error`   |                       |
/// | placement  | `Least_squares_placement`           | `least-squares`| `adaptive_surface`    |
/// | placement  | `Offset_placement`                  | `offset`       |                       |
/// | placement  | `Finest_level_placement`            | `finest`       |                       |
/// | placement  | `Coarsest_active_level_placement`   | `coarsest`     |                       |
///
/// The machinery (active set, balance, triangulation, the offsets' solver) is in
/// `internal/Selective_fusion/`. This header needs only BGL-level CGAL (Euler
/// operations): no PMP, no AABB tree.
///
/// **Colors.** With `vertex_color_map(m)`, `adaptive_surface` and `adaptive_dome`
/// also give every vertex they add the model's "color" channel (a vertex property
/// map of `CGAL::IO::Color`, which CGAL's OFF and PLY writers pick up, or of
/// `std::array<double, 3>`): a surface vertex the level-J surface's color there
/// (the mean of its facets' colors, as the level meshes do), a dome node its
/// facet's color at the facet's level. A model without that channel leaves the map
/// as it is.
#ifndef CGAL_SPHERICAL_WAVELET_SELECTIVE_FUSION_H
#define CGAL_SPHERICAL_WAVELET_SELECTIVE_FUSION_H

#include <CGAL/Spherical_wavelet/Adaptive_facets.h>
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Absolute_rugosity.h>
#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Adaptive_surface_input.h>
#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Area_error_rugosity.h>
#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Coarsest_active_level_placement.h>
#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Deviation_rugosity.h>
#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Finest_level_placement.h>
#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Least_squares_placement.h>
#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Magnitude_rugosity.h>
#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Offset_placement.h>
#include <CGAL/Spherical_wavelet/Policies/Selective_fusion/Relative_rugosity.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/Active_state.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/dome_cells.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/fuse.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/rugosity.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/triangulate.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/vertex_placement.h>
#include <CGAL/Spherical_wavelet/internal/color.h>
#include <CGAL/Spherical_wavelet/internal/memory.h>
#include <CGAL/Spherical_wavelet/name_tables.h>
#include <CGAL/Spherical_wavelet/parameters.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletFusion
 *  @{ */

/// The built-in rugosity measures by run-time name (see the file comment): each value
/// stands for the policy of its name, e.g. `relative` for `Relative_rugosity`.
enum class Rugosity_measure {
  relative, ///< Σ|n·γ_l| / (4 s): normal details over the parent's size (default)
  absolute, ///< Σ|n·γ_l| / (4 D): normal details over the object's size D (the model's
            ///< bounding-box diagonal, or that of λ_J when the model has no bounding box)
  magnitude, ///< Σ|γ_l| / (4 s): whole details over the parent's size (for comparison)
  deviation, ///< max distance of the level-J surface's vertices inside the parent to the plane of the
             ///< parent's triangle, over D: the geometric error of fusing it (needs every level to J,
             ///< so `rugosity_levels` only; the default ranking of `target_faces`)
  area_error ///< increase of the area-integrated distance of the level-J surface to the active
             ///< triangles' planes when the parent replaces its 4 children, over D³ (needs every
             ///< level to J, as `deviation`): the greedy choice for the mean distance
};

/// The built-in vertex placements by run-time name (see the file comment): each value
/// stands for the policy of its name, e.g. `least_squares` for `Least_squares_placement`.
enum class Vertex_placement {
  finest_level,          ///< the level-J surface position
  coarsest_active_level, ///< the level-L surface position, L = coarsest active facet with v as corner
  offset,                ///< the level-J position moved along the normal, half-way to the least-squares
                         ///< fit of the level-J triangles' planes in the facets around v
  least_squares          ///< the level-J positions moved along their normals by the offsets that
                         ///< minimise the squared distance, along the normals of the level-J surface,
                         ///< from its vertices to the adaptive surface, all vertices at once (default)
};

/// Run-time names of the rugosity measures (the tool's `--measure`; name_tables.h).
inline const Name_table<Rugosity_measure>& rugosity_measure_names() {
  static const Name_table<Rugosity_measure> t{{"relative", Rugosity_measure::relative},
                                              {"absolute", Rugosity_measure::absolute},
                                              {"magnitude", Rugosity_measure::magnitude},
                                              {"deviation", Rugosity_measure::deviation},
                                              {"area-error", Rugosity_measure::area_error}};
  return t;
}

/// Run-time names of the vertex placements (the tool's `--placement`; name_tables.h).
inline const Name_table<Vertex_placement>& vertex_placement_names() {
  static const Name_table<Vertex_placement> t{{"least-squares", Vertex_placement::least_squares},
                                              {"offset", Vertex_placement::offset},
                                              {"finest", Vertex_placement::finest_level},
                                              {"coarsest", Vertex_placement::coarsest_active_level}};
  return t;
}

namespace internal {
namespace fusion {

/// `f(policy)` with the policy `m` names, or `f(m)` when `m` is a policy already:
/// the one place where a run-time choice becomes a type.
template <class Measure, class F>
decltype(auto) with_rugosity_measure(const Measure& m, F&& f) {
  if constexpr (std::is_same<Measure, Rugosity_measure>::value) {
    switch (m) {
    case Rugosity_measure::absolute: return f(Absolute_rugosity());
    case Rugosity_measure::magnitude: return f(Magnitude_rugosity());
    case Rugosity_measure::deviation: return f(Deviation_rugosity());
    case Rugosity_measure::area_error: return f(Area_error_rugosity());
    case Rugosity_measure::relative: break;
    }
    return f(Relative_rugosity());
  } else {
    return f(m);
  }
}

/// As `with_rugosity_measure`, for vertex placements.
template <class Placement, class F>
decltype(auto) with_vertex_placement(const Placement& p, F&& f) {
  if constexpr (std::is_same<Placement, Vertex_placement>::value) {
    switch (p) {
    case Vertex_placement::finest_level: return f(Finest_level_placement());
    case Vertex_placement::coarsest_active_level: return f(Coarsest_active_level_placement());
    case Vertex_placement::offset: return f(Offset_placement());
    case Vertex_placement::least_squares: break;
    }
    return f(Least_squares_placement());
  } else {
    return f(p);
  }
}

} // namespace fusion
} // namespace internal


/// \brief Rugosity of every parent facet of level j from λ_j and λ_j+1 (see the
/// file comment for the definition).
/// \param h        a hierarchy with `h.max_level() ≥ level + 1`
/// \param level    j, the parents' level
/// \param parents  λ_j (F_j points with `operator[]` for x, y, z)
/// \param children λ_j+1 (F_j+1 points)
/// \param measure  which rugosity
/// \param diagonal the object's size D for `Rugosity_measure::absolute` (ignored otherwise)
/// \returns F_j values, ≥ 0; +∞ for a parent whose size is 0 but whose children differ
/// \throws Invalid_input on sizes that do not match the levels
template <class PointRange>
std::vector<double> rugosity(const Icosahedral_hierarchy& h, int level, const PointRange& parents,
                             const PointRange& children, Rugosity_measure measure = Rugosity_measure::relative,
                             double diagonal = 1.0) {
  using namespace internal::fusion;
  if (level < 0 || level + 1 > h.max_level())
    throw Invalid_input("rugosity: level " + std::to_string(level) + " needs a hierarchy to level " +
                        std::to_string(level + 1) + " (it has " + std::to_string(h.max_level()) + ")");
  if (std::size_t(parents.size()) != number_of_facets(level) ||
      std::size_t(children.size()) != number_of_facets(level + 1))
    throw Invalid_input("rugosity: " + std::to_string(parents.size()) + " parents and " +
                        std::to_string(children.size()) + " children for level " + std::to_string(level));
  if (measure == Rugosity_measure::deviation || measure == Rugosity_measure::area_error)
    throw Invalid_input("rugosity: the deviation and area_error measures need the finest level (use rugosity_levels)");
  if (measure == Rugosity_measure::absolute && !(diagonal > 0 && std::isfinite(diagonal)))
    throw Invalid_input("rugosity: the object's size must be positive and finite");
  return detail_rugosity(h, level, parents, children,
                         {measure != Rugosity_measure::magnitude, measure == Rugosity_measure::absolute}, diagonal);
}

/// \brief Rugosity of every parent of every level `coarsest`..J−1 of a model
/// (`result[j]`, empty below `coarsest`).
/// \param model    the model (its geometry channel)
/// \param h        a hierarchy with `h.max_level() ≥` the model's finest level
/// \param measure  a `RugosityMeasure` policy, or a `Rugosity_measure` naming one
/// \param coarsest first parent level (default: the model's coarsest level)
template <class K, class Measure = Relative_rugosity>
std::vector<std::vector<double>> rugosity_levels(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                                                 const Measure& measure = Measure(), int coarsest = -1) {
  const int J = model.finest_level();
  if (h.max_level() < J)
    throw Invalid_input("rugosity_levels: the hierarchy (level " + std::to_string(h.max_level()) +
                        ") is coarser than the model (level " + std::to_string(J) + ")");
  const int c = std::max(coarsest < 0 ? model.coarsest_level() : coarsest, model.coarsest_level());
  if (c >= J) return std::vector<std::vector<double>>(std::size_t(std::max(J, 0)));
  return internal::fusion::with_rugosity_measure(measure, [&](const auto& m) {
    std::vector<std::vector<double>> r = m(model, h, c);
    r.resize(std::size_t(J)); // a measure of the caller's may leave out the levels below c
    return r;
  });
}

/// \brief Selective fusion from given rugosities (any measure: `rugosity_levels`,
/// or the caller's own).
///
/// \param h          the hierarchy (to level ≥ J)
/// \param J          the finest level, where fusion starts (all level-J facets active)
/// \param rugosities `rugosities[j][k]` for parent k of level j, for every level
///                   J − steps ≤ j < J (size J; the lower entries may be empty)
/// \param np         a sequence of named parameters among the ones listed below;
///                   `threshold` or `target_faces` (or both) must be given
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{threshold}
///     \cgalParamDescription{T: fuse the parents with rugosity < T}
///     \cgalParamType{`double`}
///     \cgalParamDefault{none (+∞ with `target_faces`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{target_faces}
///     \cgalParamDescription{N: fuse the smoothest candidates first until the crack-free surface
///       has ≤ N triangles (with `threshold` too: also stop at rugosity ≥ T)}
///     \cgalParamType{an integer type}
///     \cgalParamDefault{none: fusion by threshold alone}
///   \cgalParamNEnd
///   \cgalParamNBegin{fusion_steps}
///     \cgalParamDescription{K: the coarsest fused level is J − K, clamped to the levels with rugosities}
///     \cgalParamType{`int`}
///     \cgalParamDefault{J, i.e. down to level 0}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// Without `target_faces`, step s = 1..K fuses at level J − s every parent whose
/// 4 children are active, whose rugosity is below T and whose fusion keeps the
/// balance (paper §6.2: "one step", "two steps"). With it, a priority queue holds
/// the parents whose children are active, smoothest first; a candidate that would
/// break the balance waits until the finer neighbor that blocks it is fused.
/// \returns the active set, balanced, with its surface's triangle count
/// \throws Invalid_input if neither threshold nor target is given, or on bad values
template <class NamedParameters = parameters::Default_named_parameters>
Adaptive_facets selective_fusion(const Icosahedral_hierarchy& h, int J,
                                 const std::vector<std::vector<double>>& rugosities,
                                 const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using namespace internal::fusion;
  using Not_found = CGAL::internal_np::Param_not_found;
  constexpr bool has_threshold =
      !std::is_same<std::decay_t<decltype(get_parameter(np, internal_np::threshold))>, Not_found>::value;
  constexpr bool has_target =
      !std::is_same<std::decay_t<decltype(get_parameter(np, internal_np::target_faces))>, Not_found>::value;
  if (!has_threshold && !has_target)
    throw Invalid_input("selective_fusion: give a threshold or a target number of faces");
  const double T = choose_parameter(get_parameter(np, internal_np::threshold), std::numeric_limits<double>::infinity());
  const double target_d = double(choose_parameter(get_parameter(np, internal_np::target_faces), 0));
  const int steps = int(choose_parameter(get_parameter(np, internal_np::fusion_steps), J));
  if (J < 0 || J > h.max_level())
    throw Invalid_input("selective_fusion: level " + std::to_string(J) + " not in the hierarchy's 0.." +
                        std::to_string(h.max_level()));
  if (std::isnan(T) || T < 0) throw Invalid_input("selective_fusion: the threshold must be >= 0");
  if (has_target && !(target_d >= 0)) throw Invalid_input("selective_fusion: the target face count must be >= 0");
  if (steps < 0) throw Invalid_input("selective_fusion: the number of fusion steps must be >= 0");
  // the coarsest level: J − steps, and no lower than the levels with rugosities
  int lowest = std::max(0, J - steps);
  while (lowest < J && (std::size_t(lowest) >= rugosities.size() ||
                        rugosities[lowest].size() != number_of_facets(lowest)))
    ++lowest;
  for (int j = lowest; j < J; ++j)
    if (rugosities[j].size() != number_of_facets(j))
      throw Invalid_input("selective_fusion: rugosities of level " + std::to_string(j) + " missing");

  Active_state st(h, J);
  bool reached = true;
  if (!has_target)
    fuse_below_threshold(st, rugosities, lowest, T);
  else
    reached = fuse_to_target(st, rugosities, lowest, T, std::size_t(target_d));
  balance(st); // a no-op here (fusion kept the balance); the rule is enforced in one place
  Adaptive_facets a = st.to_facets();
  a.target_reached = reached;
  return a;
}

/// \brief Selective fusion of a model; parameters as in the overload above, and
/// `rugosity_measure(M)`: a `RugosityMeasure` policy (or a `Rugosity_measure`
/// naming one) ranking the parents.
///
/// \param model the model (its level J is where fusion starts)
/// \param h     a hierarchy with `h.max_level() ≥ J`
/// \param np    a sequence of named parameters among the ones listed below;
///              `threshold` or `target_faces` (or both) must be given
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{threshold}
///     \cgalParamDescription{T: fuse the parents with rugosity < T}
///     \cgalParamType{`double`}
///     \cgalParamDefault{none (+∞ with `target_faces`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{target_faces}
///     \cgalParamDescription{N: fuse the smoothest candidates first until the crack-free surface
///       has ≤ N triangles}
///     \cgalParamType{an integer type}
///     \cgalParamDefault{none: fusion by threshold alone}
///   \cgalParamNEnd
///   \cgalParamNBegin{fusion_steps}
///     \cgalParamDescription{K: the coarsest fused level is J − K}
///     \cgalParamType{`int`}
///     \cgalParamDefault{J, i.e. down to level 0}
///   \cgalParamNEnd
///   \cgalParamNBegin{rugosity_measure}
///     \cgalParamDescription{what ranks the parents}
///     \cgalParamType{a model of `RugosityMeasure`, or a `Rugosity_measure` naming one}
///     \cgalParamDefault{`Relative_rugosity` for a threshold alone, `Deviation_rugosity` with `target_faces`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// The default rugosity is `Relative_rugosity` for a threshold alone (the
/// paper's scale-free flatness test), and `Deviation_rugosity` with
/// `target_faces` (then "smoothest" is the largest distance of the level-J patch
/// to the parent's plane over the object's size: the geometric error of the
/// fusion, which spends the face budget where it matters: in most cases a lower
/// Hausdorff distance than the one-level `absolute` measure at the same face
/// count, doc/simplification.md); a threshold given with `target_faces` bounds
/// that deviation.
template <class K, class NamedParameters = parameters::Default_named_parameters>
Adaptive_facets selective_fusion(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                                 const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  constexpr bool has_target = !std::is_same<std::decay_t<decltype(get_parameter(np, internal_np::target_faces))>,
                                            CGAL::internal_np::Param_not_found>::value;
  const int J = model.finest_level();
  // rugosities of every level, the active set and the triangulation that
  // follows: about 260 bytes a level-J facet at the peak of `simplify`
  // (benchmark/README.md, "Scale")
  internal::check_memory(260 * std::uint64_t(number_of_facets(J)), 0,
                         "selective fusion from level " + std::to_string(J));
  const int steps = int(choose_parameter(get_parameter(np, internal_np::fusion_steps), J));
  const int coarsest = std::max(0, J - std::max(steps, 0));
  const auto measure = get_parameter(np, internal_np::rugosity_measure);
  if constexpr (std::is_same<std::decay_t<decltype(measure)>, CGAL::internal_np::Param_not_found>::value)
    return selective_fusion(h, J,
                            has_target ? rugosity_levels(model, h, Deviation_rugosity(), coarsest)
                                       : rugosity_levels(model, h, Relative_rugosity(), coarsest),
                            np);
  else
    return selective_fusion(h, J, rugosity_levels(model, h, measure, coarsest), np);
}

/// \brief Refines `facets` (splitting active facets) until active facets that share
/// (part of) an edge are at most one level apart. Idempotent.
/// \throws Invalid_input unless `facets` is a partition of the sphere
inline void balance_active_facets(const Icosahedral_hierarchy& h, Adaptive_facets& facets) {
  internal::fusion::Active_state st(h, facets);
  internal::fusion::balance(st);
  const bool reached = facets.target_reached;
  facets = st.to_facets();
  facets.target_reached = reached;
}

/// \brief True when active facets sharing (part of) an edge are at most one level apart.
/// \throws Invalid_input unless `facets` is a partition of the sphere
inline bool is_balanced(const Icosahedral_hierarchy& h, const Adaptive_facets& facets) {
  internal::fusion::Active_state st(h, facets);
  for (const Active_facet& f : facets.facets)
    if (st.violates_balance(f.level, f.index)) return false;
  return true;
}

/// \brief Vertex positions of the adaptive surface, for every hierarchy vertex
/// used by it (`result[v]`, size V_J; an unused entry is what the placement gives
/// it: the level-J position, or NaN for `Coarsest_active_level_placement`).
/// \param model     the model
/// \param h         a hierarchy with `h.max_level() ≥` the model's finest level
/// \param facets    an active set of the model's finest level
/// \param placement an `AdaptiveVertexPlacement` policy, or a `Vertex_placement`
///                  naming one (see the file comment)
template <class K, class Placement = Least_squares_placement>
std::vector<std::array<double, 3>> adaptive_surface_vertices(const Multiresolution_model<K>& model,
                                                             const Icosahedral_hierarchy& h,
                                                             const Adaptive_facets& facets,
                                                             const Placement& placement = Placement()) {
  internal::fusion::check_adaptive_inputs(model, h, facets);
  const Adaptive_surface_input<K> in(model, h, facets);
  return internal::fusion::with_vertex_placement(placement, [&](const auto& p) { return p(in); });
}

/// \brief The closed, crack-free triangle surface of an active set (see the file
/// comment): appended to `g` (should be empty), outward, every vertex used.
/// \param model     the model
/// \param h         a hierarchy with `h.max_level() ≥` the model's finest level
/// \param facets    a balanced active set of the model's finest level (call
///                  `balance_active_facets` first on a set of your own)
/// \param g         output, any `MutableFaceGraph` with a point property
/// \param np        an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_placement}
///     \cgalParamDescription{where the vertices go (see the file comment)}
///     \cgalParamType{a model of `AdaptiveVertexPlacement`, or a `Vertex_placement` naming one}
///     \cgalParamDefault{`Least_squares_placement`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_ids}
///     \cgalParamDescription{receives the hierarchy vertex of each vertex added to `g`, in the
///       order they were added (e.g. to attach per-vertex attributes)}
///     \cgalParamType{`std::vector<std::uint32_t>*`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_color_map}
///     \cgalParamDescription{CGAL's: receives the vertices' colors (see the file comment)}
///     \cgalParamType{a model of `WritablePropertyMap` from `g`'s vertex descriptor to `CGAL::IO::Color` or `std::array<double, 3>`}
///     \cgalParamDefault{no colors}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the number of triangles written
/// \throws Invalid_input if `facets` is not a balanced partition of the sphere
template <class K, class FaceGraph, class NamedParameters = parameters::Default_named_parameters>
std::size_t adaptive_surface(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                             const Adaptive_facets& facets, FaceGraph& g,
                             const NamedParameters& np = parameters::default_values()) {
  using namespace internal::fusion;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  std::vector<std::uint32_t> ids;
  std::vector<std::uint32_t>* vertex_ids = choose_parameter(get_parameter(np, internal_np::vertex_ids), &ids);
  if (!vertex_ids) vertex_ids = &ids; // vertex_ids(nullptr): not wanted
  check_adaptive_inputs(model, h, facets);
  const Adaptive_surface_input<K> in(model, h, facets);
  for (const Active_facet& f : facets.facets)
    if (in.state().violates_balance(f.level, f.index))
      throw Invalid_input("adaptive surface: active facet (" + std::to_string(f.level) + ", " +
                          std::to_string(f.index) + ") meets a facet two levels finer (balance it first)");
  // the quad diagonals are chosen on the level-J surface, so that every placement
  // shares one triangulation
  const auto& tris = in.triangles();
  const auto pos = with_vertex_placement(
      choose_parameter(get_parameter(np, internal_np::vertex_placement), Least_squares_placement()),
      [&](const auto& p) { return p(in); });
  // compact numbering in order of first use: every output vertex is used
  std::unordered_map<std::uint32_t, std::size_t> id;
  id.reserve(tris.size());
  std::vector<std::array<double, 3>> pts;
  std::vector<std::vector<std::size_t>> polys;
  polys.reserve(tris.size());
  vertex_ids->clear();
  for (const auto& t : tris) {
    std::vector<std::size_t> p(3);
    for (int i = 0; i < 3; ++i) {
      auto it = id.find(t[i]);
      if (it == id.end()) {
        it = id.emplace(t[i], pts.size()).first;
        pts.push_back(pos[t[i]]);
        vertex_ids->push_back(t[i]);
      }
      p[i] = it->second;
    }
    polys.push_back(std::move(p));
  }
  const auto added = internal::add_polygons(g, pts, polys);
  const auto colors = get_parameter(np, CGAL::internal_np::vertex_color_map);
  if constexpr (!std::is_same<std::decay_t<decltype(colors)>, CGAL::internal_np::Param_not_found>::value) {
    using Value = typename boost::property_traits<std::decay_t<decltype(colors)>>::value_type;
    if (model.channels.count("color")) {
      const int J = model.finest_level();
      const auto vcol = surface_vertices_from_facet_values(h, J, model.level_channel("color", J));
      for (std::size_t i = 0; i < added.size(); ++i) put(colors, added[i], internal::color_value<Value>(vcol[(*vertex_ids)[i]]));
    }
  }
  return tris.size();
}

/// \brief The adaptive dome (wireframe, paper Fig. 13c/d): one node per active
/// facet at λ_j,k (vertex i of `g` is `facets.facets[i]`), one polygon per vertex of
/// the conforming subdivision (corners and split-edge midpoints) joining the active
/// facets around it counter-clockwise. The dual of the crack-free surface's
/// polygons: closed, outward.
/// \param model  the model
/// \param h      a hierarchy with `h.max_level() ≥` the model's finest level
/// \param facets a balanced active set of the model's finest level
/// \param g      output, any `MutableFaceGraph` with a point property (should be empty)
/// \param np     an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_color_map}
///     \cgalParamDescription{CGAL's: receives the nodes' colors (see the file comment)}
///     \cgalParamType{a model of `WritablePropertyMap` from `g`'s vertex descriptor to `CGAL::IO::Color` or `std::array<double, 3>`}
///     \cgalParamDefault{no colors}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws Invalid_input if `facets` is not a balanced partition of the sphere
template <class K, class FaceGraph, class NamedParameters = parameters::Default_named_parameters>
void adaptive_dome(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                   const Adaptive_facets& facets, FaceGraph& g,
                   const NamedParameters& np = parameters::default_values()) {
  using namespace internal::fusion;
  const int J = model.finest_level();
  if (facets.finest_level != J)
    throw Invalid_input("adaptive dome: the active set starts at level " + std::to_string(facets.finest_level) +
                        ", the model's finest level is " + std::to_string(J));
  Active_state st(h, facets);
  // nodes: λ_j,k of each active facet, level by level (facets are sorted by level)
  std::vector<std::array<double, 3>> pts(facets.facets.size());
  for (std::size_t i = 0; i < facets.facets.size();) {
    const int j = facets.facets[i].level;
    const auto lam = model.level_points(j);
    for (; i < facets.facets.size() && facets.facets[i].level == j; ++i)
      pts[i] = xyz(lam[facets.facets[i].index]);
  }
  const std::vector<std::vector<std::size_t>> cells = dome_cells(st, facets);
  const auto added = internal::add_polygons(g, pts, cells);
  const auto colors = parameters::get_parameter(np, CGAL::internal_np::vertex_color_map);
  if constexpr (!std::is_same<std::decay_t<decltype(colors)>, CGAL::internal_np::Param_not_found>::value) {
    using Value = typename boost::property_traits<std::decay_t<decltype(colors)>>::value_type;
    if (model.channels.count("color")) {
      std::vector<Channel_value> col;
      int level = -1;
      for (std::size_t i = 0; i < facets.facets.size(); ++i) { // sorted by level: one synthesis per level
        const Active_facet& f = facets.facets[i];
        if (f.level != level) col = model.level_channel("color", level = f.level);
        put(colors, added[i], internal::color_value<Value>(col[f.index]));
      }
    }
  }
}

/// \brief One call: hierarchy, selective fusion of `model` with `np` (as
/// `selective_fusion`), and its crack-free surface into `g` (`vertex_placement`,
/// `vertex_ids` and `vertex_color_map` as in `adaptive_surface`).
/// \param model the model (its level J is where fusion starts)
/// \param g     output, any `MutableFaceGraph` with a point property (should be empty)
/// \param np    the named parameters of `selective_fusion()` (model overload) and of
///              `adaptive_surface()`
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{threshold}
///     \cgalParamDescription{as in `selective_fusion()`}
///     \cgalParamType{`double`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{target_faces}
///     \cgalParamDescription{as in `selective_fusion()`}
///     \cgalParamType{an integer type}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{fusion_steps}
///     \cgalParamDescription{as in `selective_fusion()`}
///     \cgalParamType{`int`}
///     \cgalParamDefault{J}
///   \cgalParamNEnd
///   \cgalParamNBegin{rugosity_measure}
///     \cgalParamDescription{as in `selective_fusion()`}
///     \cgalParamType{a model of `RugosityMeasure`, or a `Rugosity_measure`}
///     \cgalParamDefault{`Relative_rugosity`, or `Deviation_rugosity` with `target_faces`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_placement}
///     \cgalParamDescription{as in `adaptive_surface()`}
///     \cgalParamType{a model of `AdaptiveVertexPlacement`, or a `Vertex_placement`}
///     \cgalParamDefault{`Least_squares_placement`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_ids}
///     \cgalParamDescription{as in `adaptive_surface()`}
///     \cgalParamType{`std::vector<std::uint32_t>*`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_color_map}
///     \cgalParamDescription{as in `adaptive_surface()`}
///     \cgalParamType{a model of `WritablePropertyMap`}
///     \cgalParamDefault{no colors}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the active set
template <class K, class FaceGraph, class NamedParameters = parameters::Default_named_parameters>
Adaptive_facets simplify_model(const Multiresolution_model<K>& model, FaceGraph& g,
                               const NamedParameters& np = parameters::default_values()) {
  const Icosahedral_hierarchy h(model.finest_level());
  Adaptive_facets a = selective_fusion(model, h, np);
  adaptive_surface(model, h, a, g, np);
  return a;
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
