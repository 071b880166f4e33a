// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bio_haar_transform.h
/// \ingroup PkgSphericalWaveletTransform
/// \brief The facet-based spherical (bio-Haar) wavelet transform (paper eqs 5–7,
/// 12–17; DESIGN §4): analysis and synthesis between any two levels.
///
/// For every parent k of level j with children c_l = 4k + l:
/// \code
///   analysis   λ_j,k   = Σ_l w_l λ_j+1,c_l                         (eq. 12; w_l = 1/4: eq. 13)
///              γ_j,k,l = λ_j+1,c_l − λ_j,k,        l = 1, 2, 3     (eq. 14)
///   synthesis  λ_j+1,c_l = γ_j,k,l + λ_j,k,        l = 1, 2, 3     (eq. 15)
///              λ_j+1,c_0 = (λ_j,k − Σ_{l≥1} w_l λ_j+1,c_l) / w_0   (eq. 16; 4λ − Σ: eq. 17)
/// \endcode
/// with w_l = α(c_l) / Σ_m α(c_m) from a weighting policy (weighting.h), computed
/// once into a `Transform_weights` (Transform_weights.h).
/// Normalising by the children's sum (not a separate parent area) makes
/// analysis a convex combination and synthesis its exact inverse.
///
/// Usage:
/// \code
///   Icosahedral_hierarchy h(J);
///   auto w = make_transform_weights(h, Spherical_area());
///   auto m = analyze(values.begin(), values.end(), w);      // J inferred from the size
///   std::vector<T> level3 = synthesize(m, 3, w);             // λ_3
///   analyze_into(values, w, m);                              // again, reusing m's storage
///   synthesize_into(m, J, w, out);                           // into a reused vector
/// \endcode
/// Cost: one pass over the data (levels fused in cache-sized subtrees; the kernels
/// are in internal/Bio_haar/), timed against a memcpy of the values in
/// benchmark/README.md.
#ifndef CGAL_SPHERICAL_WAVELET_BIO_HAAR_TRANSFORM_H
#define CGAL_SPHERICAL_WAVELET_BIO_HAAR_TRANSFORM_H

#include <CGAL/Spherical_wavelet/Multiresolution_coefficients.h>
#include <CGAL/Spherical_wavelet/Transform_weights.h>
#include <CGAL/Spherical_wavelet/Value_traits.h>
#include <CGAL/Spherical_wavelet/internal/Bio_haar/transform_kernels.h>
#include <CGAL/Spherical_wavelet/internal/concurrency.h>

#include <CGAL/tags.h>

#include <cstddef>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletTransform
 *  @{ */

/// \brief Analysis from level J down to level `coarsest` (default 0).
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`: TBB, with the same result bitwise
/// \param first,last the F_J scaling coefficients λ_J (J is inferred from the size)
/// \param w child weights covering level J
/// \param coarsest the coarsest level c of the result (0 ≤ c ≤ J)
/// \throws Invalid_input on a size that is not 20·4^J or weights not covering J
///
/// Cost: one pass over the data (levels are fused in cache-sized subtrees).
/// `analyze_into` reuses the caller's storage instead of allocating the result.
template <class ConcurrencyTag = CGAL::Sequential_tag, class InputIterator,
          class T = typename std::iterator_traits<InputIterator>::value_type, class VT = Value_traits<T>>
Multiresolution_coefficients<T> analyze(InputIterator first, InputIterator last, const Transform_weights& w,
                                        int coarsest = 0) {
  Multiresolution_coefficients<T> m;
  internal::with_random_access<T, VT>(first, last, [&](auto it, std::size_t n) {
    const int J = internal::level_of_size(n, "analyze");
    internal::check_analysis(J, coarsest, w);
    m = internal::Coefficients_access::for_overwrite<T>(coarsest, J); // no zero fill: the analysis writes all
    internal::analyze_checked<T, VT>(it, J, coarsest, w, m, internal::is_parallel<ConcurrencyTag>());
  });
  return m;
}

/// Analysis of a container of F_J values.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Range>
auto analyze(const Range& values, const Transform_weights& w, int coarsest = 0) {
  return analyze<ConcurrencyTag>(std::begin(values), std::end(values), w, coarsest);
}

/// \brief `analyze` into existing coefficients `m`, whose storage is reused when
/// it already has levels `coarsest`..J (no allocation, no page faults: the fast
/// path for repeated transforms). The input must not overlap `m`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class InputIterator, class T, class VT = Value_traits<T>>
void analyze_into(InputIterator first, InputIterator last, const Transform_weights& w,
                  Multiresolution_coefficients<T>& m, int coarsest = 0) {
  internal::with_random_access<T, VT>(first, last, [&](auto it, std::size_t n) {
    const int J = internal::level_of_size(n, "analyze");
    internal::check_analysis(J, coarsest, w);
    if (m.coarsest_level() != coarsest || m.finest_level() != J || m.size() != n)
      m = internal::Coefficients_access::for_overwrite<T>(coarsest, J);
    internal::analyze_checked<T, VT>(it, J, coarsest, w, m, internal::is_parallel<ConcurrencyTag>());
  });
}

/// `analyze_into` for a container of F_J values.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Range, class T>
void analyze_into(const Range& values, const Transform_weights& w, Multiresolution_coefficients<T>& m,
                  int coarsest = 0) {
  analyze_into<ConcurrencyTag>(std::begin(values), std::end(values), w, m, coarsest);
}

/// \brief Synthesis into `out` (resized to F_level; its storage is reused when it
/// already has that size): the scaling coefficients λ_j of level `level`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class T, class VT = Value_traits<T>>
void synthesize_into(const Multiresolution_coefficients<T>& m, int level, const Transform_weights& w,
                     std::vector<T>& out) {
  internal::check_synthesis(m, level, w);
  internal::resize_for_overwrite(out, number_of_facets(level)); // the synthesis writes every value
  internal::fused_synthesis<T, VT>(m.data().data(), m.coarsest_level(), level, w, out.data(),
                                   internal::is_parallel<ConcurrencyTag>());
}

/// \brief Synthesis: the scaling coefficients λ_j of level `level` (coarsest ≤ j ≤ J)
/// from the coefficients (partial reconstruction for j < J). One pass over the
/// data; `synthesize_into` reuses the caller's storage. `ConcurrencyTag` as in `analyze`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class T, class VT = Value_traits<T>>
std::vector<T> synthesize(const Multiresolution_coefficients<T>& m, int level, const Transform_weights& w) {
  std::vector<T> out;
  synthesize_into<ConcurrencyTag, T, VT>(m, level, w, out);
  return out;
}

/// The finest level λ_J of a set of coefficients.
template <class ConcurrencyTag = CGAL::Sequential_tag, class T>
std::vector<T> synthesize(const Multiresolution_coefficients<T>& m, const Transform_weights& w) {
  return synthesize<ConcurrencyTag>(m, m.finest_level(), w);
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
