// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file internal/spherical_parameterization.h
/// \brief A fold-free map of a closed genus-0 triangle mesh onto the unit sphere
/// that spreads the mesh's area evenly, and the resampling of the mesh at the
/// facet directions of the icosahedral hierarchy (wrap_start.h).
///
/// The map: a Tutte embedding in the plane with one face as the outer triangle
/// (fold-free for a 3-connected planar graph), lifted to the sphere by the
/// inverse stereographic projection; a Möbius transform of the sphere puts the
/// center of mass of the mesh's area at the origin; then Gauss–Seidel descent on
/// the area distortion E = Σ_f t_f² / s_f (t_f, s_f: the face's share of the
/// mesh's and of the sphere's area) with a small pull towards the neighbors'
/// mean, where a move that would turn a face over is halved until it does not.
/// Every `flow_every` sweeps a global move joins in (`Area_flow`): the whole map
/// flows along the gradient of a potential whose Laplacian is the area each part
/// lacks, so that a limb's cap widens at once instead of one ring of its rim at a
/// time. A protrusion that Tutte squeezes into a tiny cap (a limb, an ear) grows
/// back to its share of the sphere, so that nodes of the hierarchy land on it.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_SPHERICAL_PARAMETERIZATION_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_SPHERICAL_PARAMETERIZATION_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/cloud_searcher.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/number_type_config.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// A closed, consistently oriented triangle mesh as plain arrays.
struct Closed_mesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> faces;
};

/// Direction of the centroid of (a, b, c).
inline V3 centroid_direction(const V3& a, const V3& b, const V3& c) {
  return unit({a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]});
}

/// Face adjacency of a closed mesh: `across[f][i]` is the face across edge
/// (i, i+1) of face f. Throws Invalid_input unless every edge has exactly one
/// opposite half-edge (closed, manifold, consistently oriented) and χ = 2.
inline std::vector<std::array<std::size_t, 3>> closed_genus0_adjacency(const Closed_mesh& m) {
  const std::size_t nv = m.points.size(), nf = m.faces.size();
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> half;
  for (std::size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const std::size_t a = m.faces[f][std::size_t(i)], b = m.faces[f][std::size_t((i + 1) % 3)];
      if (a >= nv || b >= nv || a == b || !half.emplace(std::make_pair(a, b), f).second)
        throw Invalid_input("spherical parameterization: the mesh is not a manifold triangle mesh");
    }
  std::vector<std::array<std::size_t, 3>> across(nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const auto it = half.find({m.faces[f][std::size_t((i + 1) % 3)], m.faces[f][std::size_t(i)]});
      if (it == half.end()) throw Invalid_input("spherical parameterization: the mesh is not closed");
      across[f][std::size_t(i)] = it->second;
    }
  const long chi = long(nv) - long(half.size() / 2) + long(nf);
  if (chi != 2 || nf < 4)
    throw Invalid_input("spherical parameterization: the mesh is not of genus 0 (Euler characteristic " +
                        std::to_string(chi) + ")");
  return across;
}

/// The connected components of a mesh (vertices joined by its faces).
struct Mesh_components {
  std::vector<std::size_t> of_vertex;    ///< component of each vertex, 0, 1, … in the order of their first vertex
  std::vector<std::size_t> first_vertex; ///< the first vertex of each component
  std::vector<double> area;              ///< the area of each component's faces
};

inline Mesh_components mesh_components(const Closed_mesh& m) {
  std::vector<std::size_t> parent(m.points.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  const auto root = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& f : m.faces)
    for (int i = 1; i < 3; ++i) parent[root(f[std::size_t(i)])] = root(f[0]);
  constexpr std::size_t none = std::size_t(-1);
  std::vector<std::size_t> id(parent.size(), none);
  Mesh_components c;
  c.of_vertex.assign(parent.size(), 0);
  for (std::size_t i = 0; i < parent.size(); ++i) {
    std::size_t& r = id[root(i)];
    if (r == none) r = c.first_vertex.size(), c.first_vertex.push_back(i);
    c.of_vertex[i] = r;
  }
  c.area.assign(c.first_vertex.size(), 0.0);
  for (const auto& f : m.faces) c.area[c.of_vertex[f[0]]] += triangle_area(m.points[f[0]], m.points[f[1]], m.points[f[2]]);
  return c;
}

