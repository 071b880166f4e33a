// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// The crack-free (red-green) triangulation of a balanced adaptive set, and the
// least-squares normal offsets of its vertices.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_TRIANGULATE_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_TRIANGULATE_H

#include <CGAL/Spherical_wavelet/internal/Selective_fusion/Active_state.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {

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
/// area at p. Linear least squares (normal equations by Eigen's Jacobi-preconditioned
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
  // at most one sample per vertex; its nine triplets, which setFromTriplets copies
  // once more into a transposed matrix before the final one (at most 10 entries a
  // row: the ridge and the 3 × 3 blocks summed); the solver's vectors: fail up front
  // if that cannot fit
  check_memory(std::uint64_t(nv) * (sizeof(Sample) + 9 * sizeof(Eigen::Triplet<double>) +
                                    (9 + 10) * (sizeof(double) + sizeof(int)) + 8 * sizeof(double) +
                                    sizeof(std::uint32_t) + 1),
               0,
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
  // normal equations A x = b, A = Σ w a aᵀ over the samples (fixed vertices
  // contribute nothing: t = 0), b = −Σ w a c
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(9 * S.size() + n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(n));
  std::vector<double> diag(n, 0.0);
  for (const Sample& q : S)
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t r = idx[q.v[i]];
      if (r == std::uint32_t(-1)) continue;
      rhs[Eigen::Index(r)] -= q.w * q.a[i] * q.c;
      diag[r] += q.w * q.a[i] * q.a[i];
      for (int j = 0; j < 3; ++j)
        if (idx[q.v[j]] != std::uint32_t(-1))
          entries.emplace_back(int(r), int(idx[q.v[j]]), q.w * q.a[i] * q.a[j]);
    }
  // a vertex no sample sees stays (a tiny ridge keeps the system definite)
  const double scale = n ? *std::max_element(diag.begin(), diag.end()) : 0.0;
  const double ridge = 1e-12 * (scale > 0 ? scale : 1.0);
  for (std::size_t i = 0; i < n; ++i) entries.emplace_back(int(i), int(i), ridge);
  Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  A.setFromTriplets(entries.begin(), entries.end());
  std::vector<Eigen::Triplet<double>>().swap(entries);
  // Jacobi-preconditioned conjugate gradients, stopped at ‖r‖ ≤ 1e-10 ‖b‖
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> solver;
  solver.setMaxIterations(200);
  solver.setTolerance(1e-10);
  solver.compute(A);
  const Eigen::VectorXd x = rhs.squaredNorm() > 0 ? Eigen::VectorXd(solver.solve(rhs)) : Eigen::VectorXd(rhs);
  for (std::size_t v = 0; v < nv; ++v)
    if (idx[v] != std::uint32_t(-1)) {
      const double y = x[Eigen::Index(idx[v])];
      t[v] = std::isfinite(y) ? std::max(-cap[v], std::min(cap[v], y)) : 0.0;
    }
  return t;
}

} // namespace fusion
} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
