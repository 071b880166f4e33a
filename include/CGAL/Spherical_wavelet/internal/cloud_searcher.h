// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file internal/cloud_searcher.h
/// \brief Nearest-point queries on a cloud (CGAL's Kd_tree), shared by the fit
/// and the fit report.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_CLOUD_SEARCHER_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_CLOUD_SEARCHER_H

#include <CGAL/Spherical_wavelet/internal/directional_distance.h>

#include <CGAL/Kd_tree.h>
#include <CGAL/K_neighbor_search.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

using Fit_point = std::array<double, 3>;

/// Kd-tree over the cloud's points (or a subset of them), index-based
/// (DESIGN §6, CGAL_NOTES). Query results are local indices; `point(i)` and
/// `original(i)` map them back.
///
/// A repeated position is indexed once (its first occurrence): CGAL's
/// Kd_tree cannot split a cell of identical points, so its recursion would
/// go as deep as they are many (a stack overflow for a scanner's tens of
/// thousands of `0 0 0` returns), and a repeat adds nothing to a
/// nearest-point query.
class Cloud_searcher {
  using SK = CGAL::Simple_cartesian<double>;
  using Base_traits = CGAL::Search_traits_3<SK>;
  using PMap = CGAL::Pointer_property_map<SK::Point_3>::const_type; // read-only view of sk_
  using Traits = CGAL::Search_traits_adapter<std::size_t, PMap, Base_traits>;
  using Euclid = CGAL::Orthogonal_k_neighbor_search<Traits>;
  using Euclid_distance = typename Euclid::Distance;
  using Tree = typename Euclid::Tree;
  using Dir_distance = Directional_distance<std::vector<Fit_point>>;
  using Dir_search = CGAL::K_neighbor_search<Traits, Dir_distance, typename Euclid::Splitter, Tree>;

public:
  /// \param subset indices into `all` to index (empty: all points)
  template <bool parallel = false>
  static Cloud_searcher make(const std::vector<Fit_point>& all, const std::vector<std::size_t>& subset = {}) {
    Cloud_searcher c;
    std::vector<std::size_t> ids = subset;
    if (ids.empty()) {
      ids.resize(all.size());
      for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
    }
    const std::vector<char> repeat = repeats(all, ids);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (!repeat[i]) ids[kept++] = ids[i];
    ids.resize(kept);
    if (!subset.empty() || kept != all.size()) c.ids_ = ids;
    c.pts_.reserve(ids.size());
    for (std::size_t i : ids) c.pts_.push_back(all[i]);
    c.sk_.reserve(c.pts_.size());
    for (const auto& p : c.pts_) c.sk_.emplace_back(p[0], p[1], p[2]);
    std::vector<std::size_t> idx(c.pts_.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    c.tree_.reset(new Tree(idx.begin(), idx.end(), typename Tree::Splitter(),
                           Traits(CGAL::make_property_map(std::as_const(c.sk_)))));
    // build before any concurrent query (CGAL_NOTES)
#ifdef CGAL_LINKED_WITH_TBB
    if (parallel) c.tree_->template build<CGAL::Parallel_tag>();
    else
#endif
      c.tree_->build();
    return c;
  }

  /// Marks the entries of `ids` whose position an earlier entry has.
  static std::vector<char> repeats(const std::vector<Fit_point>& all, const std::vector<std::size_t>& ids) {
    std::vector<std::uint32_t> order(ids.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = std::uint32_t(i);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      const Fit_point &p = all[ids[a]], &q = all[ids[b]];
      return p != q ? p < q : a < b;
    });
    std::vector<char> repeat(ids.size(), 0);
    for (std::size_t i = 1; i < order.size(); ++i)
      if (all[ids[order[i]]] == all[ids[order[i - 1]]]) repeat[order[i]] = 1;
    return repeat;
  }

  /// Marks the points of `all` whose position an earlier point has.
  static std::vector<char> repeats(const std::vector<Fit_point>& all) {
    std::vector<std::size_t> ids(all.size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
    return repeats(all, ids);
  }

  std::size_t size() const { return pts_.size(); }
  const Fit_point& point(std::size_t i) const { return pts_[i]; }
  std::size_t original(std::size_t i) const { return ids_.empty() ? i : ids_[i]; }

  std::size_t nearest(const Fit_point& p) const {
    Euclid s(*tree_, SK::Point_3(p[0], p[1], p[2]), 1, 0, true,
             Euclid_distance(CGAL::make_property_map(sk_)));
    return s.begin()->first;
  }

  /// The k nearest points (local indices), nearest first.
  void k_nearest(const Fit_point& p, unsigned k, std::vector<std::size_t>& out) const {
    Euclid s(*tree_, SK::Point_3(p[0], p[1], p[2]), k, 0, true, Euclid_distance(CGAL::make_property_map(sk_)));
    out.clear();
    for (auto it = s.begin(); it != s.end(); ++it) out.push_back(it->first);
  }

  /// Exact minimiser of eq. 11 (SIZE_MAX when no point is in range).
  std::size_t directional(const Directional_query& q) const {
    Dir_search s(*tree_, q, 1, 0, true, Dir_distance(&pts_));
    auto it = s.begin();
    if (it == s.end() || !(it->second < Dir_distance::infinity())) return std::size_t(-1);
    return it->first;
  }

private:
  std::vector<Fit_point> pts_;
  std::vector<std::size_t> ids_;
  std::vector<SK::Point_3> sk_;
  std::unique_ptr<Tree> tree_;
};

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
