// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file internal/packed_point3.h
/// \brief The transform's kernels for `CGAL::Point_3` of doubles on raw
/// coordinates, in SSE2 (x86-64's baseline) and, where the compiler can choose
/// an encoding at run time (GCC, Clang), AVX. Compiled only where `__SSE2__` is
/// defined; elsewhere (MSVC, ARM) the generic kernels of internal/Bio_haar/ run,
/// with the same results bitwise.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_PACKED_POINT3_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_PACKED_POINT3_H

#include <CGAL/Point_3.h>

#include <cstddef>
#include <type_traits>
#include <utility>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// \brief Whether T is a `CGAL::Point_3` stored as 3 contiguous doubles (x, y, z),
/// e.g. of `Simple_cartesian<double>` or `Epick`: then the transform runs the
/// SSE2 kernels below on the raw coordinates.
template <class T>
struct Is_packed_double_point3 : std::false_type {};
template <class K>
struct Is_packed_double_point3<CGAL::Point_3<K>>
    : std::integral_constant<bool, std::is_same<typename K::FT, double>::value &&
                                       sizeof(CGAL::Point_3<K>) == 3 * sizeof(double) &&
                                       std::is_standard_layout<CGAL::Point_3<K>>::value &&
                                       std::is_trivially_copyable<CGAL::Point_3<K>>::value &&
                                       std::is_same<decltype(std::declval<const CGAL::Point_3<K>&>().x()),
                                                    const double&>::value> {};

#ifdef __SSE2__
// AVX-encoded copies of the Point_3 kernels, chosen at run time, where the compiler
// supports target attributes and __builtin_cpu_supports (GCC, Clang; not the MSVC
// ABI, whose Clang lacks the run-time support) and the baseline is not AVX already.
// Define CGAL_SW_AVX_TARGET to 0 to compile the SSE2 kernels only.
#ifndef CGAL_SW_AVX_TARGET
#if (defined(__GNUC__) || defined(__clang__)) && !defined(_MSC_VER) && !defined(__AVX__) && \
    (defined(__x86_64__) || defined(__i386__))
#define CGAL_SW_AVX_TARGET 1
#else
#define CGAL_SW_AVX_TARGET 0
#endif
#endif
/// \brief Point_3 kernels on raw coordinates: (x, y) in one SSE2 register, z in
/// another, 4 points per parent. Each lane does exactly the IEEE operations of the
/// generic kernels in the same order (eqs 12–17), so the results are the same
/// bitwise; they only avoid the scalar code the compiler makes of the 3-double points
/// (about 40 instructions per parent instead of 57).
struct Packed_point3 {
  /// eqs 12/13, 14 for n parents: `f` 12n doubles, `W` 4n weights (null: uniform),
  /// `coarse` 3n, `det` 9n. AVX encoding when the processor has it (see `avx`).
  static void analysis(const double* f, std::size_t n, const double* W, double* coarse, double* det) {
#if CGAL_SW_AVX_TARGET
    if (avx()) return analysis_avx(f, n, W, coarse, det);
#endif
    analysis_sse2(f, n, W, coarse, det);
  }
  /// eqs 15, 16/17 for n parents: `coarse` 3n, `det` 9n, `V` 3n ratios w_l/w_0
  /// (null: uniform), `f` 12n.
  static void synthesis(const double* coarse, const double* det, std::size_t n, const double* V, double* f) {
#if CGAL_SW_AVX_TARGET
    if (avx()) return synthesis_avx(coarse, det, n, V, f);
#endif
    synthesis_sse2(coarse, det, n, V, f);
  }

  /// The kernels in SSE2 encoding (any x86-64).
  static void analysis_sse2(const double* f, std::size_t n, const double* W, double* coarse, double* det) {
    W ? analysis_loop<true>(f, n, W, coarse, det) : analysis_loop<false>(f, n, W, coarse, det);
  }
  /// \copydoc analysis_sse2
  static void synthesis_sse2(const double* coarse, const double* det, std::size_t n, const double* V, double* f) {
    V ? synthesis_loop<true>(coarse, det, n, V, f) : synthesis_loop<false>(coarse, det, n, V, f);
  }
#if CGAL_SW_AVX_TARGET
  /// The same kernels, same operations, in AVX (VEX) encoding: its 3-operand
  /// instructions drop the register copies of the 2-operand SSE2 ones (faster in
  /// cache). No FMA: the bits are the same.
  __attribute__((target("avx"))) static void analysis_avx(const double* f, std::size_t n, const double* W,
                                                          double* coarse, double* det) {
    W ? analysis_loop<true>(f, n, W, coarse, det) : analysis_loop<false>(f, n, W, coarse, det);
  }
  /// \copydoc analysis_avx
  __attribute__((target("avx"))) static void synthesis_avx(const double* coarse, const double* det, std::size_t n,
                                                           const double* V, double* f) {
    V ? synthesis_loop<true>(coarse, det, n, V, f) : synthesis_loop<false>(coarse, det, n, V, f);
  }
  /// Whether the processor runs AVX (asked once).
  static bool avx() {
    static const bool has = __builtin_cpu_supports("avx");
    return has;
  }
#endif

