// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// Self-intersection control of the fitted levels: taking back the moves that make
// a level's surface cross itself, keeping the crossing pairs of every level up to
// date, and untangling a start that crosses itself.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_FIT_UNTANGLE_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_FIT_UNTANGLE_H

#include <CGAL/Spherical_wavelet/Fitted_dome.h>
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/internal/cloud_searcher.h>
#include <CGAL/Spherical_wavelet/internal/dome_embedding.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/Spherical_wavelet/internal/Fit/deformable_model.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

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

/// Adds to the nodes marked in `mark` their neighbors, `rings` times.
template <class Neighbors>
void dilate(const Neighbors& N, std::vector<char>& mark, int rings) {
  std::vector<char> was;
  for (int r = 0; r < rings; ++r) {
    was = mark;
    for (std::size_t k = 0; k < was.size(); ++k)
      if (was[k]) mark[N[k][0]] = mark[N[k][1]] = mark[N[k][2]] = 1;
  }
}

/// Untangles a dome whose surfaces self-intersect: the nodes of the crossing
/// triangles (and `rings` rings around them) move half-way to the mean of their 3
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
                            std::vector<Fit_point>& P, int max_rounds, bool coarsest_first = false, int rings = 1) {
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
      for (std::size_t g = 0; g < C.size(); ++g) grown[g] = mark[g * span];
      dilate(Nc, grown, rings);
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
      dilate(N, grown, rings);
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
/// untangled coarsest level first; if none is still, the same with 2, 3 and
/// then 4 rings of smoothing around the crossing faces (a fold across a thin
/// part that one ring cannot open). P becomes the candidate with the fewest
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
  // then the other tries with one ring, and all of them with wider rings: a fold
  // across a thin part (a leg, a neck, a few nodes around) that one ring of
  // smoothing cannot open
  for (int rings = 1; rings <= 4 && best_score.first > 0; ++rings)
    for (int attempt = rings == 1 ? 1 : 0; attempt < 2 * candidates && best_score.first > 0; ++attempt) {
      std::vector<Fit_point> Q = candidate(attempt % candidates);
      const auto sc = untangle(h, level, checks, Q, rounds, attempt >= candidates, rings);
      if (sc < best_score) best.swap(Q), best_score = sc;
    }
  P.swap(best);
  return best_score;
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
