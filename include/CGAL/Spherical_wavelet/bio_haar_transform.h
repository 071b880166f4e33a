// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bio_haar_transform.h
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
/// with w_l = α(c_l) / Σ_m α(c_m) from a weighting policy (weighting.h).
/// Normalising by the children's sum (not a separate parent area) makes
/// analysis a convex combination and synthesis its exact inverse.
///
/// Usage:
/// \code
///   Icosahedral_hierarchy h(J);
///   auto w = make_transform_weights(h, Spherical_area());
///   auto m = analyze(values.begin(), values.end(), w);      // J inferred from the size
///   std::vector<T> level3 = synthesize(m, 3, w);             // λ_3
/// \endcode
#ifndef CGAL_SPHERICAL_WAVELET_BIO_HAAR_TRANSFORM_H
#define CGAL_SPHERICAL_WAVELET_BIO_HAAR_TRANSFORM_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_coefficients.h>
#include <CGAL/Spherical_wavelet/Value_traits.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/weighting.h>

#include <cstddef>
#include <iterator>
#include <type_traits>
#include <string>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Spherical_wavelet {

/// \brief Normalised child weights w_l of every parent, for levels 1..J, computed
/// once from a weighting policy (areas depend only on the hierarchy, DESIGN §3).
/// Uniform weights store nothing.
class Transform_weights {
public:
  Transform_weights() = default;
  /// Uniform weights (eqs 13, 17) to level `finest_level`; needs no hierarchy.
  explicit Transform_weights(int finest_level) : finest_(finest_level), name_("uniform") {}

  /// Weights of `policy` (a `WeightingPolicy`, weighting.h) for levels 1..`finest_level`
  /// (default: the hierarchy's J), each child's α divided by the sum over its siblings.
  /// \throws Invalid_input if `finest_level` > J or the policy gives a weight that is
  ///         not positive and finite.
  template <class Policy>
  Transform_weights(const Icosahedral_hierarchy& h, const Policy& policy, int finest_level = -1)
      : finest_(finest_level < 0 ? h.max_level() : finest_level), name_(policy.name()) {
    if (finest_ > h.max_level())
      throw Invalid_input("Transform_weights: level " + std::to_string(finest_) + " exceeds the hierarchy's " +
                          std::to_string(h.max_level()));
    if (Policy::is_uniform) return;
    child_.resize(std::size_t(finest_) + 1);
    for (int j = 1; j <= finest_; ++j) {
      std::vector<double> a = policy.facet_areas(h, j);
      for (std::size_t k = 0; k < a.size(); k += 4) {
        const double s = a[k] + a[k + 1] + a[k + 2] + a[k + 3];
        if (!(a[k] > 0 && a[k + 1] > 0 && a[k + 2] > 0 && a[k + 3] > 0) || !std::isfinite(s))
          throw Invalid_input("Transform_weights: policy '" + name_ + "' gave a non-positive weight at level " +
                              std::to_string(j) + ", facet " + std::to_string(k));
        for (int l = 0; l < 4; ++l) a[k + l] /= s;
      }
      child_[j] = std::move(a);
    }
  }

  /// The finest level the weights cover.
  int finest_level() const { return finest_; }
  /// True for eqs 13/17 (w = 1/4, nothing stored).
  bool is_uniform() const { return child_.empty(); }
  /// The policy's `name()`: "uniform", "planar", "spherical", "exact" or "user".
  const std::string& name() const { return name_; }
  /// w of the 4 children of parent k of level j−1 (nullptr when uniform).
  const double* child_weights(int child_level, std::size_t parent) const {
    return child_.empty() ? nullptr : child_[child_level].data() + 4 * parent;
  }

private:
  int finest_ = 0;
  std::string name_ = "uniform";
  std::vector<std::vector<double>> child_;
};

/// Convenience: `Transform_weights(h, policy)`.
template <class Policy, std::enable_if_t<std::is_class<Policy>::value, int> = 0>
Transform_weights make_transform_weights(const Icosahedral_hierarchy& h, const Policy& policy, int finest_level = -1) {
  return Transform_weights(h, policy, finest_level);
}

