// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// Spherical triangle areas of hierarchy facets in multiple precision (MPFR).
//
// The facet's vertices are recomputed from the level-0 icosahedron along the
// facet's path in the hierarchy (normalised midpoints, DESIGN §2) at `prec`
// bits, so a deep facet is evaluated without building its level.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_SPHERICAL_AREA_MPFR_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_SPHERICAL_AREA_MPFR_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>

#include <mpfr.h>

#include <array>
#include <cfenv>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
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

/// The level-0 icosahedron's vertices as Icosahedral_hierarchy builds them:
/// (0, ±1, ±φ) and cyclic permutations, coordinate i of vertex v being 0, ±1 or
/// ±φ for pattern 0, ±1, ±2, before normalisation by √(1 + φ²).
inline const int (&icosahedron_pattern())[12][3] {
  static const int pattern[12][3] = {{-1, 2, 0}, {1, 2, 0},  {-1, -2, 0}, {1, -2, 0}, {0, -1, 2},  {0, 1, 2},
                                     {0, -1, -2}, {0, 1, -2}, {2, 0, -1},  {2, 0, 1},  {-2, 0, -1}, {-2, 0, 1}};
  return pattern;
}

/// φ = (1 + √5)/2 and the vertices' norm √(1 + φ²), into initialised `phi` and `norm`.
inline void golden_ratio_and_norm(mpfr_t phi, mpfr_t norm) {
  mpfr_sqrt_ui(phi, 5, MPFR_RNDN);
  mpfr_add_ui(phi, phi, 1, MPFR_RNDN);
  mpfr_div_ui(phi, phi, 2, MPFR_RNDN);
  mpfr_sqr(norm, phi, MPFR_RNDN);
  mpfr_add_ui(norm, norm, 1, MPFR_RNDN);
  mpfr_sqrt(norm, norm, MPFR_RNDN);
}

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
    golden_ratio_and_norm(phi, n);
    const auto& pattern = icosahedron_pattern();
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

/// Areas of the level-`level` descendants of one level-0 facet, each evaluated in
/// MPFR at `prec` bits and rounded once (the reference the fast path reproduces).
inline void mpfr_subtree_areas(const std::array<std::uint32_t, 3>& root, int level, int prec, double* out) {
  Mpfr_spherical_area eval(prec);
  eval.subtree_areas(root, level, out);
}

/// Relative error bound β(prec, j) = 2^{-(prec − 2j − 8)} of the MPFR evaluation of a
/// level-j facet (see `Exact_spherical_area`).
inline double mpfr_relative_error_bound(int prec, int level) { return std::ldexp(1.0, -(prec - 2 * level - 8)); }

// ------------------------------------------------------------------ double-double
//
// A certified fast path for the exact areas: the vertices and the area evaluated in
// double-double (≈ 106 bits) with a rigorous bound on the error, rounded to double only
// when the bound proves that the correctly rounded area — and the MPFR value, within β
// of it — round to the same double. Otherwise the facet is evaluated with MPFR. So the
// result is bitwise that of the MPFR evaluation, at a fraction of its cost.
//
// Error-free transformations and double-word algorithms with their proven bounds, from
// M. Joldes, J.-M. Muller, V. Popescu, "Tight and rigorous error bounds for basic
// building blocks of double-word arithmetic", ACM TOMS 44(2), 2017 (u = 2^-53, δ = u²):
//   add (their Alg. 6)       relative error ≤ 3δ
//   mul (dd × dd, below)     relative error ≤ 8δ   (derived below, without FMA)
//   mul (dd × double)        relative error ≤ 3δ
//   div (their Alg. 15)      relative error ≤ 15δ (+ O(u³)); we use 20δ
// They need binary64 arithmetic rounded to nearest, no extended precision, no
// reassociation: the fast path is compiled out under -ffast-math or FLT_EVAL_METHOD ≠ 0
// and skipped at run time unless the rounding mode is to-nearest.

#if defined(__FAST_MATH__) || (defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0)
#define CGAL_SPHERICAL_WAVELET_NO_DD 1
#endif

/// Whether the double-double path can be trusted here and now.
inline bool dd_arithmetic_usable() {
#ifdef CGAL_SPHERICAL_WAVELET_NO_DD
  return false;
#else
  return std::fegetround() == FE_TONEAREST;
#endif
}

