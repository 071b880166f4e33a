// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file selective_fusion.h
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
/// full-resolution surface instead of cutting under it (with F_J/16 faces, the
/// Hausdorff distance drops by 14–41 %, the mean distance by 40–64 % on curved
/// shapes; on the box's rounded edges the mean grows by 40 %; see
/// doc/simplification.md). A vertex whose region is planar does not move, so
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
/// This header needs only BGL-level CGAL (Euler operations): no PMP, no AABB tree.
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

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/internal/color.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/Spherical_wavelet/internal/memory.h>
#include <CGAL/Spherical_wavelet/name_tables.h>
#include <CGAL/Spherical_wavelet/parameters.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {

/// How the rugosity of a parent is measured from its details (see the file comment).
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

/// Where the vertices of the adaptive surface go (see the file comment).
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

/// One active facet: facet `index` of level `level`.
struct Active_facet {
  int level = 0;            ///< j
  std::uint32_t index = 0;  ///< k, hierarchical index in level j
  /// Ordered by (level, index).
  friend bool operator<(const Active_facet& a, const Active_facet& b) {
    return a.level != b.level ? a.level < b.level : a.index < b.index;
  }
  /// Same level and index.
  friend bool operator==(const Active_facet& a, const Active_facet& b) {
    return a.level == b.level && a.index == b.index;
  }
};

/// \brief An adaptive set of active facets: a partition of the sphere into facets
/// of levels ≤ J (every level-J facet lies in exactly one active facet).
struct Adaptive_facets {
  int finest_level = 0;              ///< J, the level fusion started from
  std::vector<Active_facet> facets;  ///< sorted by (level, index)
  std::size_t surface_faces = 0;     ///< triangles of the crack-free surface of this set
  bool target_reached = true;        ///< false if `target_faces` could not be reached

  /// Number of active facets of level j.
  std::size_t count(int level) const {
    return std::size_t(std::count_if(facets.begin(), facets.end(),
                                     [level](const Active_facet& f) { return f.level == level; }));
  }
};

namespace internal {
namespace fusion {

// the package's vector geometry, seen by the functions below that use this namespace
using internal::V3;
using internal::cross;
using internal::dot;
using internal::norm;
using internal::sub;

/// Distance to the plane through a, b, c (to a when the triangle is degenerate).
struct Corner_plane {
  V3 a, n{{0, 0, 0}};
  bool flat = false; // degenerate: no plane
  Corner_plane(const V3& a_, const V3& b, const V3& c) : a(a_) {
    n = cross(sub(b, a), sub(c, a));
    const double nn = norm(n);
    flat = !(nn > 0);
    if (!flat)
      for (int i = 0; i < 3; ++i) n[i] /= nn;
  }
  double distance(const V3& p) const { return flat ? norm(sub(p, a)) : std::abs(dot(n, sub(p, a))); }
};

/// State of a facet of some level in an adaptive set.
enum State : unsigned char {
  covered = 0, ///< an ancestor is active
  active = 1,  ///< a leaf of the set
  refined = 2  ///< some descendant is active
};

/// The adaptive set as one state byte per facet of every level 0..J
/// (≈ 1.33·F_J bytes): constant-time neighbor-level queries.
class Active_state {
public:
  Active_state(const Icosahedral_hierarchy& h, int J) : h_(h), J_(J), s_(std::size_t(J) + 1) {
    for (int j = 0; j <= J; ++j) s_[j].assign(number_of_facets(j), j == J ? active : refined);
  }

  /// From a list of facets; throws Invalid_input unless it is a partition.
  Active_state(const Icosahedral_hierarchy& h, const Adaptive_facets& a) : h_(h), J_(a.finest_level) {
    if (J_ < 0 || J_ > h.max_level())
      throw Invalid_input("adaptive facets: finest level " + std::to_string(J_) + " not in the hierarchy's 0.." +
                          std::to_string(h.max_level()));
    s_.resize(std::size_t(J_) + 1);
    for (int j = 0; j <= J_; ++j) s_[j].assign(number_of_facets(j), covered);
    for (const Active_facet& f : a.facets) {
      if (f.level < 0 || f.level > J_ || f.index >= number_of_facets(f.level))
        throw Invalid_input("adaptive facets: no facet " + std::to_string(f.index) + " at level " +
                            std::to_string(f.level));
      if (s_[f.level][f.index] != covered)
        throw Invalid_input("adaptive facets: facet (" + std::to_string(f.level) + ", " + std::to_string(f.index) +
                            ") overlaps another active facet");
      s_[f.level][f.index] = active;
      std::size_t k = f.index;
      for (int i = f.level - 1; i >= 0; --i) {
        k >>= 2;
        if (s_[i][k] == active)
          throw Invalid_input("adaptive facets: facet (" + std::to_string(f.level) + ", " +
                              std::to_string(f.index) + ") lies inside the active facet (" + std::to_string(i) +
                              ", " + std::to_string(k) + ")");
        if (s_[i][k] == refined) break; // the rest of the chain is marked already
        s_[i][k] = refined;
      }
    }
    // coverage: every level-0 facet and every child of a refined facet is used
    for (std::size_t k = 0; k < s_[0].size(); ++k)
      if (s_[0][k] == covered) throw hole(0, k);
    for (int j = 0; j < J_; ++j)
      for (std::size_t k = 0; k < s_[j].size(); ++k)
        if (s_[j][k] == refined)
          for (int l = 0; l < 4; ++l)
            if (s_[j + 1][4 * k + l] == covered) throw hole(j + 1, 4 * k + l);
  }

  int finest_level() const { return J_; }
  State state(int j, std::size_t k) const { return State(s_[j][k]); }
  const Icosahedral_hierarchy& hierarchy() const { return h_; }

  bool children_active(int j, std::size_t k) const {
    if (j >= J_) return false;
    const auto& c = s_[j + 1];
    return c[4 * k] == active && c[4 * k + 1] == active && c[4 * k + 2] == active && c[4 * k + 3] == active;
  }

