// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file label_shape.h
/// \ingroup PkgSphericalWaveletLabels
/// \brief Global shape label of a point cloud or of one level of a model
/// (paper §6.3, Fig. 14, its ref. 53): realign on the maximum elongation axis
/// (MEA), cut into slices, tag each slice in 2-D, group the slices into runs by
/// the trend of their size and return the trend covering most of the axis.
///
/// \code
///   namespace SWP = CGAL::Spherical_wavelet::parameters;
///   auto r = CGAL::Spherical_wavelet::label_shape(points, SWP::number_of_slices(40));
///   // r.label == Trend::decreasing, r.coverage == 0.67, r.runs() = the coarsest runs
/// \endcode
/// Every rule and threshold is spelled out in doc/labelling.md.
#ifndef CGAL_SPHERICAL_WAVELET_LABEL_SHAPE_H
#define CGAL_SPHERICAL_WAVELET_LABEL_SHAPE_H

#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/Shape_label.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/label_shape_section.h>
#include <CGAL/Spherical_wavelet/internal/principal_axes.h>
#include <CGAL/Spherical_wavelet/internal/label_shape_trends.h>
#include <CGAL/Spherical_wavelet/internal/memory.h>
#include <CGAL/Spherical_wavelet/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletLabels
 *  @{ */

/// Default `trend_tolerance` of `label_shape()`.
constexpr double default_trend_tolerance = 0.25;
/// Default `min_points_per_slice` of `label_shape()`.
constexpr std::size_t default_min_points_per_slice = 10;

namespace internal {

/// Most frequent non-sparse tag of the slices of `runs` (sparse if none; ties: the
/// first in enum order).
inline Section_shape majority_shape(const std::vector<Slice_label>& slices, const std::vector<Shape_run>& runs) {
  std::array<std::size_t, 5> count{};
  for (const Shape_run& r : runs)
    for (std::size_t i = r.first_slice; i <= r.last_slice; ++i) ++count[std::size_t(slices[i].shape)];
  count[std::size_t(Section_shape::sparse)] = 0;
  return Section_shape(std::max_element(count.begin(), count.end()) - count.begin());
}

/// A slice with fewer points than this fraction of the median non-empty slice is sparse.
constexpr double relative_sparsity = 0.2;
/// Fraction of the points beyond each end of the sliced extent.
constexpr double extent_quantile = 0.005;

inline Principal_axes principal_axes(const std::vector<std::array<double, 3>>& p) {
  Principal_axes a;
  if (!internal::principal_axes(p.size(), [&](std::size_t i) { return p[i]; }, a))
    throw Invalid_input("label_shape: principal axes could not be computed");
  return a;
}

/// The largest principal direction, signed positive along the reference, else
/// along +z, +y, +x: the first not (numerically) perpendicular to it.
inline std::array<double, 3> oriented_axis(const Principal_axes& a, const std::array<double, 3>& reference) {
  std::array<double, 3> d{a.eigenvectors[6], a.eigenvectors[7], a.eigenvectors[8]};
  const double rn = std::sqrt(reference[0] * reference[0] + reference[1] * reference[1] + reference[2] * reference[2]);
  const std::array<double, 3> refs[4] = {
      rn > 0 ? std::array<double, 3>{reference[0] / rn, reference[1] / rn, reference[2] / rn}
             : std::array<double, 3>{0, 0, 0},
      {0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  for (const auto& r : refs) {
    const double dot = d[0] * r[0] + d[1] * r[1] + d[2] * r[2];
    if (std::abs(dot) >= 1e-6) {
      if (dot < 0) d = {-d[0], -d[1], -d[2]};
      break;
    }
  }
  return d;
}

/// Steps (b) and (c): N slices of equal thickness perpendicular to `d` over the
/// points' extent, each projected on its plane and tagged.
inline void slice_and_tag(const std::vector<std::array<double, 3>>& p, const std::array<double, 3>& origin,
                          const std::array<double, 3>& d, std::size_t N, std::size_t min_points, Shape_label& out) {
  // a basis of the slice planes: any, the 2-D tags do not depend on it
  const int w = std::abs(d[0]) < std::abs(d[1]) ? (std::abs(d[0]) < std::abs(d[2]) ? 0 : 2)
                                                : (std::abs(d[1]) < std::abs(d[2]) ? 1 : 2);
  std::array<double, 3> e1{0, 0, 0};
  e1[w] = 1;
  const double dw = d[w];
  for (int k = 0; k < 3; ++k) e1[k] -= dw * d[k];
  const double l = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& v : e1) v /= l;
  const std::array<double, 3> e2{d[1] * e1[2] - d[2] * e1[1], d[2] * e1[0] - d[0] * e1[2], d[0] * e1[1] - d[1] * e1[0]};

  const std::size_t n = p.size();
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i)
    t[i] = (p[i][0] - origin[0]) * d[0] + (p[i][1] - origin[1]) * d[1] + (p[i][2] - origin[2]) * d[2];
  // Extent between quantiles, so that outliers or the noise fringe beyond a flat
  // end do not make slices of their own; the points outside go to the end slices.
  std::vector<double> sorted = t;
  const std::size_t cut = std::size_t(extent_quantile * double(n));
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(cut), sorted.end());
  const double tmin = sorted[cut];
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(n - 1 - cut), sorted.end());
  const double tmax = sorted[n - 1 - cut];
  const double h = (tmax - tmin) / double(N);
  std::vector<std::vector<Point_2d>> bins(N);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = slice_index(t[i], tmin, h, N);
    const double x = p[i][0] - origin[0], y = p[i][1] - origin[1], z = p[i][2] - origin[2];
    // orthographic projection on the slice plane
    bins[k].push_back({x * e1[0] + y * e1[1] + z * e1[2], x * e2[0] + y * e2[1] + z * e2[2]});
  }
  out.axis_point = origin;
  out.axis = d;
  out.axis_start = tmin;
  out.slice_thickness = h;
  out.slices.assign(N, Slice_label());
  for (std::size_t k = 0; k < N; ++k) {
    Point_2d c2{0, 0};
    Slice_label& s = out.slices[k];
    s = classify_section(bins[k], min_points, c2);
    s.position = tmin + (double(k) + 0.5) * h;
    for (int j = 0; j < 3; ++j) s.center[j] = origin[j] + s.position * d[j] + c2[0] * e1[j] + c2[1] * e2[j];
  }
  // A slice much emptier than the typical one (the noisy fringe beyond a flat
  // end, a hole in the sampling) has a hull too small to be trusted.
  std::vector<std::size_t> counts;
  for (const auto& b : bins)
    if (!b.empty()) counts.push_back(b.size());
  std::nth_element(counts.begin(), counts.begin() + std::ptrdiff_t(counts.size() / 2), counts.end());
  const double floor = relative_sparsity * double(counts[counts.size() / 2]);
  for (Slice_label& s : out.slices)
    if (double(s.number_of_points) < floor) s.shape = Section_shape::sparse;
}

