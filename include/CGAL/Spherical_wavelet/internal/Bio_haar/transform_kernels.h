// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// The bio-Haar transform's kernels: one analysis or synthesis step over a run of
// parents (packed SSE2 kernels for Point_3 of doubles), and the fused transforms
// that take a cache-sized subtree through several levels at once (DESIGN §4).
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_BIO_HAAR_TRANSFORM_KERNELS_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_BIO_HAAR_TRANSFORM_KERNELS_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_coefficients.h>
#include <CGAL/Spherical_wavelet/Transform_weights.h>
#include <CGAL/Spherical_wavelet/Value_traits.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/concurrency.h>
#include <CGAL/Spherical_wavelet/internal/packed_point3.h>

#include <CGAL/Point_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Spherical_wavelet {

namespace internal {

inline int level_of_size(std::size_t n, const char* who) {
  for (int j = 0; j <= maximum_supported_level; ++j)
    if (number_of_facets(j) == n) return j;
  throw Invalid_input(std::string(who) + ": " + std::to_string(n) + " values is not 20·4^j for any level j");
}

/// Calls f(b, e) on [0, n), split over TBB threads when `parallel` and n ≥ `min_parallel`.
/// Every item is computed by the same code whatever the split, so the result is
/// the same bitwise with or without threads.
template <class F>
void for_range(std::size_t n, bool parallel, const F& f, std::size_t grain = 2048, std::size_t min_parallel = 4096) {
#ifdef CGAL_LINKED_WITH_TBB
  if (parallel && n >= min_parallel && n > grain) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
    return;
  }
#else
  (void)parallel;
  (void)grain;
  (void)min_parallel;
#endif
  f(std::size_t(0), n);
}

/// Depth B of the fused transform: a subtree of 4^B finest values (B = 4: 256
/// values, 6 KiB of `Point_3`) goes through all its B levels while in L1, so each
/// value crosses the memory bus once (DESIGN §4: one streaming pass). At B = 5 the
/// input block, its details and λ no longer fit in L1 beside the output lines.
constexpr int fused_block_depth = 4;

/// Whether the packed Point_3 kernels apply: T as above, default Value_traits,
/// input given by pointer.
template <class T, class VT, class It>
constexpr bool use_packed_point3() {
#ifdef __SSE2__
  return Is_packed_double_point3<T>::value && std::is_same<VT, Value_traits<T>>::value &&
         std::is_pointer<It>::value;
#else
  return false;
#endif
}

/// Raw coordinates of an array of packed points (standard layout: the object's
/// address is that of its first coordinate).
template <class T>
const double* coordinates(const T* p) { return reinterpret_cast<const double*>(p); }
template <class T>
double* coordinates(T* p) { return reinterpret_cast<double*>(p); }

/// Analysis of parents p0 … p0+n−1 of level `fine_level`−1 (eqs 12/13, 14):
/// `fine` (any random-access iterator) points at their 4n children; writes
/// coarse[i] and details[3i … 3i+2] for parent p0+i.
template <class T, class VT, class FineIt>
void analysis_run(FineIt fine, std::size_t p0, std::size_t n, const Transform_weights& w, int fine_level, T* coarse,
                  T* details);

/// `analysis_run` on pieces whose weights are contiguous (see `Transform_weights::contiguous_parents`).
template <class T, class VT, class FineIt>
void analysis_kernel(FineIt fine, std::size_t p0, std::size_t n, const Transform_weights& w, int fine_level,
                     T* coarse, T* details) {
  while (n > 0) {
    const std::size_t m = w.is_uniform() ? n : std::min(n, w.contiguous_parents(fine_level, p0));
    analysis_run<T, VT>(fine, p0, m, w, fine_level, coarse, details);
    fine += std::ptrdiff_t(4 * m);
    coarse += m;
    details += 3 * m;
    p0 += m;
    n -= m;
  }
}