  /// Is edge e of facet (j, k) split, i.e. is the facet across it refined?
  bool split(int j, std::size_t k, int e) const { return s_[j][h_.neighbors(j, k)[e]] == refined; }

  /// Triangles of active facet (j, k) in the crack-free surface.
  int triangles(int j, std::size_t k) const {
    return 1 + int(split(j, k, 0)) + int(split(j, k, 1)) + int(split(j, k, 2));
  }

  /// Does leaf (j, k) meet, along one of its edges, an active facet ≥ 2 levels finer?
  bool violates_balance(int j, std::size_t k) const {
    for (int e = 0; e < 3; ++e)
      if (too_fine_across(j, k, e)) return true;
    return false;
  }

  /// Would facet (j, k), made a leaf, meet an active facet ≥ 2 levels finer?
  /// (Same test as `violates_balance`: it reads only the neighbors' states.)
  bool can_fuse(int j, std::size_t k) const { return !violates_balance(j, k); }

  /// Makes the refined parent (j, k) with 4 active children a leaf.
  void fuse(int j, std::size_t k) {
    s_[j][k] = active;
    for (int l = 0; l < 4; ++l) s_[j + 1][4 * k + l] = covered;
  }

  /// Makes leaf (j, k), j < J, refined with its 4 children active.
  void split_leaf(int j, std::size_t k) {
    s_[j][k] = refined;
    for (int l = 0; l < 4; ++l) s_[j + 1][4 * k + l] = active;
  }

  /// Change of the surface's triangle count if the refined parent (j, k), whose
  /// children are active, were fused (counted locally: only the parent, its
  /// children and its same-level active neighbors change).
  long fusion_delta(int j, std::size_t k) {
    const auto& N = h_.neighbors(j, k);
    long before = 0, after = 0;
    for (int l = 0; l < 4; ++l) before += triangles(j + 1, 4 * k + l);
    for (int e = 0; e < 3; ++e)
      if (s_[j][N[e]] == active) before += triangles(j, N[e]);
    fuse(j, k);
    after += triangles(j, k);
    for (int e = 0; e < 3; ++e)
      if (s_[j][N[e]] == active) after += triangles(j, N[e]);
    // undo
    s_[j][k] = refined;
    for (int l = 0; l < 4; ++l) s_[j + 1][4 * k + l] = active;
    return after - before;
  }

  /// The active ancestor (level, index) of a covered facet (j, k).
  std::pair<int, std::size_t> active_ancestor(int j, std::size_t k) const {
    while (j > 0 && s_[j][k] != active) {
      --j;
      k >>= 2;
    }
    return {j, k};
  }

  std::size_t total_triangles() const {
    std::size_t t = 0;
    for (int j = 0; j <= J_; ++j)
      for (std::size_t k = 0; k < s_[j].size(); ++k)
        if (s_[j][k] == active) t += std::size_t(triangles(j, k));
    return t;
  }

  Adaptive_facets to_facets() const {
    Adaptive_facets a;
    a.finest_level = J_;
    for (int j = 0; j <= J_; ++j)
      for (std::size_t k = 0; k < s_[j].size(); ++k)
        if (s_[j][k] == active) a.facets.push_back({j, std::uint32_t(k)});
    a.surface_faces = total_triangles();
    return a;
  }

private:
  bool too_fine_across(int j, std::size_t k, int e) const {
    const std::size_t n = h_.neighbors(j, k)[e];
    if (s_[j][n] != refined) return false;
    const int e2 = h_.edge_towards(j, n, k);
    // the children of n along its edge e2: the corner children at its vertices e2 and e2+1
    return s_[j + 1][4 * n + 1 + std::size_t(e2)] == refined ||
           s_[j + 1][4 * n + 1 + std::size_t((e2 + 1) % 3)] == refined;
  }

  static Invalid_input hole(int j, std::size_t k) {
    return Invalid_input("adaptive facets: facet (" + std::to_string(j) + ", " + std::to_string(k) +
                         ") is covered by no active facet");
  }

  const Icosahedral_hierarchy& h_;
  int J_;
  std::vector<std::vector<unsigned char>> s_;
};

/// Refines until balanced (worklist; each split may force coarser neighbors to split).
inline void balance(Active_state& st) {
  const Icosahedral_hierarchy& h = st.hierarchy();
  std::vector<std::pair<int, std::size_t>> work;
  for (int j = 0; j < st.finest_level(); ++j)
    for (std::size_t k = 0; k < number_of_facets(j); ++k)
      if (st.state(j, k) == active) work.push_back({j, k});
  while (!work.empty()) {
    const auto [j, k] = work.back();
    work.pop_back();
    if (j >= st.finest_level() || st.state(j, k) != active || !st.violates_balance(j, k)) continue;
    st.split_leaf(j, k);
    for (int l = 0; l < 4; ++l) work.push_back({j + 1, 4 * k + std::size_t(l)});
    // a coarser neighbor may now face a facet two levels finer
    for (int e = 0; e < 3; ++e) {
      const std::size_t n = h.neighbors(j, k)[e];
      if (st.state(j, n) == covered) work.push_back(st.active_ancestor(j, n));
    }
  }
}

template <class P>
V3 xyz(const P& p) {
  return {CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])};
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
  std::vector<double> r(number_of_facets(level));
  for (std::size_t k = 0; k < r.size(); ++k) {
    const V3 p = xyz(parents[k]);
    const auto& N = h.neighbors(level, k);
    const V3 q0 = xyz(parents[N[0]]), q1 = xyz(parents[N[1]]), q2 = xyz(parents[N[2]]);
    const double s = (norm(sub(p, q0)) + norm(sub(p, q1)) + norm(sub(p, q2))) / 3.0;
    V3 g[4];
    for (int l = 0; l < 4; ++l) g[l] = sub(xyz(children[4 * k + std::size_t(l)]), p); // γ_l, eq. 14
    double num = 0;
    if (measure == Rugosity_measure::magnitude) {
      for (int l = 0; l < 4; ++l) num += norm(g[l]);
    } else {
      V3 n = cross(sub(q1, q0), sub(q2, q0));
      double nn = norm(n);
      if (!(nn > 1e-12 * s * s)) { // neighbors (nearly) collinear: use the corner children's plane
        n = cross(sub(g[2], g[1]), sub(g[3], g[1]));
        nn = norm(n);
      }
      if (nn > 0)
        for (int l = 0; l < 4; ++l) num += std::abs(dot(n, g[l])) / nn;
      else
        for (int l = 0; l < 4; ++l) num += norm(g[l]);
    }
    const double size = measure == Rugosity_measure::absolute ? diagonal : s;
    r[k] = size > 0 ? num / (4.0 * size) : (num > 0 ? std::numeric_limits<double>::infinity() : 0.0);
  }
  return r;
}

