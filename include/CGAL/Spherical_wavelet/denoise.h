// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file denoise.h
/// \brief Acquisition-noise filtering in the wavelet domain (paper §6.1,
/// Figs 10–12; DESIGN §7): change the detail coefficients γ_j of chosen levels,
/// then synthesise to level J (or stop at a coarser level).
///
/// \code
///   namespace SW  = CGAL::Spherical_wavelet;
///   namespace SWP = CGAL::Spherical_wavelet::parameters;
///   auto model = SW::make_multiresolution_model(dome, "spherical");
///   // (a) the paper: "filtered at levels 2 and 3" of a level-4 model
///   SW::zero_detail_levels(model, {2, 3});
///   auto lambda4 = model.level_points(4);    // Fig. 11c; level_points(3): Fig. 11d
///   // (b) beyond the paper: universal threshold from a MAD noise estimate
///   SW::denoise(model2, SWP::threshold(SW::Universal_threshold()).soft_threshold(true));
/// \endcode
///
/// The rules (measured in doc/denoising.md):
/// - **Zeroing** the details of level j makes the 4 children of every parent of
///   level j equal to their parent (eqs 15, 16 with γ = 0), whatever the weighting.
/// - **Thresholding** keeps a detail whose magnitude exceeds t (hard) or shrinks
///   it by t (soft). For the geometry, by default only the component of γ along
///   the parent's surface normal (the normal of the plane through its 3
///   neighbors at level j) is thresholded and the tangential part is kept: the
///   tangential part is the parametrisation (where on the surface each child
///   sits, |γ| ≈ the child spacing, larger than the noise), not noise, and
///   thresholding the vector norm collapses children like zeroing does.
///   Attribute channels (color, normal) are thresholded on the vector norm.
/// - **Automatic threshold**: the universal threshold t_j = f·σ_j·√(2 ln n_j),
///   n_j = 3·F_j details at level j, σ_j from the median absolute value of the
///   details (MAD / 0.6745 for the scalar normal components; for d-vectors,
///   median |γ| / median of χ_d, 1.5382 for d = 3: one rotation-invariant σ).
/// - **Which levels** (automatic unless `threshold_levels` is given): from the
///   finest detail level J−1 towards coarser ones, while they still look like
///   noise: for the geometry |mean γ·n| ≤ 0.1·σ̂_j (curvature puts children on
///   one side of their parent's plane, noise does not), and σ̂_j not above the σ̂
///   of the level above it (averaging never makes noise grow toward coarse
///   levels, the shape's signal grows ×4 a level); never below level 3 (level 2
///   was shape on every cloud measured). If even J−1 fails, or J ≤ 3, nothing is
///   thresholded automatically (`threshold_levels` still forces any level).
///   On 15 fitted noisy shapes (J = 4..6) this picks the best set of finest
///   levels 14 times and is within 6 points of the best otherwise, never making
///   things worse; thresholding one level too coarse can cost +500 %.
/// - **Level scaling** of σ_j: by default each level's own MAD
///   (`Level_scaling::Per_level`). For white noise the details' noise halves per
///   coarser level (each parent averages 4 children; `Halving`), but the fitted
///   dome's noise is correlated by the fit and falls only ×0.75–0.95 a level, so
///   σ·2^{j−J+1} under-thresholds the coarser levels; one σ (`None`) over-thresholds
///   them when they carry signal.
#ifndef CGAL_SPHERICAL_WAVELET_DENOISE_H
#define CGAL_SPHERICAL_WAVELET_DENOISE_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_coefficients.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/Value_traits.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>
#include <CGAL/Spherical_wavelet/internal/memory.h>
#include <CGAL/Spherical_wavelet/name_tables.h>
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
#include <memory>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {

/// How the noise level σ_j of level j is obtained (named parameter `level_scaling`).
enum class Level_scaling {
  Per_level, ///< σ_j from the MAD of level j's own details (default: robust to the fit's correlated noise)
  Halving,   ///< σ_j = σ_{J−1}·2^{j−(J−1)}: the white-noise model (noise averaged over 4 children a level)
  None       ///< σ_j = σ_{J−1} at every level
};