/// An unevaluated sum hi + lo with |lo| ≤ ulp(hi)/2.
struct Dd {
  double hi, lo;
};

inline Dd two_sum(double a, double b) { // a + b = s + e exactly
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
inline Dd fast_two_sum(double a, double b) { // needs |a| ≥ |b|
  const double s = a + b;
  return {s, b - (s - a)};
}
inline Dd two_prod(double a, double b) { // a·b = p + e exactly
  const double p = a * b;
#ifdef __FMA__
  return {p, std::fma(a, b, -p)};
#else
  // Dekker/Veltkamp splitting; no FMA instruction exists, so none can be contracted in
  const double C = 134217729.0; // 2^27 + 1
  double t = C * a;
  const double ah = t - (t - a), al = a - ah;
  t = C * b;
  const double bh = t - (t - b), bl = b - bh;
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
#endif
}
inline Dd dd_add(Dd x, Dd y) { // JMP Alg. 6, ≤ 3δ
  const Dd s = two_sum(x.hi, y.hi), t = two_sum(x.lo, y.lo);
  const Dd v = fast_two_sum(s.hi, s.lo + t.hi);
  return fast_two_sum(v.hi, t.lo + v.lo);
}
inline Dd dd_neg(Dd x) { return {-x.hi, -x.lo}; }
inline Dd dd_sub(Dd x, Dd y) { return dd_add(x, dd_neg(y)); }
/// dd × dd ≤ 8δ: p exact; the two cross terms are ≤ u|xy| each (2 roundings ≤ 2δ
/// each); adding p.lo rounds ≤ 3δ; the dropped lo·lo is ≤ δ.
inline Dd dd_mul(Dd x, Dd y) {
  const Dd p = two_prod(x.hi, y.hi);
  return fast_two_sum(p.hi, p.lo + (x.hi * y.lo + x.lo * y.hi));
}
/// dd × double ≤ 3δ.
inline Dd dd_mul(Dd x, double y) {
  const Dd p = two_prod(x.hi, y);
  return fast_two_sum(p.hi, p.lo + x.lo * y);
}
/// dd / dd, JMP Alg. 15 ("DWDivDW1"), ≤ 15δ + O(u³).
inline Dd dd_div(Dd x, Dd y) {
  const double th = x.hi / y.hi;
  const Dd r = dd_mul(y, th);
  const Dd pi = two_sum(x.hi, -r.hi);
  const double dl = (pi.lo - r.lo) + x.lo;
  const double d = (pi.hi + dl) / y.hi;
  return fast_two_sum(th, d);
}

struct Dd3 {
  Dd c[3];
};
inline Dd3 dd_sub(const Dd3& p, const Dd3& q) { return {{dd_sub(p.c[0], q.c[0]), dd_sub(p.c[1], q.c[1]), dd_sub(p.c[2], q.c[2])}}; }
inline Dd dd_dot(const Dd3& p, const Dd3& q) {
  return dd_add(dd_add(dd_mul(p.c[0], q.c[0]), dd_mul(p.c[1], q.c[1])), dd_mul(p.c[2], q.c[2]));
}
inline Dd3 dd_cross(const Dd3& p, const Dd3& q) {
  Dd3 r;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    r.c[i] = dd_sub(dd_mul(p.c[j], q.c[k]), dd_mul(p.c[k], q.c[j]));
  }
  return r;
}
/// Euclidean norm of the leading parts (a double approximation, relative error ≤ 3u).
inline double hi_norm(const Dd3& p) {
  return std::sqrt(p.c[0].hi * p.c[0].hi + p.c[1].hi * p.c[1].hi + p.c[2].hi * p.c[2].hi);
}

