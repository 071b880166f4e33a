// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Transform_weights.h
/// \ingroup PkgSphericalWaveletTransform
/// \brief The normalised child weights w_l of eqs 12 and 16, computed once from a
/// weighting policy (weighting.h), and the run-time table of the built-in policies.
#ifndef CGAL_SPHERICAL_WAVELET_TRANSFORM_WEIGHTS_H
#define CGAL_SPHERICAL_WAVELET_TRANSFORM_WEIGHTS_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/weighting.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletTransform
 *  @{ */

namespace internal {
/// `Policy::is_rotation_symmetric`, false when the policy does not say.
template <class Policy, class = void>
struct is_rotation_symmetric : std::false_type {};
template <class Policy>
struct is_rotation_symmetric<Policy, std::void_t<decltype(Policy::is_rotation_symmetric)>>
    : std::integral_constant<bool, bool(Policy::is_rotation_symmetric)> {};
} // namespace internal

namespace internal {
/// Whether `policy` is what a model file's weighting name stands for: one of the
/// built-in policy types, `Exact_spherical_area` at its default 128 bits.
template <class Policy>
bool is_built_in_policy(const Policy& policy) {
  if constexpr (std::is_same<Policy, Exact_spherical_area>::value)
    return policy.precision == Exact_spherical_area().precision;
  else
    return std::is_same<Policy, Uniform>::value || std::is_same<Policy, Planar_area>::value ||
           std::is_same<Policy, Spherical_area>::value;
}
} // namespace internal

/// \brief Normalised child weights w_l of every parent, for levels 1..J, computed
/// once from a weighting policy (areas depend only on the hierarchy, DESIGN §3).
/// Uniform weights store nothing; rotation-symmetric policies one face's subtree.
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
      : finest_(finest_level < 0 ? h.max_level() : finest_level), name_(policy.name()),
        built_in_(internal::is_built_in_policy(policy)) {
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
    if constexpr (internal::is_rotation_symmetric<Policy>::value) keep_one_subtree();
    // v_l = w_l / w_0 (l = 1, 2, 3) of every parent, once: eq. 16 divides by w_0 in
    // every synthesis; with v it is 3 products and no division or scaling
    center_ratios_.resize(child_.size());
    for (int j = 1; j <= finest_; ++j) {
      const std::vector<double>& c = child_[j];
      std::vector<double>& v = center_ratios_[j];
      v.resize(c.size() / 4 * 3);
      for (std::size_t k = 0; 4 * k < c.size(); ++k)
        for (int l = 1; l < 4; ++l) v[3 * k + std::size_t(l) - 1] = c[4 * k + std::size_t(l)] / c[4 * k];
    }
  }

  /// The finest level the weights cover.
  int finest_level() const { return finest_; }
  /// True for eqs 13/17 (w = 1/4, nothing stored).
  bool is_uniform() const { return child_.empty(); }
  /// The policy's `name()`: "uniform", "planar", "spherical", "exact" or "user".
  const std::string& name() const { return name_; }
  /// True when computed from one of the built-in policy types (`Uniform`,
  /// `Planar_area`, `Spherical_area`, `Exact_spherical_area` at 128 bits), the
  /// weightings a model file can name: a policy of one's own is not, whatever its
  /// `name()`.
  bool is_built_in() const { return built_in_; }
  /// w of the 4 children of parent k of level j−1 (nullptr when uniform); the
  /// weights of `contiguous_parents(j, k)` parents from k follow in order.
  const double* child_weights(int child_level, std::size_t parent) const {
    if (child_.empty()) return nullptr;
    if (periodic_) parent &= (number_of_facets(child_level - 1) / 20) - 1;
    return child_[child_level].data() + 4 * parent;
  }

  /// w of facet `child` of level `child_level` (1..`finest_level()`): its entry
  /// `child % 4` among the weights of its parent `child / 4` (children 4k+l), 1/4
  /// when uniform.
  /// \throws Invalid_input for a level or facet out of range
  double child_weight(int child_level, std::size_t child) const {
    if (child_level < 1 || child_level > finest_ || child >= number_of_facets(child_level))
      throw Invalid_input("Transform_weights::child_weight: facet " + std::to_string(child) + " of level " +
                          std::to_string(child_level) + " (weights of levels 1.." + std::to_string(finest_) + ")");
    const double* w = child_weights(child_level, child / 4);
    return w ? w[child % 4] : 0.25;
  }

  /// w_1/w_0, w_2/w_0, w_3/w_0 of parent k of level j−1 (3 values per parent) and
  /// the following ones, in the order of `child_weights` (nullptr when uniform):
  /// eq. 16 as λ_c0 = λ − Σ_{l≥1} (w_l/w_0) γ_l, computed once.
  const double* center_ratios(int child_level, std::size_t parent) const {
    if (child_.empty()) return nullptr;
    if (periodic_) parent &= (number_of_facets(child_level - 1) / 20) - 1;
    return center_ratios_[child_level].data() + 3 * parent;
  }

  /// True when the weights are the same on the 20 subtrees of the icosahedron's
  /// faces (every built-in area policy: the hierarchy is symmetric under the
  /// icosahedron's rotations) and only one subtree's weights are stored.
  bool is_periodic() const { return periodic_; }

  /// How many parents from `parent` of level `child_level`−1 have their child
  /// weights stored contiguously from `child_weights(child_level, parent)`.
  std::size_t contiguous_parents(int child_level, std::size_t parent) const {
    if (!periodic_) return number_of_facets(child_level - 1) - parent;
    const std::size_t period = number_of_facets(child_level - 1) / 20;
    return period - (parent & (period - 1));
  }

private:
  /// A rotation-symmetric policy (weighting.h) gives the 20 subtrees of the
  /// icosahedron's faces the same areas in exact arithmetic (the exact policy:
  /// bitwise; the double ones: to their own rounding),
  /// so one subtree's weights serve all 20. Storing 1/20 of the table lets it stay
  /// in cache at fine levels, and the
  /// transform then reads little more than its data (benchmark/README.md §Core).
  /// A policy derived from a built-in one inherits the flag: the 20 subtrees are
  /// checked to agree to 1e-9 (relative) first, and kept whole otherwise.
  void keep_one_subtree() {
    for (int j = 1; j <= finest_; ++j) {
      const std::vector<double>& a = child_[j];
      const std::size_t B = a.size() / 20;
      for (std::size_t b = 1; b < 20; ++b)
        for (std::size_t i = 0; i < B; ++i)
          if (!(std::abs(a[b * B + i] - a[i]) <= 1e-9 * a[i])) return;
    }
    for (int j = 1; j <= finest_; ++j) {
      child_[j].resize(child_[j].size() / 20);
      child_[j].shrink_to_fit();
    }
    periodic_ = true;
  }

  bool periodic_ = false;
  int finest_ = 0;
  std::string name_ = "uniform";
  bool built_in_ = true;
  std::vector<std::vector<double>> child_;
  std::vector<std::vector<double>> center_ratios_;
};

