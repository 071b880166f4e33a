// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Icosahedral_hierarchy.h
/// \ingroup PkgSphericalWaveletHierarchy
/// \brief The subdivided icosahedron with subdivision connectivity (paper §3.2,
/// Figs 1–2; DESIGN §2): levels 0..J stored as flat arrays.
///
/// Indexing (the one every other part of the package relies on):
/// - level j has F_j = 20·4^j facets, V_j = 10·4^j + 2 vertices, E_j = 30·4^j edges;
/// - facet k of level j has the children 4k+0 … 4k+3 at level j+1; child 0 is the
///   center child (m_ab, m_bc, m_ca); child 1+i is the corner child at vertex i:
///   (a, m_ab, m_ca), (b, m_bc, m_ab), (c, m_ca, m_bc) — every child counter-clockwise
///   seen from outside, corner first, so the rule is the same for every corner;
/// - the vertices of level j are a prefix of those of level j+1; each edge midpoint
///   is created once, projected on the unit sphere (m_ab = (a+b)/|a+b|);
/// - edge e of facet (v0, v1, v2) is (v_e, v_{e+1 mod 3}); `neighbors(j,k)[e]` is
///   the facet across it.
#ifndef CGAL_SPHERICAL_WAVELET_ICOSAHEDRAL_HIERARCHY_H
#define CGAL_SPHERICAL_WAVELET_ICOSAHEDRAL_HIERARCHY_H