/// \brief Rugosity of every parent of every level `coarsest`..J−1 of a model
/// (`result[j]`, empty below `coarsest`).
/// \param model    the model (its geometry channel)
/// \param h        a hierarchy with `h.max_level() ≥` the model's finest level
/// \param measure  which rugosity
/// \param coarsest first parent level (default: the model's coarsest level)
template <class K>
std::vector<std::vector<double>> rugosity_levels(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                                                 Rugosity_measure measure = Rugosity_measure::relative,
                                                 int coarsest = -1) {
  const int J = model.finest_level();
  if (h.max_level() < J)
    throw Invalid_input("rugosity_levels: the hierarchy (level " + std::to_string(h.max_level()) +
                        ") is coarser than the model (level " + std::to_string(J) + ")");
  const int c = std::max(coarsest < 0 ? model.coarsest_level() : coarsest, model.coarsest_level());
  std::vector<std::vector<double>> r(std::size_t(std::max(J, 0)));
  if (c >= J) return r;
  auto fine = model.level_points(J);
  double D = model.bbox_diagonal();
  if (!(D > 0)) { // a model made from nodes alone: the nodes' bounding box
    std::array<double, 6> b{{1e300, 1e300, 1e300, -1e300, -1e300, -1e300}};
    for (const auto& p : fine)
      for (int i = 0; i < 3; ++i) {
        b[i] = std::min(b[i], CGAL::to_double(p[i]));
        b[3 + i] = std::max(b[3 + i], CGAL::to_double(p[i]));
      }
    D = internal::box_diagonal(b);
    if (!(D > 0)) D = 1.0; // all nodes at one point: every rugosity is 0 anyway
  }
  if (measure == Rugosity_measure::deviation || measure == Rugosity_measure::area_error) {
    // The level-J surface inside parent (j, k) is the range of level-J facets
    // [k·4^(J−j), (k+1)·4^(J−j)); both measures compare it with the plane through the
    // parent's corners (at their level-J positions, where the adaptive surface puts
    // them before the offset): replacing that patch by one triangle.
    using namespace internal::fusion;
    const auto P = surface_vertices_from_facet_values(h, J, fine);
    const auto& FJ = h.facets(J);
    const bool by_area = measure == Rugosity_measure::area_error;
    std::vector<double> area; // of the level-J triangles (area_error)
    if (by_area) {
      area.resize(FJ.size());
      for (std::size_t t = 0; t < FJ.size(); ++t)
        area[t] = 0.5 * norm(cross(sub(P[FJ[t][1]], P[FJ[t][0]]), sub(P[FJ[t][2]], P[FJ[t][0]])));
    }
    // area_error: E(j, k) = Σ over those triangles t of area(t) × the mean distance
    // of t's corners to the plane, the L1 error of the patch once fused. Fusing (j, k)
    // replaces its 4 active children, so its cost is E(j, k) − Σ_l E(j+1, 4k+l), with
    // E = 0 at level J. deviation: the largest corner distance.
    std::vector<double> below; // E of level j + 1 (empty: level J)
    for (int j = J - 1; j >= c; --j) {
      const std::size_t m = std::size_t(1) << (2 * (J - j));
      std::vector<double> E(by_area ? number_of_facets(j) : 0);
      r[j].assign(number_of_facets(j), 0.0);
      for (std::size_t k = 0; k < r[j].size(); ++k) {
        const auto& F = h.facet(j, k);
        const Corner_plane plane(P[F[0]], P[F[1]], P[F[2]]);
        double e = 0;
        for (std::size_t t = k * m; t < (k + 1) * m; ++t) {
          if (by_area) {
            double d = 0;
            for (int i = 0; i < 3; ++i) d += plane.distance(P[FJ[t][i]]);
            e += area[t] * d / 3;
          } else {
            for (int i = 0; i < 3; ++i) e = std::max(e, plane.distance(P[FJ[t][i]]));
          }
        }
        if (!by_area) {
          r[j][k] = e / D;
          continue;
        }
        E[k] = e;
        const double children = below.empty() ? 0.0 : below[4 * k] + below[4 * k + 1] + below[4 * k + 2] + below[4 * k + 3];
        r[j][k] = std::max(0.0, e - children) / (D * D * D);
      }
      below.swap(E);
    }
    return r;
  }
  for (int j = J - 1; j >= c; --j) {
    auto coarse = model.level_points(j);
    r[j] = rugosity(h, j, coarse, fine, measure, D);
    fine.swap(coarse);
  }
  return r;
}