/// \brief Weights of a built-in policy chosen at run time by its `name()`:
/// "uniform", "planar", "spherical" or "exact" (exact at 128 bits).
/// \throws Invalid_input on any other name.
inline Transform_weights make_transform_weights(const Icosahedral_hierarchy& h, const std::string& name,
                                                int finest_level = -1) {
  if (name == "uniform") return Transform_weights(h, Uniform(), finest_level);
  if (name == "planar") return Transform_weights(h, Planar_area(), finest_level);
  if (name == "spherical") return Transform_weights(h, Spherical_area(), finest_level);
  if (name == "exact") return Transform_weights(h, Exact_spherical_area(), finest_level);
  throw Invalid_input("unknown weighting '" + name + "' (expected uniform, planar, spherical or exact)");
}

namespace internal {

inline int level_of_size(std::size_t n, const char* who) {
  for (int j = 0; j <= maximum_supported_level; ++j)
    if (number_of_facets(j) == n) return j;
  throw Invalid_input(std::string(who) + ": " + std::to_string(n) + " values is not 20·4^j for any level j");
}

template <class F>
void for_range(std::size_t n, bool parallel, const F& f) {
#ifdef CGAL_LINKED_WITH_TBB
  if (parallel && n >= 4096) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048),
                      [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
    return;
  }
#else
  (void)parallel;
#endif
  f(std::size_t(0), n);
}

/// One analysis step (eqs 12/13, 14): `fine` has 4·n values; writes n values to
/// `coarse` and 3·n to `details`. `w` null for uniform weights.
template <class T, class VT = Value_traits<T>>
void analysis_step(const T* fine, std::size_t n, const Transform_weights& w, int fine_level, T* coarse, T* details,
                   bool parallel) {
  for_range(n, parallel, [&](std::size_t b, std::size_t e) {
    if (w.is_uniform()) {
      for (std::size_t k = b; k < e; ++k) {
        const T* c = fine + 4 * k;
        // eq. 13: mean of the 4 children
        const T l = VT::scale(0.25, VT::add(VT::add(c[0], c[1]), VT::add(c[2], c[3])));
        coarse[k] = l;
        for (int i = 1; i < 4; ++i) details[3 * k + i - 1] = VT::sub(c[i], l); // eq. 14
      }
    } else {
      for (std::size_t k = b; k < e; ++k) {
        const T* c = fine + 4 * k;
        const double* wl = w.child_weights(fine_level, k);
        // eq. 12: area-weighted mean of the 4 children
        const T l = VT::add(VT::add(VT::scale(wl[0], c[0]), VT::scale(wl[1], c[1])),
                            VT::add(VT::scale(wl[2], c[2]), VT::scale(wl[3], c[3])));
        coarse[k] = l;
        for (int i = 1; i < 4; ++i) details[3 * k + i - 1] = VT::sub(c[i], l); // eq. 14
      }
    }
  });
}

/// One synthesis step (eqs 15, 16/17): inverse of analysis_step.
template <class T, class VT = Value_traits<T>>
void synthesis_step(const T* coarse, const T* details, std::size_t n, const Transform_weights& w, int fine_level,
                    T* fine, bool parallel) {
  for_range(n, parallel, [&](std::size_t b, std::size_t e) {
    if (w.is_uniform()) {
      for (std::size_t k = b; k < e; ++k) {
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
      for (std::size_t k = b; k < e; ++k) {
        const T& l = coarse[k];
        const T* d = details + 3 * k;
        const double* wl = w.child_weights(fine_level, k);
        T* c = fine + 4 * k;
        c[1] = VT::add(d[0], l); // eq. 15
        c[2] = VT::add(d[1], l);
        c[3] = VT::add(d[2], l);
        // eq. 16: λ_c0 = (λ − Σ w_l λ_cl)/w_0 = λ − (Σ_{l≥1} w_l γ_l)/w_0, since Σ w = 1
        const T s = VT::add(VT::add(VT::scale(wl[1], d[0]), VT::scale(wl[2], d[1])), VT::scale(wl[3], d[2]));
        c[0] = VT::sub(l, VT::scale(1.0 / wl[0], s));
      }
    }
  });
}

} // namespace internal

