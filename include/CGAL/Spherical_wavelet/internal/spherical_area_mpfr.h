// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// Spherical triangle areas of hierarchy facets in multiple precision (MPFR).
//
// The facet's vertices are recomputed from the level-0 icosahedron along the
// facet's path in the hierarchy (normalised midpoints, DESIGN §2) at `prec`
// bits, so a deep facet is evaluated without building its level.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_SPHERICAL_AREA_MPFR_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_SPHERICAL_AREA_MPFR_H

#include <mpfr.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// A 3-vector of MPFR numbers at a fixed precision.
struct Mpfr_vec3 {
  mpfr_t c[3];
  explicit Mpfr_vec3(mpfr_prec_t p) { for (auto& x : c) mpfr_init2(x, p); }
  ~Mpfr_vec3() { for (auto& x : c) mpfr_clear(x); }
  Mpfr_vec3(const Mpfr_vec3&) = delete;
  Mpfr_vec3& operator=(const Mpfr_vec3&) = delete;
  void set(const Mpfr_vec3& o) { for (int i = 0; i < 3; ++i) mpfr_set(c[i], o.c[i], MPFR_RNDN); }
};

/// Evaluates spherical areas at `prec` bits; reuses its temporaries (no
/// allocation per call). Not thread-safe: one per thread.
class Mpfr_spherical_area {
public:
  explicit Mpfr_spherical_area(mpfr_prec_t prec)
      : prec_(prec), a_(prec), b_(prec), c_(prec), m0_(prec), m1_(prec), m2_(prec), u_(prec), v_(prec), w_(prec) {
    mpfr_inits2(prec, t0_, t1_, t2_, num_, den_, nullptr);
    // Level-0 icosahedron vertices exactly as Icosahedral_hierarchy builds them,
    // (0, ±1, ±φ) and permutations normalised, but now in multiple precision.
    mpfr_t phi, n;
    mpfr_inits2(prec, phi, n, nullptr);
    mpfr_sqrt_ui(phi, 5, MPFR_RNDN);
    mpfr_add_ui(phi, phi, 1, MPFR_RNDN);
    mpfr_div_ui(phi, phi, 2, MPFR_RNDN);
    // norm = sqrt(1 + φ²)
    mpfr_sqr(n, phi, MPFR_RNDN);
    mpfr_add_ui(n, n, 1, MPFR_RNDN);
    mpfr_sqrt(n, n, MPFR_RNDN);
    static const int pattern[12][3] = {{-1, 2, 0}, {1, 2, 0},  {-1, -2, 0}, {1, -2, 0}, {0, -1, 2},  {0, 1, 2},
                                       {0, -1, -2}, {0, 1, -2}, {2, 0, -1},  {2, 0, 1},  {-2, 0, -1}, {-2, 0, 1}};
    base_.reserve(12);
    for (int v = 0; v < 12; ++v) {
      base_.emplace_back(new Mpfr_vec3(prec));
      for (int i = 0; i < 3; ++i) {
        const int p = pattern[v][i];
        if (p == 0) mpfr_set_ui(base_[v]->c[i], 0, MPFR_RNDN);
        else if (p == 1 || p == -1) mpfr_ui_div(base_[v]->c[i], 1, n, MPFR_RNDN);
        else mpfr_div(base_[v]->c[i], phi, n, MPFR_RNDN);
        if (p < 0) mpfr_neg(base_[v]->c[i], base_[v]->c[i], MPFR_RNDN);
      }
    }
    mpfr_clears(phi, n, nullptr);
  }
  ~Mpfr_spherical_area() {
    mpfr_clears(t0_, t1_, t2_, num_, den_, nullptr);
    for (auto* p : base_) delete p;
  }
  Mpfr_spherical_area(const Mpfr_spherical_area&) = delete;
  Mpfr_spherical_area& operator=(const Mpfr_spherical_area&) = delete;

  mpfr_prec_t precision() const { return prec_; }

  /// Area of facet `k` of `level`, given the 3 level-0 vertex indices of its root
  /// facet k >> 2·level (as the hierarchy stores them). Writes into `out`
  /// (initialised by the caller, any precision).
  void area(const std::array<std::uint32_t, 3>& root, int level, std::size_t k, mpfr_t out) {
    a_.set(*base_[root[0]]);
    b_.set(*base_[root[1]]);
    c_.set(*base_[root[2]]);
    for (int d = level - 1; d >= 0; --d) {
      const int l = int((k >> (2 * d)) & 3u);
      // children: 0 = (m_ab, m_bc, m_ca); 1+i = (v_i, m_{i,i+1}, m_{i-1,i})
      normalised_sum(m0_, a_, b_);
      normalised_sum(m1_, b_, c_);
      normalised_sum(m2_, c_, a_);
      switch (l) {
      case 0: a_.set(m0_); b_.set(m1_); c_.set(m2_); break;
      case 1: b_.set(m0_); c_.set(m2_); break;                       // (a, m_ab, m_ca)
      case 2: a_.set(b_); b_.set(m1_); c_.set(m0_); break;            // (b, m_bc, m_ab)
      default: a_.set(c_); b_.set(m2_); c_.set(m1_); break;           // (c, m_ca, m_bc)
      }
    }
    triangle_area(out);
  }