/// \brief Selective fusion from given rugosities (any measure: `rugosity_levels`,
/// or the caller's own).
///
/// \param h          the hierarchy (to level ≥ J)
/// \param J          the finest level, where fusion starts (all level-J facets active)
/// \param rugosities `rugosities[j][k]` for parent k of level j, for every level
///                   J − steps ≤ j < J (size J; the lower entries may be empty)
/// \param np         named parameters:
///  - `threshold(T)`: fuse parents with rugosity < T;
///  - `target_faces(N)`: fuse the smoothest candidates first until the crack-free
///    surface has ≤ N triangles (with `threshold` too: also stop at rugosity ≥ T);
///  - `fusion_steps(K)`: the coarsest level is J − K (default: J, i.e. level 0;
///    clamped to the levels with rugosities).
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
  if (!has_target) {
    for (int j = J - 1; j >= lowest; --j) // one step per level (§6.2)
      for (std::size_t k = 0; k < number_of_facets(j); ++k)
        if (rugosities[j][k] < T && st.children_active(j, k) && st.can_fuse(j, k)) st.fuse(j, k);
  } else {
    const std::size_t target = std::size_t(target_d);
    using Entry = std::tuple<double, int, std::uint32_t>; // (rugosity, level, index), smallest first
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> pq;
    std::vector<std::vector<unsigned char>> blocked(std::size_t(J) + 1);
    for (int j = lowest; j < J; ++j) blocked[j].assign(number_of_facets(j), 0);
    if (lowest < J)
      for (std::size_t k = 0; k < number_of_facets(J - 1); ++k) pq.emplace(rugosities[J - 1][k], J - 1, std::uint32_t(k));
    std::size_t faces = number_of_facets(J);
    while (faces > target && !pq.empty()) {
      const auto [r, j, k] = pq.top();
      if (!(r < T)) break; // the smallest left is not smooth enough
      pq.pop();
      if (st.state(j, k) != refined || !st.children_active(j, k)) continue; // stale
      if (!st.can_fuse(j, k)) {
        blocked[j][k] = 1;
        continue;
      }
      faces = std::size_t(long(faces) + st.fusion_delta(j, k));
      st.fuse(j, k);
      if (j - 1 >= lowest) {
        const std::size_t p = Icosahedral_hierarchy::parent(k);
        if (st.children_active(j - 1, p)) pq.emplace(rugosities[j - 1][p], j - 1, std::uint32_t(p));
        // k was an edge child of p: the level-(j−1) neighbors of p it blocked may go on
        for (std::uint32_t m : h.neighbors(j - 1, p))
          if (blocked[j - 1][m]) {
            blocked[j - 1][m] = 0;
            pq.emplace(rugosities[j - 1][m], j - 1, m);
          }
      }
    }
    reached = faces <= target;
  }
  balance(st); // a no-op here (fusion kept the balance); the rule is enforced in one place
  Adaptive_facets a = st.to_facets();
  a.target_reached = reached;
  return a;
}

/// \brief Selective fusion of a model; parameters as in the overload above.
///
/// The rugosity is `Rugosity_measure::relative` for a threshold alone (the
/// paper's scale-free flatness test), and `Rugosity_measure::deviation` with
/// `target_faces` (then "smoothest" is the largest distance of the level-J patch
/// to the parent's plane over the object's size: the geometric error of the
/// fusion, which spends the face budget where it matters: in most cases a lower
/// Hausdorff distance than the one-level `absolute` measure at the same face
/// count, doc/simplification.md); a threshold given with `target_faces` bounds
/// that deviation. For another measure, pass `rugosity_levels(model, h, measure)`
/// to the overload above.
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
  const auto r = rugosity_levels(model, h, has_target ? Rugosity_measure::deviation : Rugosity_measure::relative,
                                 std::max(0, J - std::max(steps, 0)));
  return selective_fusion(h, J, r, np);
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