/// A count given as a named parameter of any integer type; negative ones are refused
/// here, before the conversion to `std::size_t` would make them huge.
template <class T>
std::size_t count_parameter(T v, const char* name) {
  if constexpr (std::is_signed_v<T>)
    if (v < 0) throw Invalid_input(std::string("label_shape: ") + name + " must not be negative");
  return std::size_t(v);
}

/// The pipeline on points in doubles; `reference` (may be zero) orients the axis.
inline Shape_label label_points(const std::vector<std::array<double, 3>>& p, std::size_t requested_slices,
                                double tolerance, std::size_t min_points, const std::array<double, 3>& reference) {
  const std::string who = "label_shape: ";
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw Invalid_input(who + "trend_tolerance must be a positive number");
  if (min_points < 3) throw Invalid_input(who + "min_points_per_slice must be at least 3");
  if (requested_slices != 0 && requested_slices < 3) throw Invalid_input(who + "number_of_slices must be at least 3");
  for (double c : reference)
    if (!std::isfinite(c)) throw Invalid_input(who + "reference_direction is not finite");
  const std::size_t n = p.size();
  if (n == 0) throw Invalid_input(who + "no points");
  for (std::size_t i = 0; i < n; ++i)
    for (double c : p[i])
      if (!std::isfinite(c)) throw Invalid_input(who + "point " + std::to_string(i) + " has a non-finite coordinate");
  // Enough points for 3 slices at twice the minimum each.
  if (n < 6 * min_points)
    throw Invalid_input(who + std::to_string(n) + " points, at least " + std::to_string(6 * min_points) +
                        " needed (6 x min_points_per_slice)");

  Shape_label out;
  out.number_of_points = n;
  // (a) realignment: principal axes of the points
  const Principal_axes pa = principal_axes(p);
  const auto& ev = pa.eigenvalues;
  // Same flatness rule as the package's cloud validation, on standard deviations.
  const double s0 = std::sqrt(std::max(ev[0], 0.0)), s1 = std::sqrt(std::max(ev[1], 0.0)),
               s2 = std::sqrt(std::max(ev[2], 0.0));
  if (!(s2 > 0)) throw Invalid_input(who + "all points coincide");
  if (s1 < 1e-6 * s2) throw Invalid_input(who + "points are collinear: no cross-section");
  if (s0 < 1e-6 * s2) throw Invalid_input(who + "points are coplanar: not a 3-D shape");
  out.eigenvalues = ev;

  // Adaptive count: about sqrt(2n) points per slice, so both the slices and the
  // points per slice grow with density; capped so a slice averages 2 x the minimum.
  std::size_t N = requested_slices;
  if (N == 0) {
    N = std::clamp<std::size_t>(std::size_t(std::lround(std::sqrt(double(n) / 2))), 8, 256);
    N = std::max<std::size_t>(3, std::min(N, n / (2 * min_points)));
  }
  const auto tagged = [&] {
    std::vector<std::size_t> v;
    for (std::size_t k = 0; k < N; ++k)
      if (out.slices[k].shape != Section_shape::sparse) v.push_back(k);
    if (v.size() < 3)
      throw Invalid_input(who + "only " + std::to_string(v.size()) + " of " + std::to_string(N) +
                          " slices have at least " + std::to_string(min_points) +
                          " points; use fewer slices (number_of_slices) or a lower min_points_per_slice");
    return v;
  };
  // The points' principal axis leans towards densely sampled parts; the line
  // through the slice centers does not, so it is the MEA used (one refinement).
  slice_and_tag(p, pa.mean, oriented_axis(pa, reference), N, min_points, out);
  std::vector<std::array<double, 3>> centers;
  for (std::size_t k : tagged()) centers.push_back(out.slices[k].center);
  const Principal_axes ca = principal_axes(centers);
  slice_and_tag(p, ca.mean, oriented_axis(ca, reference), N, min_points, out);
  const std::vector<std::size_t> valid = tagged();

  // (d) runs, merging, global label
  std::vector<double> size;
  for (std::size_t k : valid) size.push_back(out.slices[k].radius);
  out.levels = describe_profile(valid, size, N, tolerance);
  for (auto& level : out.levels)
    for (Shape_run& r : level) {
      r.shape = majority_shape(out.slices, {r});
      r.coverage = double(r.length()) / double(N);
    }
  std::array<double, 5> cover{};
  for (const Shape_run& r : out.runs()) cover[std::size_t(r.trend)] += r.coverage;
  out.label = Trend(std::max_element(cover.begin(), cover.end()) - cover.begin());
  out.coverage = cover[std::size_t(out.label)];
  std::vector<Shape_run> winners;
  for (const Shape_run& r : out.runs())
    if (r.trend == out.label) winners.push_back(r);
  out.shape = majority_shape(out.slices, winners);
  return out;
}

} // namespace internal