  // The loops, inlined into each encoding; the weighting is a template argument so
  // that the test is not in the loop.
  template <bool Weighted>
  static inline __attribute__((always_inline)) void analysis_loop(const double* f, std::size_t n, const double* W,
                                                                  double* coarse, double* det) {
    const __m128d quarter = _mm_set1_pd(0.25);
    for (std::size_t k = 0; k < n; ++k, f += 12, coarse += 3, det += 9) {
      const __m128d xy0 = _mm_loadu_pd(f), xy1 = _mm_loadu_pd(f + 3), xy2 = _mm_loadu_pd(f + 6),
                    xy3 = _mm_loadu_pd(f + 9);
      const __m128d z0 = _mm_load_sd(f + 2), z1 = _mm_load_sd(f + 5), z2 = _mm_load_sd(f + 8), z3 = _mm_load_sd(f + 11);
      __m128d lxy, lz;
      if (Weighted) {
        // eq. 12: (w0 c0 + w1 c1) + (w2 c2 + w3 c3)
        const __m128d w01 = _mm_loadu_pd(W + 4 * k), w23 = _mm_loadu_pd(W + 4 * k + 2);
        const __m128d w0 = _mm_unpacklo_pd(w01, w01), w1 = _mm_unpackhi_pd(w01, w01);
        const __m128d w2 = _mm_unpacklo_pd(w23, w23), w3 = _mm_unpackhi_pd(w23, w23);
        lxy = _mm_add_pd(_mm_add_pd(_mm_mul_pd(w0, xy0), _mm_mul_pd(w1, xy1)),
                         _mm_add_pd(_mm_mul_pd(w2, xy2), _mm_mul_pd(w3, xy3)));
        lz = _mm_add_sd(_mm_add_sd(_mm_mul_sd(w0, z0), _mm_mul_sd(w1, z1)),
                        _mm_add_sd(_mm_mul_sd(w2, z2), _mm_mul_sd(w3, z3)));
      } else {
        // eq. 13: 0.25 ((c0 + c1) + (c2 + c3))
        lxy = _mm_mul_pd(quarter, _mm_add_pd(_mm_add_pd(xy0, xy1), _mm_add_pd(xy2, xy3)));
        lz = _mm_mul_sd(quarter, _mm_add_sd(_mm_add_sd(z0, z1), _mm_add_sd(z2, z3)));
      }
      _mm_storeu_pd(coarse, lxy);
      _mm_store_sd(coarse + 2, lz);
      // eq. 14: γ_l = c_l − λ
      _mm_storeu_pd(det, _mm_sub_pd(xy1, lxy));
      _mm_store_sd(det + 2, _mm_sub_sd(z1, lz));
      _mm_storeu_pd(det + 3, _mm_sub_pd(xy2, lxy));
      _mm_store_sd(det + 5, _mm_sub_sd(z2, lz));
      _mm_storeu_pd(det + 6, _mm_sub_pd(xy3, lxy));
      _mm_store_sd(det + 8, _mm_sub_sd(z3, lz));
    }
  }

  template <bool Weighted>
  static inline __attribute__((always_inline)) void synthesis_loop(const double* coarse, const double* det,
                                                                   std::size_t n, const double* V, double* f) {
    for (std::size_t k = 0; k < n; ++k, f += 12, coarse += 3, det += 9) {
      const __m128d lxy = _mm_loadu_pd(coarse), lz = _mm_load_sd(coarse + 2);
      const __m128d dxy0 = _mm_loadu_pd(det), dxy1 = _mm_loadu_pd(det + 3), dxy2 = _mm_loadu_pd(det + 6);
      const __m128d dz0 = _mm_load_sd(det + 2), dz1 = _mm_load_sd(det + 5), dz2 = _mm_load_sd(det + 8);
      // eq. 15: λ_cl = γ_l + λ
      _mm_storeu_pd(f + 3, _mm_add_pd(dxy0, lxy));
      _mm_store_sd(f + 5, _mm_add_sd(dz0, lz));
      _mm_storeu_pd(f + 6, _mm_add_pd(dxy1, lxy));
      _mm_store_sd(f + 8, _mm_add_sd(dz1, lz));
      _mm_storeu_pd(f + 9, _mm_add_pd(dxy2, lxy));
      _mm_store_sd(f + 11, _mm_add_sd(dz2, lz));
      if (Weighted) {
        // eq. 16: λ_c0 = λ − ((v1 γ1 + v2 γ2) + v3 γ3), v_l = w_l / w0
        const __m128d v1 = _mm_load1_pd(V + 3 * k), v2 = _mm_load1_pd(V + 3 * k + 1), v3 = _mm_load1_pd(V + 3 * k + 2);
        const __m128d sxy = _mm_add_pd(_mm_add_pd(_mm_mul_pd(v1, dxy0), _mm_mul_pd(v2, dxy1)), _mm_mul_pd(v3, dxy2));
        const __m128d sz = _mm_add_sd(_mm_add_sd(_mm_mul_sd(v1, dz0), _mm_mul_sd(v2, dz1)), _mm_mul_sd(v3, dz2));
        _mm_storeu_pd(f, _mm_sub_pd(lxy, sxy));
        _mm_store_sd(f + 2, _mm_sub_sd(lz, sz));
      } else {
        // eq. 17: λ_c0 = λ − ((γ1 + γ2) + γ3)
        _mm_storeu_pd(f, _mm_sub_pd(lxy, _mm_add_pd(_mm_add_pd(dxy0, dxy1), dxy2)));
        _mm_store_sd(f + 2, _mm_sub_sd(lz, _mm_add_sd(_mm_add_sd(dz0, dz1), dz2)));
      }
    }
  }
};
#endif

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