namespace internal {
namespace fusion {

/// The crack-free triangles of a balanced set, as hierarchy vertex indices.
/// `position(v)` gives the 3-D position of hierarchy vertex v (for the choice of
/// the quad diagonal).
template <class Position>
std::vector<std::array<std::uint32_t, 3>> triangulate(const Active_state& st, const Adaptive_facets& a,
                                                      const Position& position) {
  const Icosahedral_hierarchy& h = st.hierarchy();
  std::vector<std::array<std::uint32_t, 3>> tris;
  tris.reserve(a.surface_faces);
  // smallest angle of triangle (p, q, r), as a cosine (larger cosine = smaller angle)
  auto max_cos = [](const V3& p, const V3& q, const V3& r) {
    const V3 P[3] = {p, q, r};
    double m = -1;
    for (int i = 0; i < 3; ++i) {
      const V3 u = sub(P[(i + 1) % 3], P[i]), w = sub(P[(i + 2) % 3], P[i]);
      const double d = norm(u) * norm(w);
      m = std::max(m, d > 0 ? dot(u, w) / d : 1.0);
    }
    return m;
  };
  for (const Active_facet& f : a.facets) {
    const auto& F = h.facet(f.level, f.index);
    bool sp[3];
    std::uint32_t m[3] = {0, 0, 0};
    int ns = 0;
    for (int e = 0; e < 3; ++e) {
      sp[e] = f.level < st.finest_level() && st.split(f.level, f.index, e);
      // midpoint of edge e: vertex 1 of our corner child at v_e (v_e, m_e, m_{e−1})
      if (sp[e]) m[e] = h.facet(f.level + 1, 4 * std::size_t(f.index) + 1 + std::size_t(e))[1];
      ns += int(sp[e]);
    }
    if (ns == 0) {
      tris.push_back({F[0], F[1], F[2]});
    } else if (ns == 3) { // the 4 children
      tris.push_back({F[0], m[0], m[2]});
      tris.push_back({F[1], m[1], m[0]});
      tris.push_back({F[2], m[2], m[1]});
      tris.push_back({m[0], m[1], m[2]});
    } else if (ns == 1) { // midpoint to the opposite corner
      const int e = sp[0] ? 0 : sp[1] ? 1 : 2;
      const std::uint32_t A = F[e], B = F[(e + 1) % 3], C = F[(e + 2) % 3];
      tris.push_back({A, m[e], C});
      tris.push_back({m[e], B, C});
    } else { // two split edges e, e+1 around corner B = v_{e+1}
      const int e = (sp[0] && sp[1]) ? 0 : (sp[1] && sp[2]) ? 1 : 2;
      const std::uint32_t A = F[e], B = F[(e + 1) % 3], C = F[(e + 2) % 3], M = m[e], N = m[(e + 1) % 3];
      tris.push_back({M, B, N});
      // quad (A, M, N, C): the diagonal whose worse triangle has the larger smallest angle
      const V3 pa = position(A), pm = position(M), pn = position(N), pc = position(C);
      const double d1 = std::max(max_cos(pa, pm, pn), max_cos(pa, pn, pc)); // diagonal A–N
      const double d2 = std::max(max_cos(pa, pm, pc), max_cos(pm, pn, pc)); // diagonal M–C
      if (d1 <= d2) {
        tris.push_back({A, M, N});
        tris.push_back({A, N, C});
      } else {
        tris.push_back({A, M, C});
        tris.push_back({M, N, C});
      }
    }
  }
  return tris;
}

/// Offsets t_v along the unit normals N[v] of the moving vertices (`moves[v]`) that
/// minimise Σ_p w_p r_p², r_p = n_p·(S(p) − P[p]), over every level-J vertex p:
/// S(p) = Σ_i b_i (P[v_i] + t_i N[v_i]) is the point of the adaptive surface
/// whose triangle (v_0, v_1, v_2) contains p in the hierarchy's parametrisation,
/// b its barycentric coordinates there (the central projection of p's direction on
/// the sphere onto the plane of the triangle's directions: exact on the shared
/// edges, so neighboring triangles agree), n_p and w_p the level-J normal and
/// area at p. Linear least squares (normal equations by Jacobi-preconditioned
/// conjugate gradients); each t_v is then clamped to ±cap[v]. `tris` is the
/// output of `triangulate` (per active facet, in order, `st.triangles` each).
inline std::vector<double> least_squares_offsets(const Active_state& st, const Adaptive_facets& a,
                                                 const std::vector<std::array<std::uint32_t, 3>>& tris,
                                                 const std::vector<V3>& P, const std::vector<V3>& N,
                                                 const std::vector<char>& moves, const std::vector<double>& cap) {
  const Icosahedral_hierarchy& h = st.hierarchy();
  const int J = st.finest_level();
  const auto& FJ = h.facets(J);
  const std::size_t nv = P.size();
  // level-J vertex normals and areas (a third of the incident triangles')
  std::vector<V3> np(nv, V3{{0, 0, 0}});
  std::vector<double> w(nv, 0.0);
  for (const auto& f : FJ) {
    const V3 c = cross(sub(P[f[1]], P[f[0]]), sub(P[f[2]], P[f[0]]));
    const double ar = 0.5 * norm(c);
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) np[f[i]][k] += c[k];
      w[f[i]] += ar / 3.0;
    }
  }
  for (V3& n : np) {
    const double l = norm(n);
    if (l > 0)
      for (double& x : n) x /= l;
  }
  // samples: each level-J vertex inside a fused facet, once, with its triangle and coordinates
  struct Sample {
    std::array<std::uint32_t, 3> v;
    std::array<double, 3> a; // b_i (n_p · N[v_i])
    double c;                // n_p · (Σ b_i P[v_i] − P[p])
    double w;
  };
  // at most one sample per vertex, plus the solver's vectors: fail up front if that cannot fit
  check_memory(std::uint64_t(nv) * (sizeof(Sample) + 8 * sizeof(double) + sizeof(std::uint32_t) + 1), 0,
               "least-squares vertex placement at level " + std::to_string(J));
  std::vector<Sample> S;
  std::vector<char> seen(nv, 0);
  std::size_t first = 0;
  for (const Active_facet& f : a.facets) {
    const std::size_t nt = std::size_t(st.triangles(f.level, f.index));
    if (f.level < J) {
      const std::size_t m = std::size_t(1) << (2 * (J - f.level));
      for (std::size_t t = f.index * m; t < (f.index + 1) * m; ++t)
        for (std::uint32_t p : FJ[t]) {
          if (seen[p]) continue;
          seen[p] = 1;
          const V3& d = h.vertex(p);
          double best = -1e300;
          std::array<double, 3> bb{{1, 0, 0}};
          std::size_t bt = first;
          for (std::size_t q = first; q < first + nt; ++q) {
            const V3 &A = h.vertex(tris[q][0]), &B = h.vertex(tris[q][1]), &C = h.vertex(tris[q][2]);
            const double det = dot(A, cross(B, C));
            if (!(det != 0)) continue;
            std::array<double, 3> b{{dot(d, cross(B, C)) / det, dot(A, cross(d, C)) / det, dot(A, cross(B, d)) / det}};
            const double sum = b[0] + b[1] + b[2];
            if (!(sum > 0)) continue;
            for (double& x : b) x /= sum;
            const double mn = std::min(b[0], std::min(b[1], b[2]));
            if (mn > best) best = mn, bb = b, bt = q;
          }
          Sample smp;
          smp.v = tris[bt];
          V3 s{{0, 0, 0}};
          for (int i = 0; i < 3; ++i) {
            smp.a[std::size_t(i)] = bb[std::size_t(i)] * dot(np[p], N[smp.v[std::size_t(i)]]);
            for (int k = 0; k < 3; ++k) s[k] += bb[std::size_t(i)] * P[smp.v[std::size_t(i)]][k];
          }
          smp.c = dot(np[p], sub(s, P[p]));
          smp.w = w[p];
          S.push_back(smp);
        }
    }
    first += nt;
  }
  // unknowns: the moving vertices
  std::vector<std::uint32_t> idx(nv, std::uint32_t(-1));
  std::size_t n = 0;
  for (std::size_t v = 0; v < nv; ++v)
    if (moves[v]) idx[v] = std::uint32_t(n++);
  std::vector<double> t(nv, 0.0);
  if (n == 0) return t;
  // A x = Σ w a (aᵀ x) over the samples (fixed vertices contribute nothing: t = 0)
  auto apply = [&](const std::vector<double>& x, std::vector<double>& y) {
    std::fill(y.begin(), y.end(), 0.0);
    for (const Sample& q : S) {
      double s = 0;
      for (int i = 0; i < 3; ++i)
        if (idx[q.v[i]] != std::uint32_t(-1)) s += q.a[i] * x[idx[q.v[i]]];
      s *= q.w;
      for (int i = 0; i < 3; ++i)
        if (idx[q.v[i]] != std::uint32_t(-1)) y[idx[q.v[i]]] += q.a[i] * s;
    }
  };
  std::vector<double> rhs(n, 0.0), diag(n, 0.0);
  double scale = 0;
  for (const Sample& q : S)
    for (int i = 0; i < 3; ++i)
      if (idx[q.v[i]] != std::uint32_t(-1)) {
        rhs[idx[q.v[i]]] -= q.w * q.a[i] * q.c;
        diag[idx[q.v[i]]] += q.w * q.a[i] * q.a[i];
        scale = std::max(scale, diag[idx[q.v[i]]]);
      }
  // a vertex no sample sees stays (a tiny ridge keeps the system definite)
  const double ridge = 1e-12 * (scale > 0 ? scale : 1.0);
  for (double& d : diag) d += ridge;
  std::vector<double> x(n, 0.0), r = rhs, z(n), pdir(n), Ap(n);
  for (std::size_t i = 0; i < n; ++i) z[i] = r[i] / diag[i];
  pdir = z;
  double rz = 0, r0 = 0;
  for (std::size_t i = 0; i < n; ++i) rz += r[i] * z[i], r0 += r[i] * r[i];
  for (int it = 0; it < 200 && r0 > 0; ++it) {
    apply(pdir, Ap);
    double pAp = 0;
    for (std::size_t i = 0; i < n; ++i) Ap[i] += ridge * pdir[i], pAp += pdir[i] * Ap[i];
    if (!(pAp > 0)) break;
    const double alpha = rz / pAp;
    double rr = 0;
    for (std::size_t i = 0; i < n; ++i) {
      x[i] += alpha * pdir[i];
      r[i] -= alpha * Ap[i];
      rr += r[i] * r[i];
    }
    if (rr <= 1e-20 * r0) break;
    double rz2 = 0;
    for (std::size_t i = 0; i < n; ++i) z[i] = r[i] / diag[i], rz2 += r[i] * z[i];
    const double beta = rz2 / rz;
    rz = rz2;
    for (std::size_t i = 0; i < n; ++i) pdir[i] = z[i] + beta * pdir[i];
  }
  for (std::size_t v = 0; v < nv; ++v)
    if (idx[v] != std::uint32_t(-1)) {
      const double y = x[idx[v]];
      t[v] = std::isfinite(y) ? std::max(-cap[v], std::min(cap[v], y)) : 0.0;
    }
  return t;
}

} // namespace fusion
} // namespace internal