/// Component `which` of `m` alone, its vertices renumbered in their order in `m`.
inline Closed_mesh mesh_component(const Closed_mesh& m, const Mesh_components& c, std::size_t which) {
  Closed_mesh out;
  std::vector<std::size_t> index(m.points.size(), 0);
  for (std::size_t i = 0; i < m.points.size(); ++i)
    if (c.of_vertex[i] == which) index[i] = out.points.size(), out.points.push_back(m.points[i]);
  for (const auto& f : m.faces)
    if (c.of_vertex[f[0]] == which) out.faces.push_back({index[f[0]], index[f[1]], index[f[2]]});
  return out;
}

/// Whether p is inside the closed mesh m: the parity of the crossings of a ray
/// from p, in a direction no axis-aligned or diagonal geometry lines up with, so
/// that a ray through an edge or a vertex is as unlikely as it can be.
inline bool inside_closed_mesh(const Closed_mesh& m, const V3& p) {
  const V3 d = unit({0.5773502691896257, 0.6215340526467102, 0.5295794398405181});
  std::size_t crossings = 0;
  for (const auto& f : m.faces) { // Möller–Trumbore
    const V3 &a = m.points[f[0]], &b = m.points[f[1]], &c = m.points[f[2]];
    const V3 e1 = sub(b, a), e2 = sub(c, a), q = cross(d, e2);
    const double dt = dot(e1, q);
    if (dt == 0) continue;
    const V3 t = sub(p, a);
    const double u = dot(t, q) / dt;
    if (u < 0 || u > 1) continue;
    const V3 r = cross(t, e1);
    const double v = dot(d, r) / dt;
    if (v < 0 || u + v > 1) continue;
    crossings += dot(e2, r) / dt > 0;
  }
  return crossings % 2 == 1;
}

/// E = Σ_f t_f² / s_f of the map S (t_f: the face's share of the mesh's area,
/// normalised to 1; s_f: its share of the sphere's, the map's triangles taken
/// flat); 1 when every face keeps its share. `q` receives the faces' areas on the
/// sphere.
inline double area_distortion(const std::vector<std::array<std::size_t, 3>>& F, const std::vector<double>& t,
                              const std::vector<V3>& S, std::vector<double>& q) {
  q.resize(F.size());
  double total = 0;
  for (std::size_t f = 0; f < F.size(); ++f) total += q[f] = triangle_area(S[F[f][0]], S[F[f][1]], S[F[f][2]]);
  double E = 0;
  for (std::size_t f = 0; f < F.size(); ++f) E += t[f] * t[f] / (q[f] / total);
  return E;
}