/// \brief Normalised midpoint (p + q)/|p + q| in double-double.
///
/// Error: s = p + q componentwise ≤ 3δ|s_i|; n = s·s ≤ 14δ; 1/√n by one Newton step
/// from the double estimate r0 (≤ 2.5u): 1.5(2.5u)² + rounding ≤ 19δ, taken as 32δ;
/// s·r ≤ 8δ. So the result is within 47δ of ŝ/|ŝ| for the rounded sum ŝ.
inline Dd3 dd_midpoint(const Dd3& p, const Dd3& q) {
  Dd3 s{{dd_add(p.c[0], q.c[0]), dd_add(p.c[1], q.c[1]), dd_add(p.c[2], q.c[2])}};
  const Dd n = dd_dot(s, s);
  const double r0 = 1.0 / std::sqrt(n.hi);
  // e = 1 − n·r0² (r0² exact as a dd), r = r0 + r0·e/2
  const Dd e = dd_sub(Dd{1.0, 0.0}, dd_mul(n, two_prod(r0, r0)));
  const Dd r = two_sum(r0, r0 * (0.5 * e.hi));
  for (auto& x : s.c) x = dd_mul(x, r);
  return s;
}

/// \brief Bound e_d on |ṽ − v| for a vertex ṽ computed after d midpoint levels.
///
/// Level 0: the constants are rounded from 256-bit values, e_0 ≤ δ. A midpoint of
/// ṽ, w̃ (errors ≤ e) is, by the Dunkl–Williams inequality |x/|x| − y/|y|| ≤
/// 2|x − y|/(|x| + |y|), within (2/σ_d)(e + 3δ) + 47δ of the true one, where σ_d =
/// |v + w| ≥ 2cos(θ_d/2) and θ_d ≤ 1.33·2^-d the longest edge at depth d; Π_d 2/σ_d
/// < 1.26. So e_d ≤ 1.26(δ + 50dδ) < (8 + 80d)δ.
inline double dd_vertex_error(int depth) { return (8.0 + 80.0 * depth) * 0x1p-106; }

/// A facet's area as a double-double `value` with |value − α| ≤ `bound`.
struct Dd_area {
  Dd value;
  double bound;
};

/// \brief Area of the spherical triangle of the computed vertices a, b, c (depth
/// `depth`, so each within e = dd_vertex_error(depth) of the exact vertex), with a
/// rigorous bound: E = 2·atan(num/den), num = a·((b−a)×(c−a)), den = 1 + a·b + b·c + c·a.
///
/// Error budget (relative, δ = 2^-106), all terms computed from the data at hand:
/// - num: perturbing the vertices by ≤ e changes det(a, b, c) by ≤ e(1+e)(L + 6e) + 3e²
///   (L the perimeter of the chords); the dd evaluation adds ≤ 54δ|b−a||c−a|;
/// - den: ≤ 6e + 3e² from the vertices, ≤ 78δ from the evaluation;
/// - num/den ≤ 20δ; atan by its alternating Taylor series in t = num/den (|t| ≤ 0.34,
///   truncated below δ/4; coefficients rounded from 256 bits; no cancellation as each
///   Horner partial sum stays above 0.89 of its coefficient) ≤ 15δ, taken as 37δ;
///   atan's condition number t/((1+t²)atan t) is ≤ 1.
/// The sum is multiplied by 4 to cover the second-order terms and the double
/// evaluation of the bound itself.
class Dd_spherical_area {
public:
  Dd_spherical_area() {
    mpfr_t phi, n, x, hi;
    mpfr_inits2(256, phi, n, x, hi, nullptr);
    golden_ratio_and_norm(phi, n);
    auto split = [&](mpfr_t v) {
      const double h = mpfr_get_d(v, MPFR_RNDN);
      mpfr_sub_d(hi, v, h, MPFR_RNDN);
      return Dd{h, mpfr_get_d(hi, MPFR_RNDN)};
    };
    mpfr_ui_div(x, 1, n, MPFR_RNDN);
    const Dd one = split(x);
    mpfr_div(x, phi, n, MPFR_RNDN);
    const Dd ph = split(x);
    for (int v = 0; v < 12; ++v)
      for (int i = 0; i < 3; ++i) {
        const int p = icosahedron_pattern()[v][i];
        Dd c = p == 0 ? Dd{0.0, 0.0} : (p == 1 || p == -1) ? one : ph;
        base_[v].c[i] = p < 0 ? dd_neg(c) : c;
      }
    for (int k = 0; k < kTerms; ++k) {
      mpfr_set_ui(x, 1, MPFR_RNDN);
      mpfr_div_ui(x, x, unsigned(2 * k + 1), MPFR_RNDN);
      coef_[k] = split(x);
    }
    mpfr_clears(phi, n, x, hi, nullptr);
  }

