// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// The machinery of the detail filters (denoise.h): per-value detail norms, the
// noise estimates σ_j (MAD), the level rules, the automatic choice of levels, and
// hard or soft thresholding of the normal components or of whole vectors.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_DENOISE_THRESHOLDS_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_DENOISE_THRESHOLDS_H

#include <CGAL/Spherical_wavelet/Denoise_report.h>
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_coefficients.h>
#include <CGAL/Spherical_wavelet/Transform_weights.h>
#include <CGAL/Spherical_wavelet/Value_traits.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/Spherical_wavelet/internal/memory.h>
#include <CGAL/Spherical_wavelet/parameters.h>

#include <CGAL/Point_3.h>
#include <CGAL/Vector_3.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {

namespace internal {
namespace denoise {

/// Norm and dimension of a detail value, for the thresholds and the MAD rule.
template <class T, class = void>
struct Detail_traits {
  static_assert(sizeof(T) == 0, "denoise: no Detail_traits for this value type "
                                "(supported: double, float, std::array<FT,N>, CGAL::Point_3, CGAL::Vector_3)");
};
template <class T>
struct Detail_traits<T, std::enable_if_t<std::is_floating_point<T>::value>> {
  static constexpr int dimension = 1;
  static double norm(const T& a) { return std::abs(double(a)); }
};
template <class FT, std::size_t N>
struct Detail_traits<std::array<FT, N>> {
  static constexpr int dimension = int(N);
  static double norm(const std::array<FT, N>& a) {
    double s = 0;
    for (std::size_t i = 0; i < N; ++i) s += CGAL::to_double(a[i]) * CGAL::to_double(a[i]);
    return std::sqrt(s);
  }
};
template <class K>
struct Detail_traits<CGAL::Point_3<K>> {
  static constexpr int dimension = 3;
  static double norm(const CGAL::Point_3<K>& p) {
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
    return std::sqrt(x * x + y * y + z * z);
  }
};
template <class K>
struct Detail_traits<CGAL::Vector_3<K>> {
  static constexpr int dimension = 3;
  static double norm(const CGAL::Vector_3<K>& p) {
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
    return std::sqrt(x * x + y * y + z * z);
  }
};

template <class T>
struct is_point_3 : std::false_type {};
template <class K>
struct is_point_3<CGAL::Point_3<K>> : std::true_type {};

/// Median of |χ_d| for a d-vector of independent N(0,1) coordinates: the
/// divisor that turns the median detail norm into σ (d = 1: the MAD's 0.6745).
inline double chi_median(int d) {
  if (d == 1) return 0.6744897501960817;
  if (d == 2) return 1.1774100225154747; // √(2 ln 2)
  if (d == 3) return 1.5381722544550522; // √(median χ²_3 = 2.365974)
  const double a = 1.0 - 2.0 / (9.0 * d);   // Wilson–Hilferty, < 0.1 % off for d ≥ 4
  return std::sqrt(d * a * a * a);
}

/// Median of the values (reordered in place), 0 for none. The upper median for an
/// even count: the estimate needs no interpolation at these sizes.
inline double median_in_place(std::vector<double>& v) {
  if (v.empty()) return 0;
  auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

inline std::string range_text(int c, int J) {
  return std::to_string(c) + ".." + std::to_string(J - 1);
}

/// Sorted, duplicate-free detail levels, each checked against [c, J−1].
inline std::vector<int> checked_levels(const std::vector<int>& levels, int c, int J, const char* who) {
  std::set<int> s;
  for (int j : levels) {
    if (J == c)
      throw Invalid_input(std::string(who) + ": level " + std::to_string(j) + " has no details (the model has only level " +
                          std::to_string(c) + ")");
    if (j < c || j >= J)
      throw Invalid_input(std::string(who) + ": level " + std::to_string(j) + " has no details (detail levels are " +
                          range_text(c, J) + ": level j holds what level j+1 adds)");
    s.insert(j);
  }
  return std::vector<int>(s.begin(), s.end());
}

/// A fixed threshold or the universal rule, checked.
struct Threshold_choice {
  bool universal = true;
  double value = 1.0; // the factor when universal, else the threshold
};

inline Threshold_choice make_choice(const Universal_threshold& u, const char* who) {
  if (!(u.factor > 0) || !std::isfinite(u.factor))
    throw Invalid_input(std::string(who) + ": the universal threshold's factor must be positive and finite, got " +
                        std::to_string(u.factor));
  return {true, u.factor};
}
template <class V, std::enable_if_t<std::is_arithmetic<V>::value, int> = 0>
Threshold_choice make_choice(const V& v, const char* who) {
  const double t = double(v);
  if (!(t >= 0) || !std::isfinite(t))
    throw Invalid_input(std::string(who) + ": the threshold must be finite and >= 0, got " + std::to_string(t));
  return {false, t};
}

/// Everything a threshold pass needs, read once from the named parameters.
struct Threshold_settings {
  Threshold_choice choice;
  bool soft = false;
  Level_scaling scaling = Level_scaling::Per_level;
  Geometry_details geometry = Geometry_details::Normal_component;
  std::vector<int> levels; // empty: the default levels
  bool levels_given = false;
  std::vector<int> skip;   // levels already zeroed: not thresholded
  std::uint64_t memory_limit = 0;
};

/// The threshold t_j of level j from σ_j; `ref` is the reference level (the
/// finest not zeroed, normally J−1) and σ_ref its σ̂.
inline double level_threshold(const Threshold_settings& s, int j, int ref, double sigma_j, double sigma_ref,
                              std::size_t n) {
  if (s.choice.universal)
    return s.choice.value * sigma_j * std::sqrt(2.0 * std::log(double(std::max<std::size_t>(n, 2))));
  switch (s.scaling) { // a fixed t is the reference level's threshold, scaled like σ
  case Level_scaling::None: return s.choice.value;
  case Level_scaling::Halving: return s.choice.value * std::ldexp(1.0, j - ref);
  default: return sigma_ref > 0 ? s.choice.value * sigma_j / sigma_ref : s.choice.value;
  }
}

/// σ_j under the chosen scaling, from this level's own estimate and the reference's.
inline double level_sigma(const Threshold_settings& s, int j, int ref, double own, double sigma_ref) {
  switch (s.scaling) {
  case Level_scaling::None: return sigma_ref;
  case Level_scaling::Halving: return sigma_ref * std::ldexp(1.0, j - ref);
  default: return own;
  }
}

/// Unit normal of parent k of level j: the plane through λ_j of its 3
/// edge-neighbors; the direction from the level's centroid when that plane is
/// degenerate; zero when both are.
template <class P>
std::array<double, 3> parent_normal(const std::vector<P>& lambda, const Icosahedral_hierarchy::Neighbors& N, std::size_t k,
                                    const std::array<double, 3>& centroid) {
  auto xyz = [&](std::size_t i) {
    const P& p = lambda[i];
    return std::array<double, 3>{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  };
  V3 n;
  if (unit_triangle_normal(xyz(N[0]), xyz(N[1]), xyz(N[2]), n)) return n;
  const V3 r = sub(xyz(k), centroid);
  return norm(r) > 0 ? unit(r) : V3{{0, 0, 0}};
}

template <class P>
std::array<double, 3> centroid_of(const std::vector<P>& lambda) {
  std::array<double, 3> c{0, 0, 0};
  for (const P& p : lambda) {
    c[0] += CGAL::to_double(p.x());
    c[1] += CGAL::to_double(p.y());
    c[2] += CGAL::to_double(p.z());
  }
  const double inv = lambda.empty() ? 0.0 : 1.0 / double(lambda.size());
  return {c[0] * inv, c[1] * inv, c[2] * inv};
}

/// New value of a scalar under the rule: hard keeps |d| > t, soft shrinks by t.
inline double shrink(double d, double t, bool soft) {
  if (!(std::abs(d) > t)) return 0.0;
  if (!soft) return d;
  return d > 0 ? d - t : d + t;
}

/// Vector-norm thresholding of one level (any value type).
template <class T>
void threshold_vector_level(T* first, T* last, double t, bool soft, Level_filter_report& r) {
  using VT = Value_traits<T>;
  for (T* g = first; g != last; ++g) {
    const double a = Detail_traits<T>::norm(*g);
    if (!(a > t)) {
      if (a != 0) {
        *g = VT::zero();
        ++r.zeroed;
      }
    } else if (soft && t > 0) {
      *g = VT::scale((a - t) / a, *g); // shrink the norm, keep the direction
      ++r.shrunk;
    }
  }
}

/// Normal components γ·n of the details of level j (n per parent).
template <class P>
void normal_components(const P* details, const std::vector<std::array<double, 3>>& n, std::vector<double>& out) {
  out.resize(3 * n.size());
  for (std::size_t k = 0; k < n.size(); ++k)
    for (int l = 0; l < 3; ++l) {
      const P& g = details[3 * k + std::size_t(l)];
      out[3 * k + std::size_t(l)] =
          CGAL::to_double(g.x()) * n[k][0] + CGAL::to_double(g.y()) * n[k][1] + CGAL::to_double(g.z()) * n[k][2];
    }
}

template <class P>
std::vector<std::array<double, 3>> level_normals(const std::vector<P>& lambda, const Icosahedral_hierarchy& h, int j) {
  const auto& N = h.neighbors(j);
  const auto c = centroid_of(lambda);
  std::vector<std::array<double, 3>> n(lambda.size());
  for (std::size_t k = 0; k < n.size(); ++k) n[k] = parent_normal(lambda, N[k], k, c);
  return n;
}

inline double mad_sigma(std::vector<double> values, int dimension) {
  for (double& v : values) v = std::abs(v);
  return median_in_place(values) / chi_median(dimension);
}

template <class T>
double vector_sigma(const T* first, const T* last) {
  std::vector<double> a;
  a.reserve(std::size_t(last - first));
  for (const T* g = first; g != last; ++g) a.push_back(Detail_traits<T>::norm(*g));
  return median_in_place(a) / chi_median(Detail_traits<T>::dimension);
}

/// Statistics of the unfiltered details of one level: σ̂ (MAD rule) and, for
/// the geometry's normal components, |mean| / σ̂ (the curvature's signature:
/// on a curved surface the children sit systematically on one side of their
/// parent's plane; noise has no side).
struct Level_stats {
  double sigma = 0;
  double bias = 0;
};

/// The automatic choice never goes below this level: the details of level 2 (320
/// parents, cells of about 11°) are the object's shape (doc/denoising.md), even
/// where the noise tests below do not see it (saddles hide the curvature bias).
constexpr int lowest_automatic_level = 3;
} // namespace denoise
} // namespace internal

namespace internal {
namespace denoise {

/// Bias above which a level is taken as signal (shape), not noise: the value that
/// separates the noise-dominated levels from the first signal-dominated one in
/// doc/denoising.md; saddle-rich shapes can hide the bias, hence also the level floor.
constexpr double signal_bias = 0.1;

/// σ̂ and bias of the normal components of levels `lowest`..`highest` (one
/// synthesis pass from the coarsest level; normals from the unfiltered λ_j).
template <class P>
std::vector<Level_stats> normal_stats(const Multiresolution_coefficients<P>& m, const Transform_weights& w,
                                      const Icosahedral_hierarchy& h, int lowest, int highest) {
  const int c = m.coarsest_level(), J = m.finest_level();
  std::vector<Level_stats> st(static_cast<std::size_t>(J));
  std::vector<P> lambda(m.data().begin(), m.data().begin() + std::ptrdiff_t(number_of_facets(c))), next;
  std::vector<double> comp;
  for (int j = c; j <= highest; ++j) {
    if (j >= lowest) {
      normal_components(m.details_begin(j), level_normals(lambda, h, j), comp);
      double mean = 0;
      for (double v : comp) mean += v;
      mean /= double(comp.size());
      st[std::size_t(j)].sigma = mad_sigma(comp, 1);
      st[std::size_t(j)].bias = st[std::size_t(j)].sigma > 0 ? std::abs(mean) / st[std::size_t(j)].sigma : 0;
    }
    if (j < highest) {
      next.resize(4 * lambda.size());
      internal::synthesis_step<P, Value_traits<P>>(lambda.data(), m.details_begin(j), lambda.size(), w, j + 1,
                                                   next.data(), false);
      lambda.swap(next);
    }
  }
  return st;
}

template <class T>
std::vector<Level_stats> vector_stats(const Multiresolution_coefficients<T>& m, int lowest, int highest) {
  std::vector<Level_stats> st(static_cast<std::size_t>(m.finest_level()));
  for (int j = std::max(lowest, m.coarsest_level()); j <= highest; ++j)
    st[std::size_t(j)].sigma = vector_sigma(m.details_begin(j), m.details_end(j));
  return st;
}

/// The automatic levels: from the finest level not zeroed towards coarser ones,
/// while the level still looks like noise: for the geometry bias_j ≤
/// `signal_bias`, and below the first level σ̂_j ≤ σ̂ of the level above it
/// (averaging never makes noise larger toward coarse levels; shape signal grows
/// 4× a level). Stops at the first level that fails, so that a model whose
/// finest details are already shape (a coarse fit) is left alone.
inline std::vector<int> automatic_levels(const std::vector<Level_stats>& st, int c, int J,
                                         const std::vector<int>& skip) {
  std::vector<int> r;
  const Level_stats* above = nullptr;
  for (int j = J - 1; j >= std::max(c, lowest_automatic_level); --j) {
    if (std::binary_search(skip.begin(), skip.end(), j)) continue;
    const Level_stats& s = st[std::size_t(j)];
    if (s.bias > signal_bias || (above && s.sigma > above->sigma)) break;
    r.push_back(j);
    above = &s;
  }
  std::reverse(r.begin(), r.end());
  return r;
}

/// Filters the chosen levels with the per-level thresholds. `normal`: the
/// geometric rule (coarse to fine: λ_j synthesised level by level from the
/// already-filtered coarser levels, so that each level's normals come from the
/// denoised surface above it); otherwise the vector-norm rule.
template <class T>
std::vector<Level_filter_report> threshold_levels(Multiresolution_coefficients<T>& m, const Transform_weights& w,
                                                  const Threshold_settings& s, const std::vector<int>& levels,
                                                  int ref, double sigma_ref, const Icosahedral_hierarchy* h) {
  std::vector<Level_filter_report> out;
  const int c = m.coarsest_level();
  if constexpr (is_point_3<T>::value) {
    if (h) {
      std::vector<T> lambda(m.data().begin(), m.data().begin() + std::ptrdiff_t(number_of_facets(c))), next;
      std::vector<double> comp;
      for (int j = c; j <= levels.back(); ++j) {
        if (std::binary_search(levels.begin(), levels.end(), j)) {
          const auto n = level_normals(lambda, *h, j);
          T* d = m.details_begin(j);
          normal_components(d, n, comp);
          Level_filter_report r;
          r.level = j;
          r.coefficients = comp.size();
          r.sigma = level_sigma(s, j, ref, s.scaling == Level_scaling::Per_level ? mad_sigma(comp, 1) : 0, sigma_ref);
          r.threshold = level_threshold(s, j, ref, r.sigma, sigma_ref, comp.size());
          for (std::size_t i = 0; i < comp.size(); ++i) {
            const double dn = comp[i], nd = shrink(dn, r.threshold, s.soft);
            if (nd == dn) continue; // untouched details stay bitwise the same
            const auto& nk = n[i / 3];
            const double e = nd - dn; // move along the normal only: the tangential part is kept
            d[i] = T(CGAL::to_double(d[i].x()) + e * nk[0], CGAL::to_double(d[i].y()) + e * nk[1],
                     CGAL::to_double(d[i].z()) + e * nk[2]);
            if (nd == 0) ++r.zeroed;
            else ++r.shrunk;
          }
          out.push_back(r);
        }
        if (j < levels.back()) {
          next.resize(4 * lambda.size());
          internal::synthesis_step<T, Value_traits<T>>(lambda.data(), m.details_begin(j), lambda.size(), w, j + 1,
                                                       next.data(), false);
          lambda.swap(next);
        }
      }
      return out;
    }
  }
  (void)w;
  (void)h;
  (void)c;
  for (int j : levels) {
    Level_filter_report r;
    r.level = j;
    r.coefficients = std::size_t(m.details_end(j) - m.details_begin(j));
    const double own =
        s.scaling == Level_scaling::Per_level ? vector_sigma(m.details_begin(j), m.details_end(j)) : 0;
    r.sigma = level_sigma(s, j, ref, own, sigma_ref);
    r.threshold = level_threshold(s, j, ref, r.sigma, sigma_ref, r.coefficients);
    threshold_vector_level(m.details_begin(j), m.details_end(j), r.threshold, s.soft, r);
    out.push_back(r);
  }
  return out;
}

/// Checks the explicit levels of `s` (if any) against `m`.
template <class T>
void check_threshold_levels(const Multiresolution_coefficients<T>& m, const Threshold_settings& s, const char* who) {
  if (s.levels_given) checked_levels(s.levels, m.coarsest_level(), m.finest_level(), who);
}

/// The whole threshold pass: levels (explicit minus zeroed, or automatic),
/// the reference σ (of the finest level not zeroed), then the filtering.
template <class T>
std::vector<Level_filter_report> threshold_any(Multiresolution_coefficients<T>& m, const Transform_weights& w,
                                               const Threshold_settings& s, const char* who) {
  const int c = m.coarsest_level(), J = m.finest_level();
  std::vector<int> levels;
  if (s.levels_given) {
    for (int j : checked_levels(s.levels, c, J, who))
      if (!std::binary_search(s.skip.begin(), s.skip.end(), j)) levels.push_back(j);
    if (levels.empty()) return {};
  }
  int ref = J - 1; // the reference level: the finest one not zeroed
  while (ref >= c && std::binary_search(s.skip.begin(), s.skip.end(), ref)) --ref;
  if (ref < c) return {}; // every level zeroed, or no detail level at all
  bool normal = false;
  if constexpr (is_point_3<T>::value) normal = s.geometry == Geometry_details::Normal_component;
  const bool need_ref = s.scaling != Level_scaling::Per_level || !s.choice.universal;
  // statistics of the unfiltered details: every level for the automatic choice,
  // else only the reference level, when the rule needs its σ
  const int lowest = !s.levels_given ? c : (need_ref ? ref : J);
  const int highest = s.levels_given ? std::max(levels.back(), need_ref ? ref : c) : ref;
  std::unique_ptr<Icosahedral_hierarchy> h;
  if (normal) h.reset(new Icosahedral_hierarchy(highest, parameters::memory_limit(s.memory_limit)));
  std::vector<Level_stats> st;
  if (lowest < J) {
    if constexpr (is_point_3<T>::value) {
      if (normal) st = normal_stats(m, w, *h, lowest, ref);
      else st = vector_stats(m, lowest, ref);
    } else {
      st = vector_stats(m, lowest, ref);
    }
  }
  if (!s.levels_given) levels = automatic_levels(st, c, J, s.skip);
  if (levels.empty()) return {};
  const double sigma_ref = st.empty() ? 0 : st[std::size_t(ref)].sigma;
  return threshold_levels(m, w, s, levels, ref, sigma_ref, h.get());
}

template <class NamedParameters>
Threshold_settings read_threshold_settings(const NamedParameters& np, const char* who) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Threshold_settings s;
  const auto th = get_parameter(np, internal_np::threshold);
  using Th = std::decay_t<decltype(th)>;
  if constexpr (std::is_same<Th, CGAL::internal_np::Param_not_found>::value) s.choice = make_choice(Universal_threshold(), who);
  else s.choice = make_choice(th, who);
  s.soft = choose_parameter(get_parameter(np, internal_np::soft_threshold), false);
  s.scaling = choose_parameter(get_parameter(np, internal_np::level_scaling), Level_scaling::Per_level);
  s.geometry = choose_parameter(get_parameter(np, internal_np::geometry_details), Geometry_details::Normal_component);
  const auto lv = get_parameter(np, internal_np::threshold_levels);
  if constexpr (!std::is_same<std::decay_t<decltype(lv)>, CGAL::internal_np::Param_not_found>::value) {
    s.levels.assign(std::begin(lv), std::end(lv));
    s.levels_given = true;
  }
  s.memory_limit = choose_parameter(get_parameter(np, internal_np::memory_limit), std::uint64_t(0));
  return s;
}

template <class NamedParameters>
bool has_threshold(const NamedParameters& np) {
  using Th = std::decay_t<decltype(parameters::get_parameter(np, internal_np::threshold))>;
  return !std::is_same<Th, CGAL::internal_np::Param_not_found>::value;
}

template <class NamedParameters>
std::vector<int> read_zero_levels(const NamedParameters& np) {
  const auto z = parameters::get_parameter(np, internal_np::zero_levels);
  if constexpr (std::is_same<std::decay_t<decltype(z)>, CGAL::internal_np::Param_not_found>::value) return {};
  else return std::vector<int>(std::begin(z), std::end(z));
}

} // namespace denoise
} // namespace internal

} // namespace Spherical_wavelet
} // namespace CGAL

#endif