template <class T, class VT, class FineIt>
void analysis_run(FineIt fine, std::size_t p0, std::size_t n, const Transform_weights& w, int fine_level, T* coarse,
                  T* details) {
#ifdef __SSE2__
  if constexpr (use_packed_point3<T, VT, FineIt>()) {
    Packed_point3::analysis(coordinates(fine), n, w.child_weights(fine_level, p0), coordinates(coarse),
                            coordinates(details));
    return;
  }
#endif
  if (w.is_uniform()) {
    for (std::size_t k = 0; k < n; ++k) {
      const auto& c0 = fine[4 * k];
      const auto& c1 = fine[4 * k + 1];
      const auto& c2 = fine[4 * k + 2];
      const auto& c3 = fine[4 * k + 3];
      // eq. 13: mean of the 4 children
      const T l = VT::scale(0.25, VT::add(VT::add(c0, c1), VT::add(c2, c3)));
      coarse[k] = l;
      details[3 * k] = VT::sub(c1, l); // eq. 14
      details[3 * k + 1] = VT::sub(c2, l);
      details[3 * k + 2] = VT::sub(c3, l);
    }
  } else {
    const double* W = w.child_weights(fine_level, p0);
    for (std::size_t k = 0; k < n; ++k) {
      const auto& c0 = fine[4 * k];
      const auto& c1 = fine[4 * k + 1];
      const auto& c2 = fine[4 * k + 2];
      const auto& c3 = fine[4 * k + 3];
      const double* wl = W + 4 * k;
      // eq. 12: area-weighted mean of the 4 children
      const T l = VT::add(VT::add(VT::scale(wl[0], c0), VT::scale(wl[1], c1)),
                          VT::add(VT::scale(wl[2], c2), VT::scale(wl[3], c3)));
      coarse[k] = l;
      details[3 * k] = VT::sub(c1, l); // eq. 14
      details[3 * k + 1] = VT::sub(c2, l);
      details[3 * k + 2] = VT::sub(c3, l);
    }
  }
}

/// Synthesis of the children of parents p0 … p0+n−1 of level `fine_level`−1
/// (eqs 15, 16/17): inverse of analysis_kernel; writes fine[0 … 4n−1].
template <class T, class VT>
void synthesis_run(const T* coarse, const T* details, std::size_t p0, std::size_t n, const Transform_weights& w,
                   int fine_level, T* fine);

/// `synthesis_run` on pieces whose weights are contiguous.
template <class T, class VT>
void synthesis_kernel(const T* coarse, const T* details, std::size_t p0, std::size_t n, const Transform_weights& w,
                      int fine_level, T* fine) {
  while (n > 0) {
    const std::size_t m = w.is_uniform() ? n : std::min(n, w.contiguous_parents(fine_level, p0));
    synthesis_run<T, VT>(coarse, details, p0, m, w, fine_level, fine);
    coarse += m;
    details += 3 * m;
    fine += 4 * m;
    p0 += m;
    n -= m;
  }
}

template <class T, class VT>
void synthesis_run(const T* coarse, const T* details, std::size_t p0, std::size_t n, const Transform_weights& w,
                   int fine_level, T* fine) {
#ifdef __SSE2__
  if constexpr (use_packed_point3<T, VT, const T*>()) {
    Packed_point3::synthesis(coordinates(coarse), coordinates(details), n, w.center_ratios(fine_level, p0),
                             coordinates(fine));
    return;
  }
#endif
  if (w.is_uniform()) {
    for (std::size_t k = 0; k < n; ++k) {
      const T& l = coarse[k];
      const T* d = details + 3 * k;
      T* c = fine + 4 * k;
      c[1] = VT::add(d[0], l); // eq. 15
      c[2] = VT::add(d[1], l);
      c[3] = VT::add(d[2], l);
      // eq. 17: λ_c0 = 4λ − Σ_{l≥1} λ_cl, written as λ − Σ γ to keep the rounding small
      c[0] = VT::sub(l, VT::add(VT::add(d[0], d[1]), d[2]));
    }
  } else {
    const double* V = w.center_ratios(fine_level, p0);
    for (std::size_t k = 0; k < n; ++k) {
      const T& l = coarse[k];
      const T* d = details + 3 * k;
      const double* v = V + 3 * k;
      T* c = fine + 4 * k;
      c[1] = VT::add(d[0], l); // eq. 15
      c[2] = VT::add(d[1], l);
      c[3] = VT::add(d[2], l);
      // eq. 16: λ_c0 = (λ − Σ w_l λ_cl)/w_0 = λ − Σ_{l≥1} (w_l/w_0) γ_l, since Σ w = 1;
      // v_l = w_l/w_0 precomputed
      c[0] = VT::sub(l, VT::add(VT::add(VT::scale(v[0], d[0]), VT::scale(v[1], d[1])), VT::scale(v[2], d[2])));
    }
  }
}

