// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file fusion_edge_collapse.h
/// \ingroup PkgSphericalWaveletFusion
/// \brief Beyond the paper: selective fusion (§6.2, selective_fusion.h) as a fast
/// first stage, then CGAL's Lindstrom–Turk edge collapse for the last factor of the
/// face budget.
///
/// \code
///   namespace SWP = CGAL::Spherical_wavelet::parameters;
///   Icosahedral_hierarchy h(model.finest_level());
///   Surface_mesh<Point_3> mesh;
///   Fusion_collapse_result r = fusion_edge_collapse(model, h, 2000, mesh);
///   // r.fused_faces: the fused surface the collapse started from (≤ 16 × 2000)
/// \endcode
///
/// **Why.** Fusion replaces 4 children by their parent, so its triangles are the
/// hierarchy's: nearly equilateral, of one size per level, and graded 2:1. At a
/// face count where edge collapse stretches its triangles along the direction of
/// least curvature (or along a sharp edge), isotropic triangles cannot match its
/// mean error, least of all on a box (benchmark/README.md §Simplification).
/// Edge collapse is the slow part of the job, though: its cost
/// is about one priority-queue update per removed edge, from the full resolution.
/// Here fusion removes most of the faces first, where it costs nothing in error
/// (it only fuses where the surface is flattest, the deviation ranking), down to
/// M = min(k N, (N + F)/2) triangles (k = `prefusion_factor`, 16 by default; F the
/// level-J facet count), and edge collapse does the rest, M → N, with CGAL's
/// `LindstromTurk_cost` and `LindstromTurk_placement`.
///
/// **Measured** in `bench_simplify` (benchmark/README.md §Simplification): error
/// close to edge collapse's from the full resolution, in less time. The prefusion
/// factor k trades the two (the benchmark sweeps k = 2, 4, 8, 16). It is 16 because
/// with a smaller k, on sharp features at a small budget (the level-5 box at F/64,
/// test `FusionEdgeCollapse.SharpEdgesNeedTheDefaultFactor`), fusion has already
/// rounded the edges before edge collapse starts.
///
/// **Output.** A closed, 2-manifold, genus-0 triangle surface, outward, with at
/// most N faces when N ≤ F: N or N − 1 (a closed triangle mesh has an even count)
/// when the collapse runs and is not blocked, fewer when fusion alone went below N
/// (possible with k = 1); the level-J surface (F faces) when N ≥ F. Edge collapse keeps the topology (CGAL checks the
/// link condition) but is free to move vertices; by default the collapse goes
/// through `Bounded_normal_change_filter`, which refuses a collapse that flips a
/// triangle of the star: on the box, plain edge collapse self-intersects at F/16
/// and F/64 and this does not (`bounded_normal_change(false)` for CGAL's plain
/// behaviour). Unlike `adaptive_surface`, the result is not a set of hierarchy
/// facets any more (no per-facet attributes, no dome).
#ifndef CGAL_SPHERICAL_WAVELET_FUSION_EDGE_COLLAPSE_H
#define CGAL_SPHERICAL_WAVELET_FUSION_EDGE_COLLAPSE_H