/// \brief Analysis from level J down to level `coarsest` (default 0).
/// \param first,last the F_J scaling coefficients λ_J (J is inferred from the size)
/// \param w child weights covering level J
/// \param coarsest the coarsest level c of the result (0 ≤ c ≤ J)
/// \param parallel use TBB when the package was built with it
/// \throws Invalid_input on a size that is not 20·4^J or weights not covering J
template <class InputIterator, class T = typename std::iterator_traits<InputIterator>::value_type,
          class VT = Value_traits<T>>
Multiresolution_coefficients<T> analyze(InputIterator first, InputIterator last, const Transform_weights& w,
                                        int coarsest = 0, bool parallel = false) {
  std::vector<T> fine(first, last);
  const int J = internal::level_of_size(fine.size(), "analyze");
  if (coarsest < 0 || coarsest > J)
    throw Invalid_input("analyze: coarsest level " + std::to_string(coarsest) + " not in [0, " + std::to_string(J) + "]");
  if (!w.is_uniform() && w.finest_level() < J)
    throw Invalid_input("analyze: weights cover levels to " + std::to_string(w.finest_level()) + ", data is level " +
                        std::to_string(J));
  Multiresolution_coefficients<T> m(coarsest, J);
  T* out = m.data().data();
  if (J == coarsest) {
    std::copy(fine.begin(), fine.end(), out);
    return m;
  }
  // λ_j ping-pongs between two buffers; details go straight to their slots.
  std::vector<T> coarse(number_of_facets(J - 1));
  for (int j = J - 1; j >= coarsest; --j) {
    const std::size_t n = number_of_facets(j);
    T* dst = (j == coarsest) ? out : coarse.data();
    internal::analysis_step<T, VT>(fine.data(), n, w, j + 1, dst, out + number_of_facets(j), parallel);
    if (j != coarsest) {
      fine.resize(n);
      std::copy(coarse.begin(), coarse.begin() + std::ptrdiff_t(n), fine.begin());
    }
  }
  return m;
}

/// Analysis of a container of F_J values.
template <class Range>
auto analyze(const Range& values, const Transform_weights& w, int coarsest = 0, bool parallel = false) {
  return analyze(std::begin(values), std::end(values), w, coarsest, parallel);
}

/// \brief Synthesis: the scaling coefficients λ_j of level `level` (coarsest ≤ j ≤ J)
/// from the coefficients (partial reconstruction for j < J).
template <class T, class VT = Value_traits<T>>
std::vector<T> synthesize(const Multiresolution_coefficients<T>& m, int level, const Transform_weights& w,
                          bool parallel = false) {
  if (level < m.coarsest_level() || level > m.finest_level())
    throw Invalid_input("synthesize: level " + std::to_string(level) + " not in [" +
                        std::to_string(m.coarsest_level()) + ", " + std::to_string(m.finest_level()) + "]");
  if (!w.is_uniform() && w.finest_level() < level)
    throw Invalid_input("synthesize: weights cover levels to " + std::to_string(w.finest_level()) +
                        ", asked for level " + std::to_string(level));
  const T* in = m.data().data();
  std::vector<T> cur(in, in + number_of_facets(m.coarsest_level()));
  std::vector<T> next;
  for (int j = m.coarsest_level(); j < level; ++j) {
    const std::size_t n = number_of_facets(j);
    next.resize(4 * n);
    internal::synthesis_step<T, VT>(cur.data(), in + number_of_facets(j), n, w, j + 1, next.data(), parallel);
    cur.swap(next);
  }
  return cur;
}

/// The finest level λ_J of a set of coefficients.
template <class T>
std::vector<T> synthesize(const Multiresolution_coefficients<T>& m, const Transform_weights& w, bool parallel = false) {
  return synthesize(m, m.finest_level(), w, parallel);
}

} // namespace Spherical_wavelet
} // namespace CGAL

#endif