/// One analysis step (eqs 12/13, 14): `fine` has 4·n values; writes n values to
/// `coarse` and 3·n to `details`. `w` null for uniform weights.
template <class T, class VT = Value_traits<T>>
void analysis_step(const T* fine, std::size_t n, const Transform_weights& w, int fine_level, T* coarse, T* details,
                   bool parallel) {
  for_range(n, parallel, [&](std::size_t b, std::size_t e) {
    analysis_kernel<T, VT>(fine + 4 * b, b, e - b, w, fine_level, coarse + b, details + 3 * b);
  });
}

/// One synthesis step (eqs 15, 16/17): inverse of analysis_step.
template <class T, class VT = Value_traits<T>>
void synthesis_step(const T* coarse, const T* details, std::size_t n, const Transform_weights& w, int fine_level,
                    T* fine, bool parallel) {
  for_range(n, parallel, [&](std::size_t b, std::size_t e) {
    synthesis_kernel<T, VT>(coarse + b, details + 3 * b, b, e - b, w, fine_level, fine + 4 * b);
  });
}

/// Subtrees at least this large (finest values) split their children over TBB tasks.
constexpr std::size_t fused_parallel_values = std::size_t(1) << 15;

/// Depth of the block rooted at level r when the finest level is J: the full depth B
/// at the bottom, where the data is, and the remainder (J − r) mod B at the top.
inline int fused_depth(int r, int J) { return (J - r - 1) % fused_block_depth + 1; }

/// Ping-pong buffers of one thread for the steps inside a block.
template <class T>
struct Fused_scratch {
  std::vector<T> a, b;
  Fused_scratch()
      : a(std::size_t(1) << (2 * fused_block_depth - 2)),
        b(std::size_t(1) << (2 * std::max(fused_block_depth - 2, 0))) {}
};

/// Calls node(i, scratch) for the n nodes i of level r whose subtrees reach level
/// `bottom`: in order, or over TBB threads (each with its own scratch) when there
/// are at least two nodes and twice `fused_parallel_values` values below them. The
/// node order does not change any result: the output is the same bitwise.
template <class T, class F>
void for_fused_nodes(int r, int bottom, std::size_t n, bool parallel, Fused_scratch<T>& sc, const F& node) {
  const std::size_t values = n << (2 * (bottom - r));
  if (!parallel || values < 2 * fused_parallel_values || n < 2) {
    for (std::size_t i = 0; i < n; ++i) node(i, sc);
    return;
  }
  const std::size_t grain = std::max<std::size_t>(1, fused_parallel_values >> (2 * (bottom - r)));
  for_range(
      n, true,
      [&](std::size_t b, std::size_t e) {
        Fused_scratch<T> own;
        for (std::size_t i = b; i < e; ++i) node(i, own);
      },
      grain, 2);
}