#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/Spherical_wavelet/internal/memory.h>
#include <CGAL/Spherical_wavelet/parameters.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletHierarchy
 *  @{ */

/// Largest level the 32-bit facet indices can address (20·4^13 < 2^32).
constexpr int maximum_supported_level = 13;

/// F_j = 20·4^j.
constexpr std::size_t number_of_facets(int level) { return std::size_t(20) << (2 * level); }
/// V_j = 10·4^j + 2.
constexpr std::size_t number_of_vertices(int level) { return (std::size_t(10) << (2 * level)) + 2; }
/// E_j = 30·4^j.
constexpr std::size_t number_of_edges(int level) { return std::size_t(30) << (2 * level); }

/// Vertex → incident facets of one level, in compressed rows (CSR), each row
/// counter-clockwise seen from outside. The 12 original vertices have 5 facets,
/// all others 6.
struct Vertex_facets {
  std::vector<std::uint64_t> offsets; ///< size V_j + 1
  std::vector<std::uint32_t> facets;  ///< size 3·F_j
  /// Number of facets around vertex v: 5 for v < 12, else 6.
  std::size_t valence(std::size_t v) const { return std::size_t(offsets[v + 1] - offsets[v]); }
  /// First facet of vertex v's row (the lowest-index incident facet).
  const std::uint32_t* begin(std::size_t v) const { return facets.data() + offsets[v]; }
  /// Past the last facet of vertex v's row.
  const std::uint32_t* end(std::size_t v) const { return facets.data() + offsets[v + 1]; }
};

namespace internal {
/// Moves the corners (a, b, c) of a facet down its path to those of facet k of
/// `level` below it, with the hierarchy's child numbering (children: 0 = (m_ab,
/// m_bc, m_ca), 1 + i = (v_i, m_{i,i+1}, m_{i-1,i})) and `mid(p, q)` the midpoint
/// rule of the caller's arithmetic: a deep facet's corners without building its level.
template <class V, class Midpoint>
void descend_to_facet(V& a, V& b, V& c, int level, std::size_t k, const Midpoint& mid) {
  for (int d = level - 1; d >= 0; --d) {
    const V mab = mid(a, b), mbc = mid(b, c), mca = mid(c, a);
    switch ((k >> (2 * d)) & 3u) {
    case 0: a = mab; b = mbc; c = mca; break;
    case 1: b = mab; c = mca; break;
    case 2: a = b; b = mbc; c = mab; break;
    default: a = c; b = mca; c = mbc; break;
    }
  }
}
} // namespace internal

/// \brief Levels 0..J of the subdivided icosahedron on the unit sphere.
///
/// Memory: about 24·V_J + 24·Σ_j F_j bytes (≈ 0.9 GiB at J = 10). The
/// constructor checks the need against a limit first and throws
/// `Memory_limit_exceeded` naming the bytes needed.
class Icosahedral_hierarchy {
public:
  using Vertex = std::array<double, 3>;        ///< a point of the unit sphere
  using Facet = std::array<std::uint32_t, 3>;  ///< 3 vertex indices, counter-clockwise seen from outside
  using Neighbors = std::array<std::uint32_t, 3>; ///< facet across edge e = (v_e, v_{e+1 mod 3})

  /// Builds levels 0..`max_level`.
  /// \param max_level J, in [0, `maximum_supported_level`]
  /// \param np an optional sequence of named parameters among the ones listed below
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{memory_limit}
  ///     \cgalParamDescription{bytes the levels may take at most}
  ///     \cgalParamType{`std::uint64_t`}
  ///     \cgalParamDefault{0: the memory the machine has available now}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \throws Invalid_input if J is out of range; Memory_limit_exceeded if the
  ///        levels would not fit.
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Icosahedral_hierarchy(int max_level, const NamedParameters& np = parameters::default_values()) {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    if (max_level < 0 || max_level > maximum_supported_level)
      throw Invalid_input("Icosahedral_hierarchy: level " + std::to_string(max_level) +
                          " is outside [0, " + std::to_string(maximum_supported_level) + "]");
    const std::uint64_t limit =
        choose_parameter(get_parameter(np, internal_np::memory_limit), std::uint64_t(0));
    internal::check_memory(memory_needed(max_level), limit,
                           "icosahedral hierarchy to level " + std::to_string(max_level));
    build(max_level);
  }

  /// Bytes the constructor allocates for levels 0..J.
  static std::uint64_t memory_needed(int max_level) {
    std::uint64_t f = 0;
    for (int j = 0; j <= max_level; ++j) f += number_of_facets(j);
    // facets + neighbors per facet, vertices, a transient midpoint table of the last step
    return f * (sizeof(Facet) + sizeof(Neighbors)) + number_of_vertices(max_level) * sizeof(Vertex) +
           (max_level > 0 ? number_of_facets(max_level - 1) * 3 * sizeof(std::uint32_t) : 0);
  }

  /// J, the finest level built.
  int max_level() const { return int(facets_.size()) - 1; }

  /// All vertices of level J; those of level j are the first V_j.
  const std::vector<Vertex>& vertices() const { return vertices_; }
  /// Vertex v (of every level ≥ the one that created it).
  const Vertex& vertex(std::size_t v) const { return vertices_[v]; }

  /// The F_level facets of `level`, in hierarchical order.
  const std::vector<Facet>& facets(int level) const { return facets_[level]; }
  /// Facet k of `level`.
  const Facet& facet(int level, std::size_t k) const { return facets_[level][k]; }
  /// Edge-neighbors of every facet of `level`.
  const std::vector<Neighbors>& neighbors(int level) const { return neighbors_[level]; }
  /// Edge-neighbors of facet k of `level`: `[e]` is across edge (v_e, v_{e+1 mod 3}).
  const Neighbors& neighbors(int level, std::size_t k) const { return neighbors_[level][k]; }

  /// Parent (level j−1) of facet k of level j: k / 4.
  static std::size_t parent(std::size_t k) { return k >> 2; }
  /// Child l (0 = center, 1 + i = corner at vertex i) of facet k: 4k + l.
  static std::size_t child(std::size_t k, int l) { return 4 * k + std::size_t(l); }

  /// (p + q)/|p + q| in doubles, exactly as the hierarchy computes each vertex of
  /// level j + 1 from an edge (p, q) of level j.
  static Vertex normalized_midpoint(const Vertex& p, const Vertex& q) {
    const double m[3] = {p[0] + q[0], p[1] + q[1], p[2] + q[2]};
    const double n = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    return {m[0] / n, m[1] / n, m[2] / n};
  }

  /// Unit direction of facet k of level j: the normalised centroid of its corners
  /// (the node of the geodesic dome, DESIGN §2).
  Vertex facet_direction(int level, std::size_t k) const {
    const Facet& f = facets_[level][k];
    Vertex d{0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) d[c] += vertices_[f[i]][c];
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    return {d[0] / n, d[1] / n, d[2] / n};
  }

  /// Vertex → incident facets of level j, counter-clockwise (built on demand:
  /// 4·(V_j + 1)·2 + 12·F_j bytes).
  Vertex_facets vertex_facets(int level) const {
    const std::size_t nv = number_of_vertices(level), nf = number_of_facets(level);
    Vertex_facets vf;
    vf.offsets.resize(nv + 1);
    vf.offsets[0] = 0;
    for (std::size_t v = 0; v < nv; ++v) vf.offsets[v + 1] = vf.offsets[v] + (v < 12 ? 5 : 6);
    vf.facets.assign(3 * nf, 0);
    // one incident facet and the corner index per vertex, then walk counter-clockwise
    std::vector<std::uint32_t> first(nv, UINT32_MAX);
    const std::vector<Facet>& F = facets_[level];
    const std::vector<Neighbors>& N = neighbors_[level];
    for (std::size_t k = 0; k < nf; ++k)
      for (int i = 0; i < 3; ++i)
        if (first[F[k][i]] == UINT32_MAX) first[F[k][i]] = std::uint32_t(k);
    for (std::size_t v = 0; v < nv; ++v) {
      std::uint32_t f = first[v];
      for (std::uint64_t s = vf.offsets[v]; s < vf.offsets[v + 1]; ++s) {
        vf.facets[s] = f;
        // facet (v, x, y) counter-clockwise: the next facet around v shares (y, v),
        // which is edge (i+2) mod 3 of f when v is corner i
        int i = corner_of(F[f], std::uint32_t(v));
        f = N[f][(i + 2) % 3];
      }
    }
    return vf;
  }

  /// Index (0..2) of vertex v in facet f, -1 if absent.
  static int corner_of(const Facet& f, std::uint32_t v) {
    return f[0] == v ? 0 : f[1] == v ? 1 : f[2] == v ? 2 : -1;
  }

  /// Edge index (0..2) of facet f (at `level`) whose neighbor is g.
  int edge_towards(int level, std::size_t f, std::size_t g) const {
    const Neighbors& n = neighbors_[level][f];
    return n[0] == g ? 0 : n[1] == g ? 1 : n[2] == g ? 2 : -1;
  }

private:
  void build(int J) {
    build_level0();
    for (int j = 0; j < J; ++j) subdivide(j);
  }

  void build_level0() {
    // Regular icosahedron: (0, ±1, ±φ) and cyclic permutations, normalised.
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    const double raw[12][3] = {{-1, phi, 0},  {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0},
                               {0, -1, phi},  {0, 1, phi},  {0, -1, -phi}, {0, 1, -phi},
                               {phi, 0, -1},  {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
    vertices_.clear();
    vertices_.reserve(number_of_vertices(int(0)));
    for (auto& r : raw) {
      const double n = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      vertices_.push_back({r[0] / n, r[1] / n, r[2] / n});
    }
    static const std::uint32_t tri[20][3] = {
        {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    facets_.assign(1, std::vector<Facet>(20));
    for (int k = 0; k < 20; ++k) {
      Facet f{tri[k][0], tri[k][1], tri[k][2]};
      // enforce outward orientation: (b-a)x(c-a) · a > 0
      if (orientation(f) < 0) std::swap(f[1], f[2]);
      facets_[0][k] = f;
    }
    neighbors_.assign(1, std::vector<Neighbors>(20));
    for (int k = 0; k < 20; ++k)
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = facets_[0][k][e], b = facets_[0][k][(e + 1) % 3];
        for (int g = 0; g < 20; ++g) {
          const Facet& h = facets_[0][g];
          for (int e2 = 0; e2 < 3; ++e2)
            if (h[e2] == b && h[(e2 + 1) % 3] == a) neighbors_[0][k][e] = std::uint32_t(g);
        }
      }
  }

  double orientation(const Facet& f) const {
    const Vertex &a = vertices_[f[0]], &b = vertices_[f[1]], &c = vertices_[f[2]];
    return internal::dot(internal::cross(internal::sub(b, a), internal::sub(c, a)), a);
  }

  std::uint32_t midpoint(std::uint32_t a, std::uint32_t b) {
    vertices_.push_back(normalized_midpoint(vertices_[a], vertices_[b]));
    return std::uint32_t(vertices_.size() - 1);
  }

  void subdivide(int j) {
    const std::size_t nf = number_of_facets(j);
    const std::vector<Facet>& F = facets_[j];
    const std::vector<Neighbors>& N = neighbors_[j];
    vertices_.reserve(number_of_vertices(j + 1));
    // mid[3k+e]: the midpoint of edge e of facet k, created by the lower-index facet
    std::vector<std::uint32_t> mid(3 * nf);
    for (std::size_t k = 0; k < nf; ++k)
      for (int e = 0; e < 3; ++e) {
        const std::size_t g = N[k][e];
        if (g > k) mid[3 * k + e] = midpoint(F[k][e], F[k][(e + 1) % 3]);
        else mid[3 * k + e] = mid[3 * g + edge_towards(j, g, k)];
      }
    std::vector<Facet> CF(4 * nf);
    std::vector<Neighbors> CN(4 * nf);
    for (std::size_t k = 0; k < nf; ++k) {
      const Facet& f = F[k];
      const std::uint32_t m[3] = {mid[3 * k], mid[3 * k + 1], mid[3 * k + 2]}; // m_ab, m_bc, m_ca
      const std::uint32_t c0 = std::uint32_t(4 * k);
      CF[c0] = {m[0], m[1], m[2]};
      // corner child at vertex i: (v_i, m_{i,i+1}, m_{i-1,i})
      for (int i = 0; i < 3; ++i) CF[c0 + 1 + i] = {f[i], m[i], m[(i + 2) % 3]};
      // center child: edge i = (m_i, m_{i+1}) is edge 1 of the corner child at vertex i+1
      for (int i = 0; i < 3; ++i) CN[c0][i] = c0 + 1 + std::uint32_t((i + 1) % 3);
      for (int i = 0; i < 3; ++i) CN[c0 + 1 + i][1] = c0;
      // outer edges: corner child at v_i has its edge 0 on parent edge i, edge 2 on parent edge i-1.
      for (int e = 0; e < 3; ++e) {
        const std::size_t g = N[k][e];
        const int e2 = edge_towards(j, g, k); // g's edge e2 = (v_{e+1}, v_e)
        // our corner at v_e (edge 0) meets g's corner at its vertex e2+1 (that child's edge 2)
        CN[c0 + 1 + e][0] = std::uint32_t(4 * g + 1 + (e2 + 1) % 3);
        // our corner at v_{e+1} (edge 2) meets g's corner at its vertex e2 (edge 0)
        CN[c0 + 1 + (e + 1) % 3][2] = std::uint32_t(4 * g + 1 + e2);
      }
    }
    facets_.push_back(std::move(CF));
    neighbors_.push_back(std::move(CN));
  }

  std::vector<Vertex> vertices_;
  std::vector<std::vector<Facet>> facets_;
  std::vector<std::vector<Neighbors>> neighbors_;
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
