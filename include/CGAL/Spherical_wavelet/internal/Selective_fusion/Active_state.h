// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// The state of an adaptive set (one byte per facet of every level), its balance
// rule, and the plane distance the measures and placements share.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_ACTIVE_STATE_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_ACTIVE_STATE_H

#include <CGAL/Spherical_wavelet/Adaptive_facets.h>
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>

#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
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
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