/// Convenience: `Transform_weights(h, policy)`.
template <class Policy, std::enable_if_t<std::is_class<Policy>::value, int> = 0>
Transform_weights make_transform_weights(const Icosahedral_hierarchy& h, const Policy& policy, int finest_level = -1) {
  return Transform_weights(h, policy, finest_level);
}

/// \brief The names of the built-in weighting policies, the `name()` of
/// `Uniform`, `Planar_area`, `Spherical_area` and `Exact_spherical_area`: what
/// `make_transform_weights`, a model's `set_weighting` and a model file accept.
inline const std::vector<std::string>& built_in_weightings() {
  static const std::vector<std::string> names{Uniform().name(), Planar_area().name(), Spherical_area().name(),
                                              Exact_spherical_area().name()};
  return names;
}

/// \brief Whether `name` is one of `built_in_weightings()`.
inline bool is_built_in_weighting(const std::string& name) {
  const auto& n = built_in_weightings();
  return std::find(n.begin(), n.end(), name) != n.end();
}

namespace internal {
/// "a, b, c or d" of the built-in weightings, for messages.
inline std::string built_in_weighting_list() {
  const auto& n = built_in_weightings();
  std::string s;
  for (std::size_t i = 0; i < n.size(); ++i) s += (i == 0 ? "" : i + 1 == n.size() ? " or " : ", ") + n[i];
  return s;
}
} // namespace internal

/// \brief Weights of a built-in policy chosen at run time by its `name()`:
/// one of `built_in_weightings()` ("exact" at 128 bits).
/// \throws Invalid_input on any other name.
inline Transform_weights make_transform_weights(const Icosahedral_hierarchy& h, const std::string& name,
                                                int finest_level = -1) {
  if (name == Uniform().name()) return Transform_weights(h, Uniform(), finest_level);
  if (name == Planar_area().name()) return Transform_weights(h, Planar_area(), finest_level);
  if (name == Spherical_area().name()) return Transform_weights(h, Spherical_area(), finest_level);
  if (name == Exact_spherical_area().name()) return Transform_weights(h, Exact_spherical_area(), finest_level);
  throw Invalid_input("unknown weighting '" + name + "' (expected " + internal::built_in_weighting_list() + ")");
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
