// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file validate_point_cloud.h
/// \ingroup PkgSphericalWaveletInput
/// \brief Rejects point clouds the fitting cannot use, with one clear line.
///
/// Light on purpose (no IO): included by the fitting code.
#ifndef CGAL_SPHERICAL_WAVELET_VALIDATE_POINT_CLOUD_H
#define CGAL_SPHERICAL_WAVELET_VALIDATE_POINT_CLOUD_H

#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/principal_axes.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/number_utils.h>


#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletInput
 *  @{ */

/// Default of `validate_point_cloud()`'s `flatness_tolerance`.
constexpr double default_flatness_tolerance = 1e-6;
/// Largest accepted coordinate magnitude and bounding-box diagonal: squares
/// of coordinates must stay far from double overflow (1.8e308).
constexpr double maximum_point_cloud_scale = 1e150;
/// Smallest accepted bounding-box diagonal: squared distances must stay far
/// from double underflow.
constexpr double minimum_point_cloud_scale = 1e-150;

namespace internal {
inline std::string format_point(double x, double y, double z) {
  std::ostringstream s;
  s.precision(17);
  s << '(' << x << ", " << y << ", " << z << ')';
  return s.str();
}
inline std::string format_number(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}
} // namespace internal

/// \brief Checks that a point cloud can be fitted; duplicates are allowed.
///
/// Checks, in this order (the first failure is reported):
/// 1. the cloud is not empty;
/// 2. every coordinate is finite (the message names the first bad point's index);
/// 3. no coordinate exceeds `maximum_point_cloud_scale` (1e150) in magnitude;
/// 4. the points are not all coincident, and at least 4 are distinct;
/// 5. the bounding-box diagonal is at least `minimum_point_cloud_scale` (1e-150);
/// 6. the cloud is neither collinear nor coplanar. Test: principal component
///    analysis of the points scaled by the bounding-box diagonal; with s0 ≤ s1 ≤ s2
///    the principal standard deviations (square roots of the covariance
///    eigenvalues), the cloud is collinear if s1 < t·s2 and coplanar if s0 < t·s2,
///    t = `flatness_tolerance`. The default t = 1e-6 accepts any real solid (a box
///    1e-4 thick relative to its size passes) and rejects flat data whose thickness
///    is rounding noise (~1e-16 relative), with a wide margin over the eigen-solver's
///    error (~1e-16·s2² on the eigenvalues, i.e. ~1e-8·s2 on s). The solver is
///    Eigen's iterative `SelfAdjointEigenSolver::compute` (internal/principal_axes.h),
///    not a closed-form 3×3 one, which gets small eigenvalues only to ~1e-9 of the
///    largest (s to ~1e-4·s2) and would make collinear clouds look merely coplanar.
///
/// \tparam PointRange a range of CGAL `Point_3` (anything with `x()`, `y()`, `z()`
///         accepted by `CGAL::to_double`).
/// \param points the cloud.
/// \param flatness_tolerance t above, in (0, 1).
/// \throws Invalid_input with a one-line message naming the failed check.
/// Cost: O(n log n) time (distinct points are counted by sorting), O(n) memory.
template <class PointRange>
void validate_point_cloud(const PointRange& points,
                          double flatness_tolerance = default_flatness_tolerance) {
  using std::abs;
  std::vector<std::array<double, 3>> xyz;
  xyz.reserve(std::size(points));
  for (const auto& p : points)
    xyz.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});

  if (xyz.empty()) throw Invalid_input("point cloud is empty");

  std::array<double, 3> lo = xyz[0], hi = xyz[0];
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    const auto& q = xyz[i];
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(q[c]))
        throw Invalid_input("point " + std::to_string(i) + " has a non-finite coordinate " +
                            internal::format_point(q[0], q[1], q[2]));
      if (abs(q[c]) > maximum_point_cloud_scale)
        throw Invalid_input("point " + std::to_string(i) + " has a coordinate of magnitude " +
                            internal::format_number(abs(q[c])) + ", above the limit " +
                            internal::format_number(maximum_point_cloud_scale) +
                            " (rescale the cloud)");
      lo[c] = (std::min)(lo[c], q[c]);
      hi[c] = (std::max)(hi[c], q[c]);
    }
  }

  {
    std::vector<std::array<double, 3>> sorted = xyz;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t distinct =
        std::size_t(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
    if (distinct == 1)
      throw Invalid_input("all " + std::to_string(xyz.size()) + " points coincide at " +
                          internal::format_point(xyz[0][0], xyz[0][1], xyz[0][2]));
    if (distinct < 4)
      throw Invalid_input("point cloud has only " + std::to_string(distinct) +
                          " distinct points; at least 4 are needed");
  }

  // Each extent is ≤ 2e150, so the squares below cannot overflow.
  const double diagonal = internal::box_diagonal(lo, hi);
  if (diagonal < minimum_point_cloud_scale)
    throw Invalid_input("point cloud is too small: bounding-box diagonal " +
                        internal::format_number(diagonal) + " is below " +
                        internal::format_number(minimum_point_cloud_scale) + " (rescale the cloud)");
  if (diagonal > maximum_point_cloud_scale)
    throw Invalid_input("point cloud is too large: bounding-box diagonal " +
                        internal::format_number(diagonal) + " is above " +
                        internal::format_number(maximum_point_cloud_scale) + " (rescale the cloud)");

  // PCA of the points relative to the box center, divided by the diagonal:
  // scale-free, no under/overflow, and no cancellation far from the origin.
  const std::array<double, 3> center = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]),
                                        0.5 * (lo[2] + hi[2])};
  auto scaled = [&](const std::array<double, 3>& q) {
    return std::array<double, 3>{(q[0] - center[0]) / diagonal, (q[1] - center[1]) / diagonal,
                                 (q[2] - center[2]) / diagonal};
  };
  internal::Principal_axes axes;
  if (!internal::principal_axes(xyz.size(), [&](std::size_t i) { return xyz[i]; }, scaled, axes, false))
    throw Invalid_input("point cloud: its principal axes could not be computed");
  const std::array<double, 3>& eigenvalues = axes.eigenvalues; // ascending
  const double s2 = std::sqrt((std::max)(eigenvalues[2], 0.0));
  const double s1 = std::sqrt((std::max)(eigenvalues[1], 0.0));
  const double s0 = std::sqrt((std::max)(eigenvalues[0], 0.0));
  const std::string tail = " of the largest (tolerance " +
                           internal::format_number(flatness_tolerance) + ")";
  if (s1 < flatness_tolerance * s2)
    throw Invalid_input("point cloud is collinear: its second principal extent is " +
                        internal::format_number(s1 / s2) + tail);
  if (s0 < flatness_tolerance * s2)
    throw Invalid_input("point cloud is coplanar: its smallest principal extent is " +
                        internal::format_number(s0 / s2) + tail);
}

namespace internal {
/// The coordinates of `points` read through `pmap`, as doubles, after
/// `validate_point_cloud` accepted them (it throws otherwise).
template <class PointRange, class PointMap>
std::vector<std::array<double, 3>> validated_points(const PointRange& points, const PointMap& pmap) {
  std::vector<CGAL::Simple_cartesian<double>::Point_3> xyz;
  xyz.reserve(std::size(points));
  for (const auto& it : points) {
    const auto& p = get(pmap, it);
    xyz.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  validate_point_cloud(xyz);
  std::vector<std::array<double, 3>> out;
  out.reserve(xyz.size());
  for (const auto& p : xyz) out.push_back({p.x(), p.y(), p.z()});
  return out;
}
} // namespace internal

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