namespace internal {
namespace fusion {

/// The active set must start at the model's finest level, within the hierarchy.
template <class K>
void check_adaptive_inputs(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                           const Adaptive_facets& facets) {
  const int J = model.finest_level();
  if (facets.finest_level != J)
    throw Invalid_input("adaptive surface: the active set starts at level " + std::to_string(facets.finest_level) +
                        ", the model's finest level is " + std::to_string(J));
  if (h.max_level() < J)
    throw Invalid_input("adaptive surface: the hierarchy is coarser than the model");
}

/// The vertex positions of `adaptive_surface_vertices`, after its checks, given the
/// level-J surface's vertices `PJ` and, for `offset` and `least_squares`, the active
/// set's state `st` and (`least_squares`) the crack-free triangles `tris`: shared
/// with `adaptive_surface`, which needs them too.
template <class K>
std::vector<std::array<double, 3>> place_vertices(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                                                  const Adaptive_facets& facets, Vertex_placement placement,
                                                  const Active_state* st, const std::vector<V3>& PJ,
                                                  const std::vector<std::array<std::uint32_t, 3>>& tris) {
  const int J = model.finest_level();
  if (placement == Vertex_placement::finest_level) return PJ; // DESIGN §5 at level J
  if (placement == Vertex_placement::offset || placement == Vertex_placement::least_squares) {
    auto P = PJ;
    const auto& FJ = h.facets(J);
    // Per active facet, the plane quadric of the level-J triangles it covers (a
    // contiguous index range): area·n nᵀ, area·d·n, the area-weighted normal, the area.
    struct Quadric {
      std::array<double, 6> A{{0, 0, 0, 0, 0, 0}};
      V3 b{{0, 0, 0}}, n{{0, 0, 0}};
      double area = 0;
      void add(const Quadric& q) {
        for (int k = 0; k < 6; ++k) A[k] += q.A[k];
        for (int k = 0; k < 3; ++k) b[k] += q.b[k], n[k] += q.n[k];
        area += q.area;
      }
    };
    std::vector<Quadric> QF(facets.facets.size());
    for (std::size_t i = 0; i < facets.facets.size(); ++i) {
      const Active_facet& f = facets.facets[i];
      const std::size_t m = std::size_t(1) << (2 * (J - f.level));
      Quadric& q = QF[i];
      for (std::size_t t = f.index * m; t < (f.index + 1) * m; ++t) {
        const V3 &p0 = P[FJ[t][0]], &p1 = P[FJ[t][1]], &p2 = P[FJ[t][2]];
        const V3 c = cross(sub(p1, p0), sub(p2, p0));
        const double l = norm(c);
        if (!(l > 0)) continue;
        const V3 u = {c[0] / l, c[1] / l, c[2] / l};
        const double a = 0.5 * l, d = dot(u, p0);
        q.A[0] += a * u[0] * u[0]; q.A[1] += a * u[0] * u[1]; q.A[2] += a * u[0] * u[2];
        q.A[3] += a * u[1] * u[1]; q.A[4] += a * u[1] * u[2]; q.A[5] += a * u[2] * u[2];
        for (int k = 0; k < 3; ++k) q.b[k] += a * d * u[k], q.n[k] += 0.5 * c[k];
        q.area += a;
      }
    }
    // per output vertex: the sum over the active facets around it (corner or split-edge midpoint)
    std::vector<Quadric> QV(number_of_vertices(J));
    // only vertices of a fused facet move: with nothing fused the output is the level-J surface
    std::vector<char> moves(number_of_vertices(J), 0);
    for (std::size_t i = 0; i < facets.facets.size(); ++i) {
      const Active_facet& f = facets.facets[i];
      const auto& F = h.facet(f.level, f.index);
      for (int e = 0; e < 3; ++e) {
        QV[F[e]].add(QF[i]);
        moves[F[e]] |= char(f.level < J);
        if (f.level < J && st->split(f.level, f.index, e)) {
          const std::uint32_t mid = h.facet(f.level + 1, 4 * std::size_t(f.index) + 1 + std::size_t(e))[1];
          QV[mid].add(QF[i]);
          moves[mid] = 1;
        }
      }
    }
    if (placement == Vertex_placement::least_squares) {
      std::vector<V3> N(P.size(), V3{{0, 0, 0}});
      std::vector<double> cap(P.size(), 0.0);
      for (std::size_t v = 0; v < P.size(); ++v) {
        const Quadric& q = QV[v];
        const double nl = norm(q.n);
        if (!moves[v] || !(nl > 0) || !(q.area > 0)) {
          moves[v] = 0;
          continue;
        }
        N[v] = {q.n[0] / nl, q.n[1] / nl, q.n[2] / nl};
        cap[v] = 0.1 * std::sqrt(q.area / 3.141592653589793); // as for `offset`: a tenth of the region's radius
      }
      const std::vector<double> t = least_squares_offsets(*st, facets, tris, P, N, moves, cap);
      for (std::size_t v = 0; v < P.size(); ++v)
        for (int c = 0; c < 3; ++c) P[v][c] += t[v] * N[v][c];
      return P;
    }
    constexpr double alpha = 0.5; // of 0.3..0.6 the best or within 5 % of it in 8 of 9 cases (doc/simplification.md)
    for (std::size_t v = 0; v < P.size(); ++v) {
      if (!moves[v]) continue;
      const Quadric& q = QV[v];
      const double nl = norm(q.n);
      if (!(nl > 0) || !(q.area > 0)) continue;
      const V3 n = {q.n[0] / nl, q.n[1] / nl, q.n[2] / nl};
      const auto& A = q.A;
      const V3 An = {A[0] * n[0] + A[1] * n[1] + A[2] * n[2], A[1] * n[0] + A[3] * n[1] + A[4] * n[2],
                     A[2] * n[0] + A[4] * n[1] + A[5] * n[2]};
      const double nAn = dot(n, An);
      if (!(nAn > 0)) continue;
      // least-squares offset along n to the planes, halved; at most a tenth of the region's radius
      const double t_ls = (dot(q.b, n) - dot(An, P[v])) / nAn;
      const double cap = 0.1 * std::sqrt(q.area / 3.141592653589793);
      const double t = std::max(-cap, std::min(cap, alpha * t_ls));
      for (int c = 0; c < 3; ++c) P[v][c] += t * n[c];
    }
    return P;
  }
  // coarsest active level having v as a corner; split-edge midpoints are corners of finer facets
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::array<double, 3>> pos(number_of_vertices(J), {nan, nan, nan});
  std::vector<signed char> L(number_of_vertices(J), std::numeric_limits<signed char>::max());
  for (const Active_facet& f : facets.facets)
    for (std::uint32_t v : h.facet(f.level, f.index)) L[v] = std::min<signed char>(L[v], (signed char)f.level);
  for (int j = model.coarsest_level(); j <= J; ++j) {
    bool any = false;
    for (std::size_t v = 0; v < number_of_vertices(j) && !any; ++v) any = L[v] == j;
    if (!any) continue;
    const auto lam = model.level_points(j);
    const Vertex_facets vf = h.vertex_facets(j);
    for (std::size_t v = 0; v < number_of_vertices(j); ++v) {
      if (L[v] != j) continue;
      std::array<double, 3> s{0, 0, 0};
      for (const std::uint32_t* f = vf.begin(v); f != vf.end(v); ++f)
        for (int c = 0; c < 3; ++c) s[c] += CGAL::to_double(lam[*f][c]);
      for (int c = 0; c < 3; ++c) pos[v][c] = s[c] / double(vf.valence(v));
    }
  }
  for (const Active_facet& f : facets.facets)
    for (std::uint32_t v : h.facet(f.level, f.index))
      if (L[v] < model.coarsest_level())
        throw Invalid_input("adaptive surface: active facet below the model's coarsest level");
  return pos;
}

} // namespace fusion
} // namespace internal