/// Run-time names of the level scalings (the tool's `--scaling`; name_tables.h).
inline const Name_table<Level_scaling>& level_scaling_names() {
  static const Name_table<Level_scaling> t{
      {"per-level", Level_scaling::Per_level}, {"halving", Level_scaling::Halving}, {"none", Level_scaling::None}};
  return t;
}

/// Which part of a geometric detail is thresholded (named parameter `geometry_details`).
enum class Geometry_details {
  Normal_component, ///< γ·n only, n the parent's normal at level j; tangential part kept (default)
  Vector            ///< the norm |γ| of the whole 3-vector (soft: the norm is shrunk)
};

/// \brief The automatic (universal) threshold of Donoho–Johnstone: at level j,
/// t_j = `factor`·σ_j·√(2 ln n_j), n_j = number of details of level j.
/// Pass it to the named parameter `threshold`; `factor` > 1 is more severe.
struct Universal_threshold {
  double factor = 1.0; ///< multiplier of the universal value
  /// \param f multiplier of the universal value (positive, finite)
  explicit Universal_threshold(double f = 1.0) : factor(f) {}
};

/// What filtering did to one level of one channel.
struct Level_filter_report {
  int level = 0;                ///< detail level j (details between levels j and j+1)
  bool zeroed_level = false;    ///< all details of the level were set to zero
  std::size_t coefficients = 0; ///< 3·F_j details
  double sigma = 0;             ///< noise estimate σ_j used (0 for a zeroed level)
  double threshold = 0;         ///< t_j used (0 for a zeroed level)
  std::size_t zeroed = 0;       ///< details (or their normal components) set to zero
  std::size_t shrunk = 0;       ///< details shrunk but kept (soft thresholding)
};

/// What filtering did to one channel: "geometry" or an attribute channel's name.
struct Channel_filter_report {
  std::string channel;                    ///< "geometry" or the attribute channel's name
  std::vector<Level_filter_report> levels; ///< one entry per filtered level, coarse to fine
};

/// What `denoise()` did, the geometry first, then the channels by name.
using Denoise_report = std::vector<Channel_filter_report>;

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

/// The automatic choice never goes below this level: on every cloud measured
/// (15 synthetic shapes at J = 4..6, CGAL's kitten at J = 3, 4) the details of
/// level 2 (320 parents, cells of about 11°) were the object's shape, and
/// thresholding them cost 7 % to 500 %, although the noise tests below do not
/// always see it (the kitten's saddles hide the curvature bias).
constexpr int lowest_automatic_level = 3;
} // namespace denoise
} // namespace internal

/// The finest-first automatic choice of `threshold_details` and `denoise` never
/// thresholds a detail level below this one (level 2 was shape on every cloud measured).
constexpr int lowest_automatic_threshold_level = internal::denoise::lowest_automatic_level;

