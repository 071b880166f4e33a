// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// One level of the surface attraction (data -> model and model -> data pulls,
// tangential redistribution, every move kept embedded), and the final projection
// of the nodes on local planes of the cloud.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_FIT_SURFACE_ATTRACTION_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_FIT_SURFACE_ATTRACTION_H

#include <CGAL/Spherical_wavelet/Fitted_dome.h>
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/internal/cloud_searcher.h>
#include <CGAL/Spherical_wavelet/internal/dome_embedding.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/Spherical_wavelet/internal/Fit/deformable_model.h>
#include <CGAL/Spherical_wavelet/internal/Fit/untangle.h>
#include <CGAL/Spherical_wavelet/internal/nearest_surface_pull.h>
#include <CGAL/Spherical_wavelet/internal/principal_axes.h>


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
/// - where L_t pulls against the data, along the tangential part ρ_t of the mean
///   residual ρ = T − P over the node and its 3 neighbors, that opposing part is
///   cancelled up to `tangential_release` × |ρ_t|: at a limb's tip the nodes'
///   Laplacian points back up the limb, and the plain L_t would hold them short
///   of the tip the data pulls them to;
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
  std::vector<Fit_point> target(n);
  std::vector<char> reverted(n);
  std::vector<std::unique_ptr<Level_surface_check>> checks;
  std::vector<std::vector<Fit_point>> coarse;
  if (s.keep_embedded)
    for (int jj = 0; jj <= level; ++jj) checks.emplace_back(new Level_surface_check(h, jj, parallel));
  // the moves are checked against an embedded start (untangle_level_start)
  bool embedded = checks.empty() || untangle_level_start(h, level, checks, P, s.untangle_rounds, flat).first == 0;
  std::vector<std::uint32_t> owner(to_surface ? 0 : m);
  Fit_level_report rep = start_level(level, n, match, visitor);
  rep.points = search.size();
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
      const std::size_t qi = search.nearest(p);
      const Fit_point& q = search.point(qi);
      match[k] = search.original(qi);
      err[k] = dist(q, p);
      Fit_point& T = target[k];
      T = q;
      if (weight[k] > 0) {
        // the data's target: the node moved by its mean residual, or the centroid it claims
        const double inv = 1.0 / weight[k];
        for (int i = 0; i < 3; ++i)
          T[i] = s.data_weight * (to_surface ? p[i] + sum[k][i] * inv : sum[k][i] * inv) + (1 - s.data_weight) * q[i];
      }
    });
    fit_for<parallel>(n, [&](std::size_t k) {
      const Fit_point& p = P[k];
      const Fit_point &a = P[N[k][0]], &b = P[N[k][1]], &c = P[N[k][2]];
      const Fit_point& T = target[k];
      const Fit_point radial = {p[0] - center[0], p[1] - center[1], p[2] - center[2]};
      const double rl = std::sqrt(radial[0] * radial[0] + radial[1] * radial[1] + radial[2] * radial[2]);
      const Fit_point fb = rl > 0 ? Fit_point{radial[0] / rl, radial[1] / rl, radial[2] / rl} : Fit_point{0, 0, 1};
      const Fit_point nrm = dome_normal(a, b, c, fb);
      double L[3], D[3];
      for (int i = 0; i < 3; ++i) L[i] = (a[i] + b[i] + c[i]) / 3.0 - p[i];
      const double ln = L[0] * nrm[0] + L[1] * nrm[1] + L[2] * nrm[2];
      const double ell = (dist(a, p) + dist(b, p) + dist(c, p)) / 3.0;
      double Lt[3];
      for (int i = 0; i < 3; ++i) Lt[i] = L[i] - ln * nrm[i];
      if (s.tangential_release > 0) {
        // ρ averaged over the node's ring: the systematic pull of a part the
        // surface has not reached stays, a noisy residual's direction averages out
        double r[3], rt[3];
        for (int i = 0; i < 3; ++i) {
          const auto res = [&](std::size_t j) { return target[j][i] - P[j][i]; };
          r[i] = (res(k) + res(N[k][0]) + res(N[k][1]) + res(N[k][2])) / 4.0;
        }
        const double rn = r[0] * nrm[0] + r[1] * nrm[1] + r[2] * nrm[2];
        for (int i = 0; i < 3; ++i) rt[i] = r[i] - rn * nrm[i];
        const double tl = std::sqrt(rt[0] * rt[0] + rt[1] * rt[1] + rt[2] * rt[2]);
        if (tl > 0) {
          const double against = (Lt[0] * rt[0] + Lt[1] * rt[1] + Lt[2] * rt[2]) / tl;
          if (against < 0) {
            const double cut = std::max(against, -s.tangential_release * tl);
            for (int i = 0; i < 3; ++i) Lt[i] -= cut * rt[i] / tl;
          }
        }
      }
      for (int i = 0; i < 3; ++i)
        D[i] = s.a * (T[i] - p[i]) + s.smoothing * Lt[i] + s.normal_smooth * ln * nrm[i];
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
    Principal_axes axes;
    if (!principal_axes(nb.size(), [&](std::size_t m) { return search.point(nb[m]); }, axes)) return;
    const auto& ev = axes.eigenvalues;
    const auto& evec = axes.eigenvectors;
    const auto& c = axes.mean;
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
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