/// A global move of the spherical map towards equal area (a discrete Moser flow):
/// b_v, the area the faces of vertex v lack (a third of each face's target minus
/// its area, at most doubling and at least halving it), is the source of a
/// potential φ, −Δφ = −b with the cotangent Laplacian of the map's triangles, and
/// the vertices move along ∇φ, which carries area from where it is in excess to
/// where it lacks. The local descent moves one vertex at a time: a region whose
/// faces are all too small (a limb's cap) grows only from its rim, ring by ring.
/// The matrix's pattern, and so its ordering and symbolic factorisation, is that
/// of the mesh and is computed once.
class Area_flow {
public:
  Area_flow(const std::vector<std::array<std::size_t, 3>>& F, std::size_t nv)
      : F_(F), nv_(nv), first_(nv + 1, 0), L_(Eigen::Index(nv), Eigen::Index(nv)) {
    std::vector<Eigen::Triplet<double>> T;
    T.reserve(F.size() * 6 + nv);
    for (std::size_t v = 0; v < nv; ++v) T.emplace_back(Eigen::Index(v), Eigen::Index(v), 1.0);
    for (const auto& f : F)
      for (int i = 0; i < 3; ++i) {
        const auto j = Eigen::Index(f[std::size_t((i + 1) % 3)]), k = Eigen::Index(f[std::size_t((i + 2) % 3)]);
        T.emplace_back(j, k, 1.0), T.emplace_back(k, j, 1.0);
      }
    L_.setFromTriplets(T.begin(), T.end());
    L_.makeCompressed();
    const auto slot = [&](std::size_t a, std::size_t b) {
      return std::size_t(&L_.coeffRef(Eigen::Index(a), Eigen::Index(b)) - L_.valuePtr());
    };
    diagonal_.resize(nv);
    for (std::size_t v = 0; v < nv; ++v) diagonal_[v] = slot(v, v);
    off_.resize(F.size());
    for (std::size_t f = 0; f < F.size(); ++f)
      for (int i = 0; i < 3; ++i) {
        const std::size_t j = F[f][std::size_t((i + 1) % 3)], k = F[f][std::size_t((i + 2) % 3)];
        off_[f][std::size_t(i)] = {slot(j, k), slot(k, j)};
      }
    solver_.analyzePattern(L_);
    for (const auto& f : F)
      for (std::size_t v : f) ++first_[v + 1];
    for (std::size_t v = 0; v < nv; ++v) first_[v + 1] += first_[v];
    faces_of_.resize(first_[nv]);
    std::vector<std::size_t> at(first_.begin(), first_.end() - 1);
    for (std::size_t f = 0; f < F.size(); ++f)
      for (std::size_t v : F[f]) faces_of_[at[v]++] = f;
  }