/// \brief Vertex positions of the adaptive surface, for every hierarchy vertex
/// used by it (`result[v]`, size V_J; unused entries are NaN).
/// \param model     the model
/// \param h         a hierarchy with `h.max_level() ≥` the model's finest level
/// \param facets    an active set of the model's finest level
/// \param placement where the vertices go (see the file comment)
template <class K>
std::vector<std::array<double, 3>> adaptive_surface_vertices(const Multiresolution_model<K>& model,
                                                             const Icosahedral_hierarchy& h,
                                                             const Adaptive_facets& facets,
                                                             Vertex_placement placement = Vertex_placement::least_squares) {
  using namespace internal::fusion;
  check_adaptive_inputs(model, h, facets);
  const int J = model.finest_level();
  const auto PJ = surface_vertices_from_facet_values(h, J, model.level_points(J));
  if (placement != Vertex_placement::offset && placement != Vertex_placement::least_squares)
    return place_vertices(model, h, facets, placement, nullptr, PJ, {});
  const Active_state st(h, facets);
  // the quad diagonals are chosen on the level-J surface (as in adaptive_surface)
  const auto tris = placement == Vertex_placement::least_squares
                        ? triangulate(st, facets, [&](std::uint32_t v) { return PJ[v]; })
                        : std::vector<std::array<std::uint32_t, 3>>();
  return place_vertices(model, h, facets, placement, &st, PJ, tris);
}