/// \brief Global shape label of a point cloud (paper §6.3).
///
/// \tparam PointRange a range of points; with the default point map its value
///         type is a CGAL `Point_3`.
/// \param points the cloud: any sampling of an object's surface (or volume).
/// \param np an optional sequence of named parameters among the ones listed below
///        (the package's names first, CGAL's after them)
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_slices}
///     \cgalParamDescription{slices along the axis, at least 3; 0: adaptive, round(sqrt(n/2))
///       clamped to [8, 256], at most n / (2 × `min_points_per_slice`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{trend_tolerance}
///     \cgalParamDescription{the slope, in largest slice size per axis length, that starts a trend}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`default_trend_tolerance` (0.25)}
///   \cgalParamNEnd
///   \cgalParamNBegin{min_points_per_slice}
///     \cgalParamDescription{a slice with fewer points is `Section_shape::sparse`}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{`default_min_points_per_slice` (10)}
///   \cgalParamNEnd
///   \cgalParamNBegin{reference_direction}
///     \cgalParamDescription{the axis is oriented with a positive dot product with it}
///     \cgalParamType{the traits' `Vector_3`}
///     \cgalParamDefault{+z, else +y, else +x (doc/labelling.md)}
///   \cgalParamNEnd
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{CGAL's: the point of each element of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{CGAL's: the kernel of the points}
///     \cgalParamType{a CGAL kernel}
///     \cgalParamDefault{the kernel of the point map's value type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the label, its coverage, the runs at every description level, the
///         slices and the axis.
/// \throws Invalid_input if the cloud is empty, has a non-finite coordinate, has
///         fewer than 6 x min_points_per_slice points, is collinear or coplanar,
///         if fewer than 3 slices are not sparse, or if a parameter is out of range.
/// Cost: O(n log n) time, O(n) memory.
template <class PointRange, class NamedParameters = parameters::Default_named_parameters>
Shape_label label_shape(const PointRange& points, const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Vector_3 = typename NP_helper::Geom_traits::Vector_3;
  const auto point_map = NP_helper::get_const_point_map(points, np);
  // the coordinates, their projections on the axis and the slices' copies
  internal::check_memory(128 * std::uint64_t(std::distance(std::begin(points), std::end(points))), 0,
                         "labelling the points");
  std::vector<std::array<double, 3>> xyz;
  for (const auto& v : points) {
    const auto& q = get(point_map, v);
    xyz.push_back({CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())});
  }
  const Vector_3 ref = choose_parameter(get_parameter(np, internal_np::reference_direction), Vector_3(0, 0, 0));
  return internal::label_points(
      xyz,
      internal::count_parameter(choose_parameter(get_parameter(np, internal_np::number_of_slices), std::size_t(0)),
                                "number_of_slices"),
      choose_parameter(get_parameter(np, internal_np::trend_tolerance), default_trend_tolerance),
      internal::count_parameter(
          choose_parameter(get_parameter(np, internal_np::min_points_per_slice), default_min_points_per_slice),
          "min_points_per_slice"),
      {CGAL::to_double(ref.x()), CGAL::to_double(ref.y()), CGAL::to_double(ref.z())});
}

/// Default level of `label_shape(model)`: 4 (5 120 points), or the finest level
/// if coarser. Labels are stable from level 3 up (doc/labelling.md).
constexpr int default_label_level = 4;

/// \brief Global shape label of the points λ_j of one level of a model.
/// \param model the model whose level-j node positions are labelled
/// \param np an optional sequence of named parameters: `level` and those of the
///        point-cloud overload of `label_shape()` but `point_map` and `geom_traits`
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{level}
///     \cgalParamDescription{the level j whose points λ_j are labelled}
///     \cgalParamType{`int`}
///     \cgalParamDefault{min(`default_label_level`, the model's finest level)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws Invalid_input if the level is outside the model's levels, and as the
///         point-cloud overload.
template <class K, class NamedParameters = parameters::Default_named_parameters>
Shape_label label_shape(const Multiresolution_model<K>& model,
                        const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const int j = choose_parameter(get_parameter(np, internal_np::level),
                                 std::min(default_label_level, model.finest_level()));
  if (j < 0 || j > model.finest_level())
    throw Invalid_input("label_shape: level " + std::to_string(j) + " is outside the model's levels 0.." +
                        std::to_string(model.finest_level()));
  return label_shape(model.level_points(j), np);
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