  const Dd3& base(std::uint32_t v) const { return base_[v]; }

  /// The 3 vertices of facet k of `level` (path from its root facet), in dd.
  void facet_vertices(const std::array<std::uint32_t, 3>& root, int level, std::size_t k, Dd3 out[3]) const {
    Dd3 a = base_[root[0]], b = base_[root[1]], c = base_[root[2]];
    descend_to_facet(a, b, c, level, k, [](const Dd3& p, const Dd3& q) { return dd_midpoint(p, q); });
    out[0] = a;
    out[1] = b;
    out[2] = c;
  }

  Dd_area triangle(const Dd3& a, const Dd3& b, const Dd3& c, int depth) const {
    constexpr double delta = 0x1p-106;
    const Dd3 u = dd_sub(b, a), v = dd_sub(c, a);
    const Dd num = dd_dot(a, dd_cross(u, v));
    const Dd den = dd_add(dd_add(dd_add(Dd{1.0, 0.0}, dd_dot(a, b)), dd_dot(b, c)), dd_dot(c, a));
    const Dd t = dd_div(num, den);
    const double at = std::abs(t.hi);
    if (!(at <= 0.34) || !(den.hi > 1.0)) return {t, HUGE_VAL}; // outside the analysed range
    // atan(t) = Σ (−1)^k t^{2k+1}/(2k+1), Horner in z = t², truncated below δ/4
    const Dd z = dd_mul(t, t);
    int N = 0;
    for (double tail = z.hi; N + 1 < kTerms && tail / double(2 * N + 3) > 0.25 * delta; tail *= z.hi) ++N;
    Dd p = coef_[N];
    for (int k = N - 1; k >= 0; --k) p = dd_sub(coef_[k], dd_mul(z, p));
    const Dd a2 = dd_mul(t, p);
    const Dd E{2.0 * a2.hi, 2.0 * a2.lo}; // E = 2 atan(t), exact doubling
    // the bound (evaluated in double, inflated by the final factor 4)
    const double e = dd_vertex_error(depth);
    const double nu = hi_norm(u), nv = hi_norm(v), nw = hi_norm(dd_sub(c, b));
    const double dnum = e * (1 + e) * (nu + nv + nw + 6 * e) + 3 * e * e + 54 * delta * nu * nv;
    const double dden = 6 * e + 3 * e * e + 78 * delta;
    const double anum = std::abs(num.hi);
    if (!(anum > 2 * dnum)) return {E, HUGE_VAL};
    const double rel = 4 * (dnum / (anum - dnum) + dden / (den.hi - dden) + 20 * delta + 37 * delta);
    return {E, rel * std::abs(E.hi)};
  }

private:
  static constexpr int kTerms = 48; // enough for |t| ≤ 0.34 (level 0 needs 33)
  Dd3 base_[12];
  Dd coef_[kTerms];
};

/// \brief The double nearest to the exact area, when the bound proves it: every
/// value within `bound` + β·|value| of `a.value` (the exact area, and the MPFR result
/// whose relative error is ≤ β) lies strictly inside the rounding cell of one double.
/// Returns false when it does not (then the caller evaluates in MPFR).
inline bool dd_certified_round(const Dd_area& a, double beta, double& out) {
  const double y = a.value.hi;
  if (!(a.bound < HUGE_VAL) || !(y > 0) || !std::isfinite(y)) return false;
  const double r = (a.bound + beta * y) * (1 + 0x1p-40);
  // half-distances to the neighbors (exact: differences of adjacent doubles)
  const double gu = 0.5 * (std::nextafter(y, HUGE_VAL) - y), gd = 0.5 * (y - std::nextafter(y, 0.0));
  const double lo = a.value.lo;
  constexpr double margin = 1 - 0x1p-30; // covers the rounding of lo ± r
  if (lo + r < gu * margin && r - lo < gd * margin) {
    out = y;
    return true;
  }
  return false;
}

