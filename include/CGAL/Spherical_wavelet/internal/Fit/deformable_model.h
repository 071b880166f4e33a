// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// One level of the paper's deformable model (§4, eqs 8-11), the settings every
// fitting method reads, the node normals, and the rejection of isolated outliers.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_FIT_DEFORMABLE_MODEL_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_FIT_DEFORMABLE_MODEL_H

#include <CGAL/Spherical_wavelet/Fitted_dome.h>
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/internal/cloud_searcher.h>
#include <CGAL/Spherical_wavelet/internal/concurrency.h>
#include <CGAL/Spherical_wavelet/internal/directional_distance.h>
#include <CGAL/Spherical_wavelet/internal/dome_embedding.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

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

/// Outward unit normal of a node from its 3 neighbors, counter-clockwise
/// seen from outside (the dome's own orientation, valid for shapes that are
/// not star-shaped); `fallback` when they are degenerate.
inline Fit_point dome_normal(const Fit_point& a, const Fit_point& b, const Fit_point& c, const Fit_point& fallback) {
  return triangle_normal_or(a, b, c, fallback);
}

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
  // surface attraction from `initial_nodes`: the tangential smoothing's part against
  // the data's tangential pull is cancelled up to this many times that pull (0: the
  // plain Laplacian; its effect on the fitting suite: doc/fitting.md)
  double tangential_release = 5.0;
  double step_limit = 0.5;        // surface attraction: largest step / mean edge length at the node
  double move_tolerance = 2e-4;   // surface attraction: mean step / diagonal that ends a level below J
  double finest_move_tolerance = 2e-4; // surface attraction: the same for level J (`step_tolerance`)
  bool keep_embedded = true;      // surface attraction: take back moves that make the level's surface self-intersect
  int projection_neighbors = 8;  // surface attraction, Nearest_node: points of the plane each node ends on (0: none)
  double outlier_ratio = 3.0;     // surface attraction: isolation of a point that counts as an outlier (0: keep all)
  int untangle_rounds = 50;       // surface attraction: smoothing rounds allowed to untangle a level
  double normal_smoothing = 0.3;   // fraction of F_c's normal component kept (1: the paper)
  Matching matching = Matching::Directional;
  double directional_weight = 0.2; // eq. 11 (doc/fitting.md §3)
  double a = 0.5;                  // approximation force
  double c = 0.2;                  // curvature force
  double d = 0.3;                  // damping (momentum)
  int max_iterations = 150;
  double tolerance = 1e-3;
  int smoothing_after_subdivision = 3;
  int patience = 8; // iterations without 0.1 % progress before 'stalled'
};

/// The report of a level about to be fitted, with no node matched yet, announced
/// to the visitor.
template <class Visitor>
Fit_level_report start_level(int level, std::size_t n, std::vector<std::size_t>& match, Visitor& visitor) {
  match.assign(n, std::size_t(-1));
  Fit_level_report rep;
  rep.level = level;
  rep.nodes = n;
  visitor.on_level_started(level, n);
  return rep;
}

/// Iterates the dome of `level` until a stopping rule holds.
template <bool parallel, class Visitor>
Fit_level_report fit_level(const Icosahedral_hierarchy& h, int level, const Cloud_searcher& search, const Fit_point& center, double diag,
                           const Fit_settings& s, std::vector<Fit_point>& P, std::vector<std::size_t>& match,
                           Visitor& visitor) {
  const std::size_t n = P.size();
  const auto& N = h.neighbors(level);
  std::vector<Fit_point> prev = P, next(n);
  std::vector<double> err(n);
  Fit_level_report rep = start_level(level, n, match, visitor);
  rep.points = search.size();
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

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