  /// Areas of all level-`level` descendants of the level-0 facet `root`, in
  /// hierarchical order, rounded once to double: a depth-first walk that keeps one
  /// triangle per depth and computes each node's 3 midpoints once.
  void subtree_areas(const std::array<std::uint32_t, 3>& root, int level, double* out) {
    std::vector<std::array<Mpfr_vec3*, 3>> stack(std::size_t(level) + 1);
    std::vector<std::array<Mpfr_vec3*, 3>> mids(std::size_t(level) + 1);
    for (int d = 0; d <= level; ++d)
      for (int i = 0; i < 3; ++i) {
        stack[d][i] = new Mpfr_vec3(prec_);
        mids[d][i] = new Mpfr_vec3(prec_);
      }
    for (int i = 0; i < 3; ++i) stack[0][i]->set(*base_[root[i]]);
    mpfr_t r;
    mpfr_init2(r, prec_);
    walk(stack, mids, 0, level, 0, out, r);
    mpfr_clear(r);
    for (int d = 0; d <= level; ++d)
      for (int i = 0; i < 3; ++i) {
        delete stack[d][i];
        delete mids[d][i];
      }
  }

  /// Area of the triangle currently in (a_, b_, c_): 2·atan2(a·((b−a)×(c−a)), 1 + a·b + b·c + c·a).
  void triangle_area(mpfr_t out) {
    sub(u_, b_, a_);
    sub(v_, c_, a_);
    cross(w_, u_, v_);
    dot(num_, a_, w_);
    dot(den_, a_, b_);
    dot(t0_, b_, c_);
    mpfr_add(den_, den_, t0_, MPFR_RNDN);
    dot(t0_, c_, a_);
    mpfr_add(den_, den_, t0_, MPFR_RNDN);
    mpfr_add_ui(den_, den_, 1, MPFR_RNDN);
    mpfr_atan2(t0_, num_, den_, MPFR_RNDN);
    mpfr_mul_2ui(out, t0_, 1, MPFR_RNDN);
  }

private:
  void walk(std::vector<std::array<Mpfr_vec3*, 3>>& st, std::vector<std::array<Mpfr_vec3*, 3>>& md, int d,
            int level, std::size_t index, double* out, mpfr_t r) {
    if (d == level) {
      a_.set(*st[d][0]);
      b_.set(*st[d][1]);
      c_.set(*st[d][2]);
      triangle_area(r);
      out[index] = mpfr_get_d(r, MPFR_RNDN);
      return;
    }
    Mpfr_vec3 &a = *st[d][0], &b = *st[d][1], &c = *st[d][2];
    Mpfr_vec3 &mab = *md[d][0], &mbc = *md[d][1], &mca = *md[d][2];
    normalised_sum(mab, a, b);
    normalised_sum(mbc, b, c);
    normalised_sum(mca, c, a);
    const Mpfr_vec3* child[4][3] = {{&mab, &mbc, &mca}, {&a, &mab, &mca}, {&b, &mbc, &mab}, {&c, &mca, &mbc}};
    for (int l = 0; l < 4; ++l) {
      for (int i = 0; i < 3; ++i) st[d + 1][i]->set(*child[l][i]);
      walk(st, md, d + 1, level, 4 * index + std::size_t(l), out, r);
    }
  }

  void normalised_sum(Mpfr_vec3& r, const Mpfr_vec3& p, const Mpfr_vec3& q) {
    for (int i = 0; i < 3; ++i) mpfr_add(r.c[i], p.c[i], q.c[i], MPFR_RNDN);
    dot(t1_, r, r);
    mpfr_rec_sqrt(t1_, t1_, MPFR_RNDN);
    for (int i = 0; i < 3; ++i) mpfr_mul(r.c[i], r.c[i], t1_, MPFR_RNDN);
  }
  void sub(Mpfr_vec3& r, const Mpfr_vec3& p, const Mpfr_vec3& q) {
    for (int i = 0; i < 3; ++i) mpfr_sub(r.c[i], p.c[i], q.c[i], MPFR_RNDN);
  }
  void cross(Mpfr_vec3& r, const Mpfr_vec3& p, const Mpfr_vec3& q) {
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      mpfr_mul(t2_, p.c[j], q.c[k], MPFR_RNDN);
      mpfr_fms(r.c[i], p.c[k], q.c[j], t2_, MPFR_RNDN); // p_k q_j − p_j q_k
      mpfr_neg(r.c[i], r.c[i], MPFR_RNDN);
    }
  }
  void dot(mpfr_t r, const Mpfr_vec3& p, const Mpfr_vec3& q) {
    mpfr_mul(r, p.c[0], q.c[0], MPFR_RNDN);
    mpfr_fma(r, p.c[1], q.c[1], r, MPFR_RNDN);
    mpfr_fma(r, p.c[2], q.c[2], r, MPFR_RNDN);
  }

  mpfr_prec_t prec_;
  std::vector<Mpfr_vec3*> base_;
  Mpfr_vec3 a_, b_, c_, m0_, m1_, m2_, u_, v_, w_;
  mpfr_t t0_, t1_, t2_, num_, den_;
};

/// Exact areas of the level-`level` descendants of one level-0 facet (see
/// `Exact_spherical_area`).
inline void exact_subtree_areas(const std::array<std::uint32_t, 3>& root, int level, int prec, double* out) {
  Mpfr_spherical_area eval(prec);
  eval.subtree_areas(root, level, out);
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