/// \brief Depth-first walk of the dd fast path over the level-`level` descendants of
/// `root`: midpoints computed once per node; each leaf rounded when certified, else
/// evaluated in MPFR at `prec` bits. Returns the number of MPFR fallbacks.
class Dd_subtree_walk {
public:
  Dd_subtree_walk(const std::array<std::uint32_t, 3>& root, int level, int prec, double* out)
      : root_(root), level_(level), prec_(prec), out_(out), beta_(mpfr_relative_error_bound(prec, level)),
        stack_(std::size_t(level) + 1) {}
  ~Dd_subtree_walk() {
    if (mpfr_) mpfr_clear(r_);
  }
  Dd_subtree_walk(const Dd_subtree_walk&) = delete;
  Dd_subtree_walk& operator=(const Dd_subtree_walk&) = delete;

  std::size_t run() {
    for (int i = 0; i < 3; ++i) stack_[0][i] = dd_.base(root_[i]);
    walk(0, 0);
    return fallbacks_;
  }

private:
  void walk(int d, std::size_t index) {
    const Dd3 &a = stack_[d][0], &b = stack_[d][1], &c = stack_[d][2];
    if (d == level_) {
      leaf(a, b, c, index);
      return;
    }
    const Dd3 mab = dd_midpoint(a, b), mbc = dd_midpoint(b, c), mca = dd_midpoint(c, a);
    if (d + 1 == level_) { // the 4 leaves, without copying them to the stack
      leaf(mab, mbc, mca, 4 * index);
      leaf(a, mab, mca, 4 * index + 1);
      leaf(b, mbc, mab, 4 * index + 2);
      leaf(c, mca, mbc, 4 * index + 3);
      return;
    }
    const Dd3* child[4][3] = {{&mab, &mbc, &mca}, {&a, &mab, &mca}, {&b, &mbc, &mab}, {&c, &mca, &mbc}};
    for (int l = 0; l < 4; ++l) {
      for (int i = 0; i < 3; ++i) stack_[d + 1][i] = *child[l][i];
      walk(d + 1, 4 * index + std::size_t(l));
    }
  }

  void leaf(const Dd3& a, const Dd3& b, const Dd3& c, std::size_t index) {
    if (dd_certified_round(dd_.triangle(a, b, c, level_), beta_, out_[index])) return;
    ++fallbacks_;
    if (!mpfr_) {
      mpfr_.reset(new Mpfr_spherical_area(prec_));
      mpfr_init2(r_, prec_);
    }
    mpfr_->area(root_, level_, index, r_);
    out_[index] = mpfr_get_d(r_, MPFR_RNDN);
  }

  std::array<std::uint32_t, 3> root_;
  int level_, prec_;
  double* out_;
  double beta_;
  Dd_spherical_area dd_;
  std::vector<std::array<Dd3, 3>> stack_;
  std::unique_ptr<Mpfr_spherical_area> mpfr_;
  mpfr_t r_;
  std::size_t fallbacks_ = 0;
};

/// \brief Exact areas of the level-`level` descendants of one level-0 facet (see
/// `Exact_spherical_area`): the certified double-double path, with MPFR for the
/// facets it cannot decide; the same doubles as `mpfr_subtree_areas`.
/// \return the number of facets evaluated in MPFR
inline std::size_t exact_subtree_areas(const std::array<std::uint32_t, 3>& root, int level, int prec, double* out) {
  if (!dd_arithmetic_usable()) {
    mpfr_subtree_areas(root, level, prec, out);
    return std::size_t(1) << (2 * level);
  }
  Dd_subtree_walk walk(root, level, prec, out);
  return walk.run();
}

/// \brief Exact area of facet k of `level` by the certified path (MPFR when it cannot
/// decide); `*used_mpfr` tells which.
inline double exact_facet_area(const std::array<std::uint32_t, 3>& root, int level, std::size_t k, int prec,
                               bool* used_mpfr = nullptr) {
  double out = 0;
  if (dd_arithmetic_usable()) {
    const Dd_spherical_area dd;
    Dd3 v[3];
    dd.facet_vertices(root, level, k, v);
    if (dd_certified_round(dd.triangle(v[0], v[1], v[2], level), mpfr_relative_error_bound(prec, level), out)) {
      if (used_mpfr) *used_mpfr = false;
      return out;
    }
  }
  if (used_mpfr) *used_mpfr = true;
  Mpfr_spherical_area eval(prec);
  mpfr_t r;
  mpfr_init2(r, prec);
  eval.area(root, level, k, r);
  out = mpfr_get_d(r, MPFR_RNDN);
  mpfr_clear(r);
  return out;
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