/// Depth D of the subtrees walked face by face when the weights are periodic
/// (`Transform_weights::is_periodic`): the 20 faces' copies of a node of level
/// J − D (4^D finest values each) go through one after the other, so the weights
/// of that subtree (≈ 19·4^D bytes with the ratios w_l/w_0: 1.2 MiB for D = 8) are
/// read from memory once and from cache 19 times instead of 20 times from memory.
/// D = 8 keeps a subtree's weights in cache while making the runs long: shorter
/// runs switch between the 20 faces' streams too often.
constexpr int fused_interleave_depth = 8;

/// The level r0 of the nodes walked face-interleaved from finest level J to
/// coarsest c, or −1 for the plain depth-first walk (weights stored whole or
/// uniform, or too few levels for the order to matter).
inline int interleaved_level(int J, int c, const Transform_weights& w, int depth) {
  if (!w.is_periodic() || depth <= 0) return -1; // periodic implies stored (non-uniform) weights
  const int r0 = std::max(c, J - depth);
  return J - r0 >= 2 ? r0 : -1;
}

/// Calls node(i, scratch) for the F_r nodes i of level r, in the order
/// (q, face) — node q of face 0, of face 1, …, of face 19, then q + 1 — serially
/// or over TBB threads (per q). The order does not change any result.
template <class T, class F>
void for_face_interleaved_nodes(int r, bool parallel, Fused_scratch<T>& sc, const F& node) {
  const std::size_t per_face = number_of_facets(r) / 20;
  auto run = [&](std::size_t b, std::size_t e, Fused_scratch<T>& s) {
    for (std::size_t q = b; q < e; ++q)
      for (std::size_t face = 0; face < 20; ++face) node(face * per_face + q, s);
  };
  if (!parallel || per_face < 2) {
    run(0, per_face, sc);
    return;
  }
  for_range(
      per_face, true,
      [&](std::size_t b, std::size_t e) {
        Fused_scratch<T> own;
        run(b, e, own);
      },
      1, 2);
}

/// \brief Fused analysis (eqs 12/13, 14) from level J (values at `fine`, random
/// access) into the flat coefficient layout `out` (Multiresolution_coefficients).
///
/// Depth-first over the hierarchy: node (r, q) is a block of depth d = fused_depth(r):
/// its 4^d values of level r + d are either input values (bottom blocks) or the λ of
/// its 4^d child nodes, computed first into a small local array; the block then goes
/// through its d steps in cache, writing its details straight to their slots and its
/// λ_r,q to the caller. No level-sized temporary (whose allocation page-faults); the
/// arithmetic per parent is that of analysis_step, so the result is the same bitwise
/// whatever the block sizes or the threads.
template <class T, class VT, class FineIt>
struct Fused_analysis {
  FineIt fine;
  int J;
  const Transform_weights& w;
  T* out;
  bool parallel;

  /// The block rooted at (r, q), depth d, from the 4^d values `in` of level r + d.
  template <class It>
  void block(It in, int r, std::size_t q, int d, T* lambda, Fused_scratch<T>& sc) const {
    const T* cur = nullptr;
    for (int s = 0; s < d; ++s) {
      const int j = r + d - 1 - s;                                   // coarse level of this step
      const std::size_t n = std::size_t(1) << (2 * (d - 1 - s)), p0 = q * n; // its parents in this block
      T* coarse = (s == d - 1) ? lambda : (s % 2 == 0 ? sc.a.data() : sc.b.data());
      T* det = out + number_of_facets(j) + 3 * p0; // γ_j of these parents, contiguous
      if (s == 0) analysis_kernel<T, VT>(in, p0, n, w, j + 1, coarse, det);
      else analysis_kernel<T, VT>(cur, p0, n, w, j + 1, coarse, det);
      cur = coarse;
    }
  }

  /// λ_r,q of node (r, q) and the details of its subtree.
  void node(int r, std::size_t q, T* lambda, Fused_scratch<T>& sc) const {
    const int d = fused_depth(r, J);
    const std::size_t span = std::size_t(1) << (2 * d);
    if (r + d == J) {
      block(fine + std::ptrdiff_t(q * span), r, q, d, lambda, sc);
      return;
    }
    std::vector<T> below(span); // λ_{r+d} of the children
    nodes(r + d, q * span, span, below.data(), sc);
    block(static_cast<const T*>(below.data()), r, q, d, lambda, sc);
  }