#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/parameters.h>
#include <CGAL/Spherical_wavelet/selective_fusion.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/version.h>
#if CGAL_VERSION_NR >= 1050601000 // 5.6 deprecates Count_stop_predicate for this one (same rule)
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_count_stop_predicate.h>
#else
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#endif
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletFusion
 *  @{ */

/// What `fusion_edge_collapse` did.
struct Fusion_collapse_result {
  Adaptive_facets fused;           ///< the active set of the fusion stage
  std::size_t fused_faces = 0;     ///< triangles of its crack-free surface, where the collapse started
  std::size_t collapsed_edges = 0; ///< edges removed by the collapse (3 per collapse, which removes 2 faces)
  std::size_t faces = 0;           ///< triangles of the output
  bool target_reached = true;      ///< false if the output has more than the target
};

namespace internal {
template <class Mesh>
void collect_garbage_if_any(Mesh&) {}
template <class P>
void collect_garbage_if_any(CGAL::Surface_mesh<P>& m) { m.collect_garbage(); }
} // namespace internal

/// \brief Simplifies a model to at most `target_faces` triangles: selective fusion
/// to M = min(k N, (N + F)/2) triangles, then Lindstrom–Turk edge collapse to N
/// (see the file comment).
///
/// \tparam TriangleMesh a model of CGAL's `EdgeCollapsableSurfaceMesh` whose point
///         type is a CGAL kernel's `Point_3` (e.g. `Surface_mesh<Point_3>`)
/// \param model        the model (its level J is the full resolution)
/// \param h            a hierarchy with `h.max_level() ≥ J`
/// \param target_faces N ≥ 4 (a closed triangle surface has at least 4)
/// \param out          output; must be empty
/// \param np           an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{prefusion_factor}
///     \cgalParamDescription{k ≥ 1: fusion stops at min(k N, (N + F)/2) triangles, F the
///       level-J facets (at F when N ≥ F); 1 is fusion alone, followed by a collapse only if
///       fusion missed N}
///     \cgalParamType{`double`}
///     \cgalParamDefault{16}
///   \cgalParamNEnd
///   \cgalParamNBegin{fusion_steps}
///     \cgalParamDescription{K ≥ 0, as in `selective_fusion()`: the coarsest fused level is J − K}
///     \cgalParamType{`int`}
///     \cgalParamDefault{J}
///   \cgalParamNEnd
///   \cgalParamNBegin{bounded_normal_change}
///     \cgalParamDescription{refuse the collapses that flip a triangle}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the fusion's active set and the counts of both stages
/// \throws Invalid_input if `out` is not empty, N < 4, k < 1 or not finite,
///         `fusion_steps` < 0, or the hierarchy is coarser than the model
template <class K, class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Fusion_collapse_result fusion_edge_collapse(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                                            std::size_t target_faces, TriangleMesh& out,
                                            const NamedParameters& np = parameters::default_values()) {
  namespace SMS = CGAL::Surface_mesh_simplification;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const double k = double(choose_parameter(get_parameter(np, internal_np::prefusion_factor), 16.0));
  const bool bounded = choose_parameter(get_parameter(np, internal_np::bounded_normal_change), true);
  const int J = model.finest_level();
  const int steps = int(choose_parameter(get_parameter(np, internal_np::fusion_steps), J));
  if (target_faces < 4)
    throw Invalid_input("fusion_edge_collapse: the target must be at least 4 triangles (a closed surface), got " +
                        std::to_string(target_faces));
  if (!(k >= 1) || !std::isfinite(k))
    throw Invalid_input("fusion_edge_collapse: the prefusion factor must be a finite number >= 1");
  if (steps < 0) throw Invalid_input("fusion_edge_collapse: the number of fusion steps must be >= 0");
  if (!CGAL::is_empty(out)) throw Invalid_input("fusion_edge_collapse: the output mesh must be empty");
  if (J > h.max_level())
    throw Invalid_input("fusion_edge_collapse: the model's level " + std::to_string(J) +
                        " exceeds the hierarchy's " + std::to_string(h.max_level()));

  Fusion_collapse_result r;
  const double F = double(number_of_facets(J)), N = double(target_faces);
  // Fusion's budget: k N, but never above (N + F)/2, so that the collapse always
  // starts from at most half-way between the full resolution and the target
  const double M = N >= F ? F : std::max(N, std::min(k * N, 0.5 * (N + F)));
  r.fused = selective_fusion(model, h, parameters::target_faces(std::size_t(M)).fusion_steps(steps));
  r.fused_faces = adaptive_surface(model, h, r.fused, out);

  if (r.fused_faces > target_faces) {
    // the stop predicate stops once the edge count is below its threshold; a
    // closed triangle mesh has E = 3F/2, so E < ⌊3N/2⌋ + 1 means F ≤ N
#if CGAL_VERSION_NR >= 1050601000
    SMS::Edge_count_stop_predicate<TriangleMesh> stop(3 * target_faces / 2 + 1);
#else
    SMS::Count_stop_predicate<TriangleMesh> stop(3 * target_faces / 2 + 1);
#endif
    const auto cost = SMS::LindstromTurk_cost<TriangleMesh>();
    const auto placement = SMS::LindstromTurk_placement<TriangleMesh>();
    if (bounded)
      r.collapsed_edges = std::size_t(SMS::edge_collapse(
          out, stop,
          CGAL::parameters::get_cost(cost).get_placement(placement).filter(SMS::Bounded_normal_change_filter<>())));
    else
      r.collapsed_edges =
          std::size_t(SMS::edge_collapse(out, stop, CGAL::parameters::get_cost(cost).get_placement(placement)));
    internal::collect_garbage_if_any(out);
  }
  r.faces = std::size_t(num_faces(out));
  r.target_reached = r.faces <= target_faces;
  return r;
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