  /// One move of S (unit vectors, fold-free) that lowers E (`area_distortion`)
  /// from `E`, which it updates; `q` holds the faces' areas on the sphere and is
  /// kept current. Returns false, with S unchanged, when no step along the flow,
  /// halved up to `flow_tries` times, lowers E without turning a face over.
  bool step(const std::vector<double>& t, std::vector<V3>& S, std::vector<double>& q, double& E) {
    const std::size_t nv = nv_, nf = F_.size();
    double Q = 0;
    for (double x : q) Q += x;
    std::vector<double> b(nv, 0.0), area(nv, 0.0);
    double* value = L_.valuePtr();
    std::fill(value, value + L_.nonZeros(), 0.0);
    for (std::size_t f = 0; f < nf; ++f) {
      const double lack = std::max(-0.5 * q[f], std::min(q[f], t[f] * Q - q[f]));
      for (std::size_t v : F_[f]) b[v] += lack / 3, area[v] += q[f] / 3;
      for (int i = 0; i < 3; ++i) { // the cotangent at corner i weighs the opposite edge
        const V3& a = S[F_[f][std::size_t(i)]];
        const V3 e1 = sub(S[F_[f][std::size_t((i + 1) % 3)]], a), e2 = sub(S[F_[f][std::size_t((i + 2) % 3)]], a);
        const double cr = norm(cross(e1, e2));
        // clamped positive: an M-matrix, whatever the triangles' angles
        const double w = 0.5 * std::max(1e-3, std::min(1e3, cr > 0 ? dot(e1, e2) / cr : 0.0));
        const std::size_t j = F_[f][std::size_t((i + 1) % 3)], k = F_[f][std::size_t((i + 2) % 3)];
        value[off_[f][std::size_t(i)][0]] -= w, value[off_[f][std::size_t(i)][1]] -= w;
        value[diagonal_[j]] += w, value[diagonal_[k]] += w;
      }
    }
    double excess = 0; // rounding, and the clamps: Σ b = 0 is the equation's condition
    for (double x : b) excess += x;
    Eigen::VectorXd rhs(static_cast<Eigen::Index>(nv));
    for (std::size_t v = 0; v < nv; ++v) {
      value[diagonal_[v]] += 1e-8 * area[v]; // −Δ's kernel, the constants, removed
      rhs[Eigen::Index(v)] = -(b[v] - excess * area[v] / Q);
    }
    solver_.factorize(L_);
    if (solver_.info() != Eigen::Success) return false;
    const Eigen::VectorXd phi = solver_.solve(rhs);
    // ∇φ per face, averaged on each vertex by area, tangent to the sphere
    std::vector<V3> velocity(nv, V3{0, 0, 0});
    std::vector<double> weight(nv, 0.0);
    for (std::size_t f = 0; f < nf; ++f) {
      const V3& a = S[F_[f][0]];
      const V3 n = cross(sub(S[F_[f][1]], a), sub(S[F_[f][2]], a));
      const double nn = norm(n);
      if (!(nn > 0)) continue;
      V3 g{0, 0, 0};
      for (int i = 0; i < 3; ++i) {
        const V3 r = cross(n, sub(S[F_[f][std::size_t((i + 2) % 3)]], S[F_[f][std::size_t((i + 1) % 3)]]));
        for (int c = 0; c < 3; ++c) g[std::size_t(c)] += phi[Eigen::Index(F_[f][std::size_t(i)])] * r[std::size_t(c)] / (nn * nn);
      }
      for (std::size_t v : F_[f]) {
        for (int c = 0; c < 3; ++c) velocity[v][std::size_t(c)] += 0.5 * nn * g[std::size_t(c)];
        weight[v] += 0.5 * nn;
      }
    }
    for (std::size_t v = 0; v < nv; ++v) {
      if (!(weight[v] > 0)) continue;
      for (auto& x : velocity[v]) x /= weight[v];
      const double radial = dot(velocity[v], S[v]);
      for (int c = 0; c < 3; ++c) velocity[v][std::size_t(c)] -= radial * S[v][std::size_t(c)];
    }
    std::vector<V3> next(nv);
    std::vector<double> nq, scale(nv);
    std::vector<std::size_t> moved, folded;
    std::vector<char> mark(nv);
    double tau = 1.0;
    const auto place = [&](std::size_t v) {
      const double st = tau * scale[v];
      next[v] = unit({S[v][0] + st * velocity[v][0], S[v][1] + st * velocity[v][1], S[v][2] + st * velocity[v][2]});
    };
    const auto turned = [&](std::size_t f) { return !(det(next[F_[f][0]], next[F_[f][1]], next[F_[f][2]]) > 0); };
    for (int tries = 0; tries < flow_tries; ++tries, tau *= 0.5) {
      // the vertices of a face the move turns over move half as far, and after
      // `flow_halvings` rounds not at all: only their faces are checked again
      std::fill(scale.begin(), scale.end(), 1.0);
      for (std::size_t v = 0; v < nv; ++v) place(v);
      folded.clear();
      for (std::size_t f = 0; f < nf; ++f)
        if (turned(f)) folded.push_back(f);
      for (int round = 0; !folded.empty(); ++round) {
        moved.clear();
        for (std::size_t f : folded)
          for (std::size_t v : F_[f])
            if (!mark[v] && scale[v] > 0) mark[v] = 1, moved.push_back(v);
        if (moved.empty()) break; // a face turned with its vertices unmoved (S's own, or a NaN flow): no step
        for (std::size_t v : moved) {
          mark[v] = 0;
          scale[v] = round < flow_halvings ? 0.5 * scale[v] : 0.0;
          place(v);
        }
        folded.clear();
        for (std::size_t v : moved)
          for (std::size_t k = first_[v]; k < first_[v + 1]; ++k)
            if (turned(faces_of_[k])) folded.push_back(faces_of_[k]);
        std::sort(folded.begin(), folded.end());
        folded.erase(std::unique(folded.begin(), folded.end()), folded.end());
      }
      if (!folded.empty()) continue;
      const double En = area_distortion(F_, t, next, nq);
      if (En < E) {
        E = En;
        S.swap(next);
        q.swap(nq);
        return true;
      }
    }
    return false;
  }