  /// Nodes q0 … q0+n−1 of level r, their λ to lambda[0 … n−1].
  void nodes(int r, std::size_t q0, std::size_t n, T* lambda, Fused_scratch<T>& sc) const {
    for_fused_nodes(r, J, n, parallel, sc,
                    [&](std::size_t i, Fused_scratch<T>& s) { node(r, q0 + i, lambda + i, s); });
  }
};

template <class T, class VT, class FineIt>
void fused_analysis(FineIt fine, int J, int c, const Transform_weights& w, T* out, bool parallel,
                    int interleave = fused_interleave_depth) {
  if (J == c) {
    std::copy(fine, fine + std::ptrdiff_t(number_of_facets(J)), out);
    return;
  }
  const Fused_analysis<T, VT, FineIt> f{fine, J, w, out, parallel};
  Fused_scratch<T> sc;
  const int r0 = interleaved_level(J, c, w, interleave);
  if (r0 < 0) {
    f.nodes(c, 0, number_of_facets(c), out, sc); // λ_c is the scaling part of `out`
    return;
  }
  // Node q of the 20 faces in turn, so that the weights of its subtree (one table
  // for the 20 faces) come from memory once and from cache 19 times; then levels
  // r0 → c from the λ_r0 just computed (the same arithmetic: the same bits).
  std::vector<T> lam_r0(r0 == c ? 0 : number_of_facets(r0));
  T* lam = r0 == c ? out : lam_r0.data();
  for_face_interleaved_nodes(r0, parallel, sc, [&](std::size_t i, Fused_scratch<T>& s) { f.node(r0, i, lam + i, s); });
  if (r0 > c) {
    const Fused_analysis<T, VT, const T*> g{lam, r0, w, out, parallel};
    g.nodes(c, 0, number_of_facets(c), out, sc);
  }
}

/// \brief Fused synthesis (eqs 15, 16/17) of λ_L into `out` (F_L values) from the
/// flat coefficients `in` of coarsest level c: depth-first from the top, node (r, q)
/// takes λ_r,q through its d = fused_depth(r) steps in cache, to `out` at the bottom
/// or to a small local array whose values seed its child nodes.
template <class T, class VT>
struct Fused_synthesis {
  const T* in;
  int L;
  const Transform_weights& w;
  T* out;
  bool parallel;

  /// The block rooted at (r, q), depth d, from λ_r,q to its 4^d values at `dst`.
  void block(const T* lambda, int r, std::size_t q, int d, T* dst, Fused_scratch<T>& sc) const {
    const T* cur = lambda;
    for (int s = 0; s < d; ++s) {
      const int j = r + s; // coarse level of this step
      const std::size_t n = std::size_t(1) << (2 * s), p0 = q * n;
      // the last step writes `dst`, the others alternately a and b, never their own input
      T* fine = (s == d - 1) ? dst : ((d - 1 - s) % 2 == 1 ? sc.a.data() : sc.b.data());
      synthesis_kernel<T, VT>(cur, in + number_of_facets(j) + 3 * p0, p0, n, w, j + 1, fine);
      cur = fine;
    }
  }

  void node(int r, std::size_t q, const T* lambda, Fused_scratch<T>& sc) const {
    const int d = fused_depth(r, L);
    const std::size_t span = std::size_t(1) << (2 * d);
    if (r + d == L) {
      block(lambda, r, q, d, out + q * span, sc);
      return;
    }
    std::vector<T> below(span);
    block(lambda, r, q, d, below.data(), sc);
    nodes(r + d, q * span, span, below.data(), sc);
  }