/// \brief The closed, crack-free triangle surface of an active set (see the file
/// comment): appended to `g` (should be empty), outward, every vertex used.
/// \param model     the model
/// \param h         a hierarchy with `h.max_level() ≥` the model's finest level
/// \param facets    a balanced active set of the model's finest level (call
///                  `balance_active_facets` first on a set of your own)
/// \param g         output, any `MutableFaceGraph` with a point property
/// \param np        optional named parameters:
///   - `vertex_placement(Vertex_placement)`: where the vertices go (see the file
///     comment); default `Vertex_placement::least_squares`
///   - `vertex_ids(std::vector<std::uint32_t>*)`: receives the hierarchy vertex of
///     each vertex added to `g`, in the order they were added (e.g. to attach
///     per-vertex attributes); default none
///   - `vertex_color_map(m)`: receives the vertices' colors (see the file comment)
/// \returns the number of triangles written
/// \throws Invalid_input if `facets` is not a balanced partition of the sphere
template <class K, class FaceGraph, class NamedParameters = parameters::Default_named_parameters>
std::size_t adaptive_surface(const Multiresolution_model<K>& model, const Icosahedral_hierarchy& h,
                             const Adaptive_facets& facets, FaceGraph& g,
                             const NamedParameters& np = parameters::default_values()) {
  using namespace internal::fusion;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const Vertex_placement placement =
      choose_parameter(get_parameter(np, internal_np::vertex_placement), Vertex_placement::least_squares);
  std::vector<std::uint32_t> ids;
  std::vector<std::uint32_t>* vertex_ids = choose_parameter(get_parameter(np, internal_np::vertex_ids), &ids);
  if (!vertex_ids) vertex_ids = &ids; // vertex_ids(nullptr): not wanted
  Active_state st(h, facets);
  for (const Active_facet& f : facets.facets)
    if (st.violates_balance(f.level, f.index))
      throw Invalid_input("adaptive surface: active facet (" + std::to_string(f.level) + ", " +
                          std::to_string(f.index) + ") meets a facet two levels finer (balance it first)");
  check_adaptive_inputs(model, h, facets);
  // the quad diagonals are chosen on the level-J surface, so that every placement
  // (and `least_squares`, which needs the triangles first) shares one triangulation
  const auto PJ = surface_vertices_from_facet_values(h, model.finest_level(), model.level_points(model.finest_level()));
  const auto tris = triangulate(st, facets, [&](std::uint32_t v) { return PJ[v]; });
  const auto pos = place_vertices(model, h, facets, placement, &st, PJ, tris);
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
/// \param np     optional `vertex_color_map(m)`: receives the nodes' colors (see the
///               file comment)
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
  // each active facet as a polygon with its split-edge midpoints, CCW
  std::unordered_map<std::uint64_t, std::uint32_t> owner; // directed edge (a, b) → facet
  std::vector<std::vector<std::uint32_t>> poly(facets.facets.size());
  for (std::size_t i = 0; i < facets.facets.size(); ++i) {
    const Active_facet& f = facets.facets[i];
    if (st.violates_balance(f.level, f.index))
      throw Invalid_input("adaptive dome: active facet (" + std::to_string(f.level) + ", " +
                          std::to_string(f.index) + ") meets a facet two levels finer (balance it first)");
    const auto& F = h.facet(f.level, f.index);
    for (int e = 0; e < 3; ++e) {
      poly[i].push_back(F[e]);
      if (f.level < J && st.split(f.level, f.index, e))
        poly[i].push_back(h.facet(f.level + 1, 4 * std::size_t(f.index) + 1 + std::size_t(e))[1]);
    }
    const auto& P = poly[i];
    for (std::size_t t = 0; t < P.size(); ++t)
      owner[(std::uint64_t(P[t]) << 32) | P[(t + 1) % P.size()]] = std::uint32_t(i);
  }
  // one cell per subdivision vertex: walk the facets around it, CCW from outside:
  // in polygon (…, y, v, …) the next facet holds the directed edge (v, y)
  std::vector<char> done(number_of_vertices(J), 0);
  std::vector<std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < poly.size(); ++i)
    for (std::uint32_t v : poly[i]) {
      if (done[v]) continue;
      done[v] = 1;
      std::vector<std::size_t> cell;
      std::uint32_t f = std::uint32_t(i);
      do {
        cell.push_back(f);
        const auto& P = poly[f];
        const std::size_t t = std::size_t(std::find(P.begin(), P.end(), v) - P.begin());
        const std::uint32_t y = P[(t + P.size() - 1) % P.size()];
        const auto it = owner.find((std::uint64_t(v) << 32) | y);
        if (it == owner.end()) throw Error("adaptive dome: open subdivision around vertex " + std::to_string(v));
        f = it->second;
      } while (f != i && cell.size() <= poly.size());
      cells.push_back(std::move(cell));
    }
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
/// \returns the active set
template <class K, class FaceGraph, class NamedParameters = parameters::Default_named_parameters>
Adaptive_facets simplify_model(const Multiresolution_model<K>& model, FaceGraph& g,
                               const NamedParameters& np = parameters::default_values()) {
  const Icosahedral_hierarchy h(model.finest_level());
  Adaptive_facets a = selective_fusion(model, h, np);
  adaptive_surface(model, h, a, g, np);
  return a;
}

} // namespace Spherical_wavelet
} // namespace CGAL

#endif
