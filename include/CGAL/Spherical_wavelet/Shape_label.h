// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Shape_label.h
/// \ingroup PkgSphericalWaveletLabels
/// \brief What `label_shape()` returns: the trend label of the whole shape, the
/// 2-D tag of every slice and the runs of slices, with the fixed rules behind them
/// (doc/labelling.md).
#ifndef CGAL_SPHERICAL_WAVELET_SHAPE_LABEL_H
#define CGAL_SPHERICAL_WAVELET_SHAPE_LABEL_H

#include <CGAL/Spherical_wavelet/errors.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {
/// The slice of position `t` along the axis: `count` ≥ 1 slices of `thickness`
/// from `start`, the positions beyond them (and a NaN) in the end slices.
inline std::size_t slice_index(double t, double start, double thickness, std::size_t count) {
  const double k = thickness > 0 ? (t - start) / thickness : 0.0;
  if (!(k > 0)) return 0; // below the first slice, or NaN
  if (!(k < double(count - 1))) return count - 1; // compared in double: no overflowing cast
  return std::size_t(k);
}
} // namespace internal

/** \addtogroup PkgSphericalWaveletLabels
 *  @{ */

/// 2-D shape tag of one slice.
enum class Section_shape {
  sparse,   ///< fewer points than `min_points_per_slice`, or collinear: not classified
  circle,   ///< an ellipse with axis ratio >= `Section_rules::circle_ratio`
  ellipse,  ///< an ellipse flatter than that (see `Slice_label::axis_ratio`)
  polygon,  ///< a convex outline with at most `Section_rules::max_polygon_sides` corners
  irregular ///< none of the above, or its points leave a deep bay under their hull (concave outline)
};

/// The fixed thresholds of the 2-D classification (doc/labelling.md, "2-D tags").
/// Lengths are in units of the slice's equivalent ellipse mapped to the unit circle.
struct Section_rules {
  static constexpr double ellipse_tolerance = 0.05; ///< max RMS radial deviation of an ellipse
  static constexpr double circle_ratio = 0.9;       ///< min minor/major axis ratio of a circle
  static constexpr double polygon_tolerance = 0.2;  ///< corner-finding tolerance (Douglas–Peucker)
  static constexpr double max_gap = 0.3;            ///< deepest point-free bay under a hull edge
  static constexpr int max_polygon_sides = 6;       ///< most corners of a polygon
  static constexpr int radial_samples = 64;         ///< directions of the radial deviation
};

/// What the 2-D step says of one slice. Lengths are in the units of the input.
struct Slice_label {
  double position = 0;            ///< center of the slice along the axis, from `Shape_label::axis_point`
  std::size_t number_of_points = 0;           ///< points of the slice
  Section_shape shape = Section_shape::sparse; ///< its 2-D tag
  double area = 0;                ///< area of the convex hull of the projected points
  double perimeter = 0;           ///< perimeter of that hull
  double radius = 0;              ///< equivalent radius sqrt(area / pi): the size used for trends
  double axis_ratio = 0;          ///< minor / major axis of the hull's inertia ellipse, in (0, 1]
  int sides = 0;                  ///< corners of the polygon (polygon only, else 0)
  double fit_error = 0;           ///< RMS deviation from the fitted primitive, relative to its size
  std::array<double, 3> center{}; ///< centroid of the hull (on the slice's plane)
};

/// How the size of the slices varies along (the oriented) axis.
enum class Trend {
  constant,   ///< no trend
  increasing, ///< grows along the axis
  decreasing, ///< shrinks along the axis
  convex,     ///< grows then shrinks (possibly with a constant part between)
  concave     ///< shrinks then grows (possibly with a constant part between)
};

/// The fixed rules of the grouping (doc/labelling.md, "Runs").
struct Trend_rules {
  static constexpr double min_fit_tolerance = 0.02; ///< least polyline tolerance, fraction of the largest size
  static constexpr double release = 0.5;        ///< a trend ends below release x trend_tolerance
  static constexpr double min_run = 0.08;       ///< shorter runs are absorbed, fraction of the slices
  static constexpr double balance = 0.25;       ///< min length share of the shorter side of a convex / concave run
  static constexpr double amplitude_balance = 1.0 / 3; ///< min amplitude ratio of its two sides
};

/// Consecutive slices `first_slice`..`last_slice` (inclusive) described by one trend.
struct Shape_run {
  std::size_t first_slice = 0;                 ///< index of its first slice in `Shape_label::slices`
  std::size_t last_slice = 0;                  ///< index of its last slice (inclusive)
  Trend trend = Trend::constant;               ///< how the size of its slices varies
  Section_shape shape = Section_shape::sparse; ///< most frequent tag of its slices (not sparse if any)
  double coverage = 0;                         ///< length / number of slices of the axis
  /// max - min size of its slices and of the next run's first, / the largest size
  double amplitude = 0;
  /// number of slices of the run
  std::size_t length() const { return last_slice - first_slice + 1; }
};

/// Result of `label_shape()`. Computed in double precision whatever the kernel.
struct Shape_label {
  Trend label = Trend::constant;        ///< the trend covering most of the axis (coarsest level)
  double coverage = 0;                  ///< fraction of the slices covered by that trend
  Section_shape shape = Section_shape::sparse; ///< most frequent 2-D tag of the slices of that trend
  std::array<double, 3> axis_point{};   ///< the MEA passes here; positions along it are from here
  std::array<double, 3> axis{};         ///< the MEA, unit, oriented as in doc/labelling.md
  std::array<double, 3> eigenvalues{};  ///< covariance eigenvalues of the points, ascending
  double axis_start = 0;                ///< position of the first slice's start along the axis
  /// length of every slice along the axis
  double slice_thickness = 0;
  /// points labelled
  std::size_t number_of_points = 0;
  std::vector<Slice_label> slices;      ///< along the axis
  /// Descriptions from finest (runs after noise absorption) to coarsest (after
  /// the last merge); never empty.
  std::vector<std::vector<Shape_run>> levels;
  /// The final description: the coarsest entry of `levels`.
  const std::vector<Shape_run>& runs() const { return levels.back(); }
  /// The index in `slices` of the slice that point `p` falls in, as `label_shape()`
  /// cut them: by its position along the axis, a point beyond the sliced extent
  /// in the end slice on its side. A label from `label_shape()` has at least 3 slices.
  /// \throws Invalid_input on a label without slices (a default-constructed one)
  std::size_t slice_of(const std::array<double, 3>& p) const {
    if (slices.empty()) throw Invalid_input("Shape_label::slice_of: the label has no slices");
    double t = 0;
    for (int i = 0; i < 3; ++i) t += (p[std::size_t(i)] - axis_point[std::size_t(i)]) * axis[std::size_t(i)];
    return internal::slice_index(t, axis_start, slice_thickness, slices.size());
  }
};

/// The trend's name as the label prints it ("constant", "increasing", ...).
inline const char* to_string(Trend t) {
  switch (t) {
  case Trend::constant: return "constant";
  case Trend::increasing: return "increasing";
  case Trend::decreasing: return "decreasing";
  case Trend::convex: return "convex";
  case Trend::concave: return "concave";
  }
  return "?";
}

/// The section shape's name as the label prints it ("circle", "ellipse", ...).
inline const char* to_string(Section_shape s) {
  switch (s) {
  case Section_shape::sparse: return "sparse";
  case Section_shape::circle: return "circle";
  case Section_shape::ellipse: return "ellipse";
  case Section_shape::polygon: return "polygon";
  case Section_shape::irregular: return "irregular";
  }
  return "?";
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