namespace internal {
namespace denoise {

/// Bias above which a level is taken as signal (shape), not noise: on 15 fitted
/// noisy shapes (doc/denoising.md) the noise-dominated levels showed ≤ 0.07 and
/// the first signal-dominated level of the convex ones ≥ 0.08; saddle-rich
/// shapes can hide it (the kitten's level 2: 0.03), hence also the level floor.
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

/// \brief Zeroes every detail of the given levels (paper §6.1: "filtered at
/// level 3" of a level-4 model zeroes γ_3; "levels 2 and 3" zeroes γ_2 and γ_3).
///
/// After it, synthesis gives each of the 4 children of a parent of a zeroed
/// level j exactly the parent's value (eq. 15: γ + λ = λ; eq. 16/17: λ − 0 = λ),
/// bitwise and whatever the weighting; zeroing levels j0..J−1 therefore gives
/// every facet of level J its ancestor's λ_j0. Levels below the lowest zeroed
/// one are untouched. An empty list changes nothing.
/// \param m coefficients of any value type
/// \param levels detail levels in [coarsest, J−1], any order, duplicates ignored
/// \throws Invalid_input naming the first level without details (nothing is changed then)
template <class T>
void zero_detail_levels(Multiresolution_coefficients<T>& m, const std::vector<int>& levels) {
  for (int j : internal::denoise::checked_levels(levels, m.coarsest_level(), m.finest_level(), "zero_detail_levels"))
    m.zero_details(j);
}

/// \brief `zero_detail_levels` on every channel of a model: the geometry and
/// each attribute channel (color, normal, ...). All levels are checked against
/// every channel before anything changes.
template <class K>
void zero_detail_levels(Multiresolution_model<K>& model, const std::vector<int>& levels) {
  internal::denoise::checked_levels(levels, model.geometry.coarsest_level(), model.geometry.finest_level(),
                                    "zero_detail_levels");
  for (const auto& [name, ch] : model.channels)
    internal::denoise::checked_levels(levels, ch.coarsest_level(), ch.finest_level(),
                                      ("zero_detail_levels (channel '" + name + "')").c_str());
  zero_detail_levels(model.geometry, levels);
  for (auto& [name, ch] : model.channels) zero_detail_levels(ch, levels);
}

/// \brief Robust noise estimate of the details of level j, vector-norm rule:
/// σ = median |γ| / median(χ_d) (d = the value's dimension; d = 1 gives the
/// classical MAD / 0.6745). For a geometric model, the normal-component rule
/// used by default by `threshold_details` is reported in its `Level_filter_report::sigma`.
/// \throws Invalid_input if level j has no details
template <class T>
double estimate_detail_noise(const Multiresolution_coefficients<T>& m, int level) {
  internal::denoise::checked_levels({level}, m.coarsest_level(), m.finest_level(), "estimate_detail_noise");
  return internal::denoise::vector_sigma(m.details_begin(level), m.details_end(level));
}

/// \brief Magnitude thresholding of the details (beyond the paper, §6.1's
/// "details ... might have low signal-to-noise ratios"), in place.
///
/// \param m coefficients; for `CGAL::Point_3` values the geometric rule
///        (`geometry_details`) applies, any other type is thresholded on its norm
/// \param w the weights `m` was analysed with (used to synthesise λ_j for the
///        normals of the geometric rule)
/// \param np named parameters:
///  - `threshold(t)`: t ≥ 0 in the values' units, or `Universal_threshold(f)`
///    (default: `Universal_threshold(1)`)
///  - `soft_threshold(bool)`: shrink the kept details by t (default false: hard)
///  - `threshold_levels(std::vector<int>)`: detail levels to threshold (default:
///    automatic, see the file's documentation)
///  - `level_scaling(Level_scaling)`: σ_j rule (default `Per_level`); a fixed t is
///    the threshold of the reference level r (J−1, or the finest level not zeroed)
///    and is scaled to level j by σ_j/σ_r, 2^{j−r} or 1
///  - `geometry_details(Geometry_details)`: `Normal_component` (default) or `Vector`
///  - `memory_limit(bytes)`: for the hierarchy the normals need
/// \returns one report per thresholded level, coarse to fine
/// \throws Invalid_input on a level without details, a negative or non-finite
///         threshold, a non-positive factor (nothing is changed then)
template <class T, class NamedParameters = parameters::Default_named_parameters>
std::vector<Level_filter_report> threshold_details(Multiresolution_coefficients<T>& m, const Transform_weights& w,
                                                   const NamedParameters& np = parameters::default_values()) {
  const auto s = internal::denoise::read_threshold_settings(np, "threshold_details");
  return internal::denoise::threshold_any(m, w, s, "threshold_details");
}

/// \brief Filters every channel of a model in place (paper §6.1 and beyond):
/// first the levels of `zero_levels` are zeroed, then, if `threshold` is given,
/// the `threshold_levels` not zeroed are thresholded. Then synthesise with
/// `model.level_points(J)` (or a coarser level, Figs 10d, 11b/d).
///
/// \param np named parameters (package names from `parameters.h`):
///  - `zero_levels(std::vector<int>)`: detail levels to zero (default none)
///  - `threshold(t | Universal_threshold(f))`: threshold the geometry with t in
///    the model's units, or with the universal rule (no threshold: no thresholding)
///  - `soft_threshold`, `threshold_levels`, `level_scaling`, `geometry_details`,
///    `memory_limit`: as for `threshold_details()`
///  - `channel_threshold(t | Universal_threshold(f))`: for the attribute channels,
///    in their own units (color in [0,1]); default: the geometry's choice when it
///    is universal; when the geometry's is a fixed value the channels are not
///    thresholded unless this is given (a length means nothing for a color)
///  - `filter_channels(bool)`: filter the attribute channels too (default true)
/// \returns what was done, per channel ("geometry" first) and level
/// \throws Invalid_input on a bad level or threshold, before anything changes
template <class K, class NamedParameters = parameters::Default_named_parameters>
Denoise_report denoise(Multiresolution_model<K>& model, const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace D = internal::denoise;
  const bool channels = choose_parameter(get_parameter(np, internal_np::filter_channels), true);
  const int c = model.geometry.coarsest_level(), J = model.geometry.finest_level();
  // the filter works on a copy of each channel's coefficients and their
  // reconstruction: about twice the model's own size
  internal::check_memory(2 * (1 + std::uint64_t(channels ? model.channels.size() : 0)) * 4 / 3 *
                             std::uint64_t(number_of_facets(J)) * sizeof(typename K::Point_3),
                         0, "denoising level " + std::to_string(J));
  // every check first, so that a bad request leaves the model as it was
  const std::vector<int> zero = D::checked_levels(D::read_zero_levels(np), c, J, "denoise: zero_levels");
  if (channels)
    for (const auto& [name, ch] : model.channels)
      if (ch.coarsest_level() != c || ch.finest_level() != J)
        throw Invalid_input("denoise: channel '" + name + "' spans levels " + std::to_string(ch.coarsest_level()) +
                            ".." + std::to_string(ch.finest_level()) + ", the geometry " + std::to_string(c) + ".." +
                            std::to_string(J));
  const bool thresholding = D::has_threshold(np);
  bool threshold_channels = thresholding;
  D::Threshold_settings gs, cs;
  if (thresholding) {
    gs = D::read_threshold_settings(np, "denoise: threshold");
    gs.skip = zero;
    D::check_threshold_levels(model.geometry, gs, "denoise: threshold_levels");
    cs = gs;
    const auto ct = get_parameter(np, internal_np::channel_threshold);
    if constexpr (!std::is_same<std::decay_t<decltype(ct)>, CGAL::internal_np::Param_not_found>::value)
      cs.choice = D::make_choice(ct, "denoise: channel_threshold");
    else
      threshold_channels = gs.choice.universal; // a length means nothing for a color
  }

  Denoise_report report;
  auto run = [&](const std::string& name, auto& coefficients, const D::Threshold_settings& s, bool thresholded) {
    Channel_filter_report r;
    r.channel = name;
    for (int j : zero) {
      coefficients.zero_details(j);
      Level_filter_report lr;
      lr.level = j;
      lr.zeroed_level = true;
      lr.coefficients = std::size_t(coefficients.details_end(j) - coefficients.details_begin(j));
      lr.zeroed = lr.coefficients;
      r.levels.push_back(lr);
    }
    if (thresholded)
      for (const auto& lr : D::threshold_any(coefficients, model.weights(), s, "denoise"))
        r.levels.push_back(lr);
    std::sort(r.levels.begin(), r.levels.end(),
              [](const Level_filter_report& a, const Level_filter_report& b) { return a.level < b.level; });
    report.push_back(std::move(r));
  };
  run("geometry", model.geometry, gs, thresholding);
  if (channels)
    for (auto& [name, ch] : model.channels) run(name, ch, cs, threshold_channels);
  return report;
}

} // namespace Spherical_wavelet
} // namespace CGAL

#endif