  /// Steps tried along one flow, each half the previous one.
  static constexpr int flow_tries = 4;
  /// Rounds in which a vertex of a turned face has its move halved, before it stays.
  static constexpr int flow_halvings = 3;

private:
  const std::vector<std::array<std::size_t, 3>>& F_;
  std::size_t nv_;
  std::vector<std::size_t> first_, faces_of_; // the faces of each vertex (CSR)
  std::vector<std::size_t> diagonal_;
  std::vector<std::array<std::array<std::size_t, 2>, 3>> off_;
  Eigen::SparseMatrix<double> L_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

/// The descent ends when this many sweeps in a row have not lowered the area
/// distortion E below `descent_gain` of its lowest so far: E then wanders on a
/// plateau (the Gauss–Seidel moves at a fixed step overshoot).
constexpr int descent_patience = 100;
/// See `descent_patience`.
constexpr double descent_gain = 0.99;

/// Sweeps of the descent between two moves of `Area_flow`.
constexpr int default_flow_every = 25;
/// The flow stops after this many of its moves in a row found no step that lowers
/// the distortion: on CGAL's dino, the moves past that point made the fit a fifth
/// slower for a smaller gain.
constexpr int flow_refusals = 2;

/// Unit-sphere positions of the mesh's vertices (see the file's comment); at
/// most `descent_iterations` sweeps of area-distortion descent (`descent_patience`),
/// with a move of `Area_flow` every `flow_every` sweeps (0: none).
inline std::vector<std::array<double, 3>> parameterize_on_sphere(const Closed_mesh& m, int descent_iterations = 600,
                                                                 int flow_every = default_flow_every) {
  closed_genus0_adjacency(m);
  const std::size_t nv = m.points.size(), nf = m.faces.size();
  const auto& F = m.faces;
  std::vector<std::vector<std::size_t>> vf(nv), nb(nv);
  for (std::size_t f = 0; f < nf; ++f)
    for (std::size_t i = 0; i < 3; ++i) {
      vf[F[f][i]].push_back(f);
      nb[F[f][i]].push_back(F[f][(i + 1) % 3]);
    }
  std::vector<double> t(nf);
  double total = 0;
  for (std::size_t f = 0; f < nf; ++f) total += t[f] = triangle_area(m.points[F[f][0]], m.points[F[f][1]], m.points[F[f][2]]);
  if (!(total > 0)) throw Invalid_input("spherical parameterization: the mesh has no area");
  for (auto& x : t) x /= total;

  // Tutte embedding, face 0 outside: uniform weights, a sparse SPD system
  std::vector<std::ptrdiff_t> idx(nv, -1);
  std::ptrdiff_t ni = 0;
  const auto corner = [&](std::size_t v) { return v == F[0][0] ? 0 : v == F[0][1] ? 1 : v == F[0][2] ? 2 : -1; };
  for (std::size_t v = 0; v < nv; ++v)
    if (corner(v) < 0) idx[v] = ni++;
  double bu[3], bv[3];
  for (int i = 0; i < 3; ++i) bu[i] = std::cos(2 * CGAL_PI * i / 3), bv[i] = -std::sin(2 * CGAL_PI * i / 3);
  std::vector<Eigen::Triplet<double>> T;
  Eigen::VectorXd ru = Eigen::VectorXd::Zero(ni), rv = Eigen::VectorXd::Zero(ni);
  for (std::size_t v = 0; v < nv; ++v) {
    if (idx[v] < 0) continue;
    T.emplace_back(idx[v], idx[v], double(nb[v].size()));
    for (std::size_t u : nb[v]) {
      if (idx[u] >= 0)
        T.emplace_back(idx[v], idx[u], -1.0);
      else
        ru[idx[v]] += bu[corner(u)], rv[idx[v]] += bv[corner(u)];
    }
  }
  Eigen::SparseMatrix<double> L(ni, ni);
  L.setFromTriplets(T.begin(), T.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
  if (solver.info() != Eigen::Success) throw Invalid_input("spherical parameterization: Tutte system not solvable");
  const Eigen::VectorXd U = solver.solve(ru), W = solver.solve(rv);
  std::vector<V3> S(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const double u = idx[v] >= 0 ? U[idx[v]] : bu[corner(v)], w = idx[v] >= 0 ? W[idx[v]] : bv[corner(v)];
    const double r2 = u * u + w * w; // inverse stereographic projection
    S[v] = {2 * u / (r2 + 1), 2 * w / (r2 + 1), (r2 - 1) / (r2 + 1)};
  }
  std::size_t negative = 0;
  for (std::size_t f = 0; f < nf; ++f) negative += det(S[F[f][0]], S[F[f][1]], S[F[f][2]]) < 0;
  if (2 * negative > nf)
    for (auto& s : S) s[2] = -s[2]; // the mesh's orientation, outward on the sphere

  // Möbius transform x ↦ ((1−|a|²)(x−a) − |x−a|² a) / |x−a|², which sends a to the
  // origin, repeated until the mesh's area has its center of mass there
  for (int it = 0; it < 200; ++it) {
    V3 a{0, 0, 0};
    for (std::size_t f = 0; f < nf; ++f) {
      const V3 c = centroid_direction(S[F[f][0]], S[F[f][1]], S[F[f][2]]);
      for (int i = 0; i < 3; ++i) a[std::size_t(i)] += t[f] * c[std::size_t(i)];
    }
    const double a2 = dot(a, a);
    if (a2 < 1e-12) break;
    for (auto& x : S) {
      const V3 d = sub(x, a);
      const double d2 = dot(d, d);
      if (!(d2 > 0)) continue;
      x = unit({((1 - a2) * d[0] - d2 * a[0]) / d2, ((1 - a2) * d[1] - d2 * a[1]) / d2,
                ((1 - a2) * d[2] - d2 * a[2]) / d2});
    }
  }

  // descent on E = Σ t_f² / s_f: each vertex moves along the area gradients of
  // its faces weighted by (t_f / s_f)², i.e. it grows its squeezed faces
  std::vector<double> q(nf);
  // the area step and the sweeps that gave the closest fits for the time on the
  // fitting suite (benchmark/bench_fit_suite); at 1.0 the faces' areas oscillate
  const double area_step = 0.6, shape_step = 0.1;
  // Per vertex, flat: its faces (their index and their other two vertices in
  // turn), and its neighbors; the sweeps read only these.
  struct Corner {
    std::size_t f, b, c; // face f = (v, b, c) in its turn
  };
  std::vector<std::size_t> first(nv + 1, 0);
  for (std::size_t v = 0; v < nv; ++v) first[v + 1] = first[v] + vf[v].size();
  std::vector<Corner> corners(first[nv]);
  std::vector<std::size_t> around(first[nv]);
  for (std::size_t v = 0; v < nv; ++v) {
    for (std::size_t k = 0; k < vf[v].size(); ++k) {
      const std::size_t f = vf[v][k];
      const std::size_t i = F[f][0] == v ? 0 : F[f][1] == v ? 1 : 2;
      corners[first[v] + k] = {f, F[f][(i + 1) % 3], F[f][(i + 2) % 3]};
    }
    for (std::size_t k = 0; k < nb[v].size(); ++k) around[first[v] + k] = nb[v][k];
  }
  double lowest = std::numeric_limits<double>::infinity();
  std::unique_ptr<Area_flow> flow;
  int refused = 0;
  for (int it = 0, since = 0; it < descent_iterations; ++it) {
    if (flow_every > 0 && it % flow_every == flow_every - 1) {
      if (!flow) flow.reset(new Area_flow(F, nv));
      double Ef = area_distortion(F, t, S, q);
      if (flow->step(t, S, q, Ef))
        refused = 0;
      else if (++refused >= flow_refusals)
        flow_every = 0; // the descent alone from here: more flows would cost time for little
    }
    double sphere_total = 0;
    for (std::size_t f = 0; f < nf; ++f) sphere_total += q[f] = triangle_area(S[F[f][0]], S[F[f][1]], S[F[f][2]]);
    double E = 0; // of the map as this sweep starts
    for (std::size_t f = 0; f < nf; ++f) {
      const double r = t[f] / (q[f] / sphere_total);
      E += t[f] * r;
      q[f] = std::min(1e8, r * r);
    }
    if (E < descent_gain * lowest)
      lowest = E, since = 0;
    else if (++since >= descent_patience)
      break;
    for (std::size_t v = 0; v < nv; ++v) {
      const Corner* const cb = corners.data() + first[v];
      const Corner* const ce = corners.data() + first[v + 1];
      V3 g{0, 0, 0};
      double ws = 0;
      for (const Corner* k = cb; k != ce; ++k) {
        const V3 &b = S[k->b], &c = S[k->c];
        const V3 n = cross(sub(b, S[v]), sub(c, S[v]));
        const double nn = std::sqrt(dot(n, n));
        if (!(nn > 0)) continue;
        const V3 gr = cross({n[0] / nn, n[1] / nn, n[2] / nn}, sub(c, b)); // 2 × ∇_v area, away from bc
        const double qf = q[k->f];
        for (int j = 0; j < 3; ++j) g[std::size_t(j)] += qf * 0.5 * gr[std::size_t(j)];
        ws += qf;
      }
      if (!(ws > 0)) continue;
      // plus a pull towards the mean of the neighbors, which keeps the triangles'
      // shapes (area alone lets them grow long and thin, and a resampling across
      // them jumps between distant places of the mesh)
      V3 lap{0, 0, 0};
      const double degree = double(first[v + 1] - first[v]);
      for (std::size_t k = first[v]; k < first[v + 1]; ++k)
        for (int j = 0; j < 3; ++j) lap[std::size_t(j)] += S[around[k]][std::size_t(j)] / degree;
      for (int j = 0; j < 3; ++j)
        g[std::size_t(j)] = area_step * g[std::size_t(j)] / ws + shape_step * (lap[std::size_t(j)] - S[v][std::size_t(j)]);
      const double gn = dot(g, S[v]);
      for (int j = 0; j < 3; ++j) g[std::size_t(j)] -= gn * S[v][std::size_t(j)];
      const V3 old = S[v];
      for (int tries = 0; tries < 5; ++tries) {
        S[v] = unit({old[0] + g[0], old[1] + g[1], old[2] + g[2]});
        bool ok = true;
        for (const Corner* k = cb; k != ce; ++k) // the face's orientation in its own vertex order
          if (!(det(S[F[k->f][0]], S[F[k->f][1]], S[F[k->f][2]]) > 0)) {
            ok = false;
            break;
          }
        if (ok) break;
        S[v] = old;
        for (auto& x : g) x *= 0.5;
      }
    }
  }
  return S;
}

/// The mesh's point at each facet direction of `level` (hierarchical order): the
/// face of the spherical map containing the direction is found by walking from
/// the face whose center is nearest, and the point interpolated in it.
inline std::vector<Fit_point> resample_on_hierarchy(const Closed_mesh& m, const std::vector<std::array<double, 3>>& S,
                                                    const Icosahedral_hierarchy& h, int level) {
  const auto across = closed_genus0_adjacency(m);
  const auto& F = m.faces;
  std::vector<Fit_point> centers(F.size());
  for (std::size_t f = 0; f < F.size(); ++f) centers[f] = centroid_direction(S[F[f][0]], S[F[f][1]], S[F[f][2]]);
  const Cloud_searcher search = Cloud_searcher::make<false>(centers);
  std::vector<Fit_point> out(number_of_facets(level));
  for (std::size_t k = 0; k < out.size(); ++k) {
    const auto dd = h.facet_direction(level, k);
    const V3 d{dd[0], dd[1], dd[2]};
    std::size_t f = search.original(search.nearest(d));
    double l[3] = {1, 1, 1};
    // the walk ends on a containing face of a fold-free map; the step bound only
    // guards against a map that rounding has folded
    for (std::size_t s = 0; s < F.size(); ++s) {
      const V3 &a = S[F[f][0]], &b = S[F[f][1]], &c = S[F[f][2]];
      l[0] = det(d, b, c), l[1] = det(a, d, c), l[2] = det(a, b, d);
      const int worst = l[0] <= l[1] && l[0] <= l[2] ? 0 : l[1] <= l[2] ? 1 : 2;
      if (l[worst] >= 0) break;
      f = across[f][std::size_t((worst + 1) % 3)]; // beyond the edge opposite corner `worst`
    }
    for (auto& x : l) x = std::max(0.0, x);
    const double sum = l[0] + l[1] + l[2];
    Fit_point p{0, 0, 0};
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t c = 0; c < 3; ++c)
        p[c] += (sum > 0 ? l[i] / sum : 1.0 / 3) * m.points[F[f][i]][c];
    out[k] = p;
  }
  return out;
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