  void nodes(int r, std::size_t q0, std::size_t n, const T* lambda, Fused_scratch<T>& sc) const {
    for_fused_nodes(r, L, n, parallel, sc,
                    [&](std::size_t i, Fused_scratch<T>& s) { node(r, q0 + i, lambda + i, s); });
  }
};

template <class T, class VT>
void fused_synthesis(const T* in, int c, int L, const Transform_weights& w, T* out, bool parallel,
                     int interleave = fused_interleave_depth) {
  if (L == c) {
    std::copy(in, in + number_of_facets(c), out);
    return;
  }
  const Fused_synthesis<T, VT> f{in, L, w, out, parallel};
  Fused_scratch<T> sc;
  const int r0 = interleaved_level(L, c, w, interleave);
  if (r0 < 0) {
    f.nodes(c, 0, number_of_facets(c), in, sc); // λ_c is the scaling part of `in`
    return;
  }
  // levels c → r0 into a small array, then node q of the 20 faces in turn (as in
  // fused_analysis: the weights of q's subtree are read from memory once)
  std::vector<T> lam_r0(r0 == c ? 0 : number_of_facets(r0));
  const T* lam = r0 == c ? in : lam_r0.data();
  if (r0 > c) {
    const Fused_synthesis<T, VT> g{in, r0, w, lam_r0.data(), parallel};
    g.nodes(c, 0, number_of_facets(c), in, sc);
  }
  for_face_interleaved_nodes(r0, parallel, sc, [&](std::size_t i, Fused_scratch<T>& s) { f.node(r0, i, lam + i, s); });
}


/// The analysis behind `analyze` and `analyze_into`, after the checks.
template <class T, class VT, class It>
void analyze_checked(It first, int J, int coarsest, const Transform_weights& w, Multiresolution_coefficients<T>& m,
                     bool parallel) {
  fused_analysis<T, VT>(first, J, coarsest, w, m.data().data(), parallel);
}

inline void check_analysis(int J, int coarsest, const Transform_weights& w) {
  if (coarsest < 0 || coarsest > J)
    throw Invalid_input("analyze: coarsest level " + std::to_string(coarsest) + " not in [0, " + std::to_string(J) + "]");
  if (!w.is_uniform() && w.finest_level() < J)
    throw Invalid_input("analyze: weights cover levels to " + std::to_string(w.finest_level()) + ", data is level " +
                        std::to_string(J));
}

template <class T>
void check_synthesis(const Multiresolution_coefficients<T>& m, int level, const Transform_weights& w) {
  if (level < m.coarsest_level() || level > m.finest_level())
    throw Invalid_input("synthesize: level " + std::to_string(level) + " not in [" +
                        std::to_string(m.coarsest_level()) + ", " + std::to_string(m.finest_level()) + "]");
  if (!w.is_uniform() && w.finest_level() < level)
    throw Invalid_input("synthesize: weights cover levels to " + std::to_string(w.finest_level()) +
                        ", asked for level " + std::to_string(level));
}

/// Random-access input is read in place (through a pointer when it is a
/// `std::vector`'s or a pointer); anything else is copied once.
template <class T, class VT, class InputIterator, class F>
void with_random_access(InputIterator first, InputIterator last, const F& f) {
  using Cat = typename std::iterator_traits<InputIterator>::iterator_category;
  if constexpr (std::is_same<InputIterator, typename std::vector<T>::const_iterator>::value ||
                std::is_same<InputIterator, typename std::vector<T>::iterator>::value ||
                std::is_same<InputIterator, T*>::value) {
    const std::size_t n = std::size_t(last - first);
    f(static_cast<const T*>(n ? &*first : nullptr), n);
  } else if constexpr (std::is_base_of<std::random_access_iterator_tag, Cat>::value) {
    f(first, std::size_t(last - first));
  } else {
    const std::vector<T> copy(first, last);
    f(static_cast<const T*>(copy.data()), copy.size());
  }
}

} // namespace internal

} // namespace Spherical_wavelet
} // namespace CGAL

#endif
