// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Point_cloud.h
/// \ingroup PkgSphericalWaveletInput
/// \brief The plain point cloud the package reads, generates and fits.
///
/// Kept apart from `read_point_cloud.h` so that code using clouds does not
/// pull in the file parsers.
#ifndef CGAL_SPHERICAL_WAVELET_POINT_CLOUD_H
#define CGAL_SPHERICAL_WAVELET_POINT_CLOUD_H

#include <CGAL/Simple_cartesian.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletInput
 *  @{ */

/// \brief Points with optional per-point normals and colors.
///
/// `normals` and `colors` are either empty (the attribute is absent) or have
/// exactly `points.size()` entries, index for index.
template <class K = CGAL::Simple_cartesian<double>>
struct Point_cloud {
  using Kernel = K;                      ///< the CGAL kernel of the points
  using Point_3 = typename K::Point_3;   ///< point type
  using Vector_3 = typename K::Vector_3; ///< normal type

  std::vector<Point_3> points;                ///< the samples, finite (validate_point_cloud.h)
  std::vector<Vector_3> normals;              ///< empty if none; not necessarily unit length
  std::vector<std::array<double, 3>> colors;  ///< empty if none; RGB in [0,1]

  /// Number of points.
  std::size_t size() const { return points.size(); }
  /// Whether every point has a normal (`normals.size() == size()`).
  bool has_normals() const { return !normals.empty(); }
  /// Whether every point has a color (`colors.size() == size()`).
  bool has_colors() const { return !colors.empty(); }

  /// Keeps the points i with `keep[i]` true, with their attributes.
  void keep_if(const std::vector<bool>& keep) {
    std::size_t o = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!keep[i]) continue;
      points[o] = points[i];
      if (has_normals()) normals[o] = normals[i];
      if (has_colors()) colors[o] = colors[i];
      ++o;
    }
    points.resize(o);
    if (has_normals()) normals.resize(o);
    if (has_colors()) colors.resize(o);
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
