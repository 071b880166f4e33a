// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file denoise.h
/// \ingroup PkgSphericalWaveletDenoising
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
///   carries the object's shape). If even J−1 fails, or J ≤ 3, nothing is
///   thresholded automatically (`threshold_levels` still forces any level).
///   doc/denoising.md measures how often this picks the best set of finest levels
///   and where it loses: on real shapes it can leave the error slightly above
///   that of no filtering, and thresholding one level too coarse costs far more.
/// - **Level scaling** of σ_j: by default each level's own MAD
///   (`Level_scaling::Per_level`). For white noise the details' noise halves per
///   coarser level (each parent averages 4 children; `Halving`), but the fitted
///   dome's noise is correlated by the fit and falls much less a level
///   (doc/denoising.md), so σ·2^{j−J+1} under-thresholds the coarser levels; one σ (`None`) over-thresholds
///   them when they carry signal.
#ifndef CGAL_SPHERICAL_WAVELET_DENOISE_H
#define CGAL_SPHERICAL_WAVELET_DENOISE_H

#include <CGAL/Spherical_wavelet/Denoise_report.h>
#include <CGAL/Spherical_wavelet/Multiresolution_coefficients.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/Transform_weights.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/Denoise/thresholds.h>
#include <CGAL/Spherical_wavelet/internal/memory.h>
#include <CGAL/Spherical_wavelet/parameters.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletDenoising
 *  @{ */

/// The finest-first automatic choice of `threshold_details` and `denoise` never
/// thresholds a detail level below this one (level 2 carries the object's shape).
constexpr int lowest_automatic_threshold_level = internal::denoise::lowest_automatic_level;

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
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{threshold}
///     \cgalParamDescription{t ≥ 0 in the values' units, or the universal rule}
///     \cgalParamType{`double` or `Universal_threshold`}
///     \cgalParamDefault{`Universal_threshold(1)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{soft_threshold}
///     \cgalParamDescription{shrink the kept details by t (soft thresholding) instead of keeping them (hard)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{threshold_levels}
///     \cgalParamDescription{the detail levels to threshold}
///     \cgalParamType{`std::vector<int>`}
///     \cgalParamDefault{automatic (see the file's documentation)}
///   \cgalParamNEnd
///   \cgalParamNBegin{level_scaling}
///     \cgalParamDescription{the σ_j rule; a fixed t is the threshold of the reference level r
///       (J−1, or the finest level not zeroed), scaled to level j by σ_j/σ_r, 2^{j−r} or 1}
///     \cgalParamType{`Level_scaling`}
///     \cgalParamDefault{`Level_scaling::Per_level`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geometry_details}
///     \cgalParamDescription{which part of a geometric detail is thresholded}
///     \cgalParamType{`Geometry_details`}
///     \cgalParamDefault{`Geometry_details::Normal_component`}
///   \cgalParamNEnd
///   \cgalParamNBegin{memory_limit}
///     \cgalParamDescription{bytes the hierarchy the normals need may take}
///     \cgalParamType{`std::uint64_t`}
///     \cgalParamDefault{0: the memory the machine has available now}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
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
/// \param model the model, changed in place
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{zero_levels}
///     \cgalParamDescription{the detail levels to zero}
///     \cgalParamType{`std::vector<int>`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{threshold}
///     \cgalParamDescription{threshold the geometry with t in the model's units, or with the universal rule}
///     \cgalParamType{`double` or `Universal_threshold`}
///     \cgalParamDefault{none: no thresholding}
///   \cgalParamNEnd
///   \cgalParamNBegin{soft_threshold}
///     \cgalParamDescription{shrink the kept details by t (soft thresholding) instead of keeping them (hard)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{threshold_levels}
///     \cgalParamDescription{the detail levels to threshold}
///     \cgalParamType{`std::vector<int>`}
///     \cgalParamDefault{automatic (see the file's documentation)}
///   \cgalParamNEnd
///   \cgalParamNBegin{level_scaling}
///     \cgalParamDescription{the σ_j rule; a fixed t is the threshold of the reference level r
///       (J−1, or the finest level not zeroed), scaled to level j by σ_j/σ_r, 2^{j−r} or 1}
///     \cgalParamType{`Level_scaling`}
///     \cgalParamDefault{`Level_scaling::Per_level`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geometry_details}
///     \cgalParamDescription{which part of a geometric detail is thresholded}
///     \cgalParamType{`Geometry_details`}
///     \cgalParamDefault{`Geometry_details::Normal_component`}
///   \cgalParamNEnd
///   \cgalParamNBegin{memory_limit}
///     \cgalParamDescription{bytes the hierarchy the normals need may take}
///     \cgalParamType{`std::uint64_t`}
///     \cgalParamDefault{0: the memory the machine has available now}
///   \cgalParamNEnd
///   \cgalParamNBegin{channel_threshold}
///     \cgalParamDescription{the threshold of the attribute channels, in their own units (color in
///       [0,1]); when the geometry's is a fixed value the channels are not thresholded unless
///       this is given (a length means nothing for a color)}
///     \cgalParamType{`double` or `Universal_threshold`}
///     \cgalParamDefault{the geometry's choice when it is universal}
///   \cgalParamNEnd
///   \cgalParamNBegin{filter_channels}
///     \cgalParamDescription{filter the attribute channels too}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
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

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
