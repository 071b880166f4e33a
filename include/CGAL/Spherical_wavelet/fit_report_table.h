// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file fit_report_table.h
/// \ingroup PkgSphericalWaveletLevels
/// \brief The fit report as plain data, and its text table.
///
/// Kept apart from `fit_report.h` (which computes the report with an AABB tree
/// over a `Surface_mesh`, an expensive include) so that the model file reader
/// (`model_io.h`, which can store a report) and the `info` command stay light.
#ifndef CGAL_SPHERICAL_WAVELET_FIT_REPORT_TABLE_H
#define CGAL_SPHERICAL_WAVELET_FIT_REPORT_TABLE_H

#include <cstddef>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletLevels
 *  @{ */

/// \brief Distance from the input points to the closed surface of one level
/// (DESIGN §5). Absolute values are in the cloud's units; the `relative_*`
/// values are the same divided by the cloud's bounding-box diagonal.
struct Level_fit_error {
  int level = 0;          ///< j
  std::size_t faces = 0;  ///< triangles of the level-j surface, 20·4^j
  double mean = 0;        ///< mean point-to-surface distance
  double rms = 0;         ///< root mean square distance
  double p99 = 0;         ///< 99th percentile (nearest rank: the ⌈0.99·n⌉-th smallest)
  double max = 0;         ///< largest distance (one-sided Hausdorff, cloud → surface)
  /// The absolute values above divided by the bounding-box diagonal (`set_relative()`).
  ///@{
  double relative_mean = 0, relative_rms = 0, relative_p99 = 0, relative_max = 0;
  ///@}

  /// Fills the `relative_*` fields from the absolute ones (0 when `diagonal` ≤ 0).
  void set_relative(double diagonal) {
    const double s = diagonal > 0 ? 1.0 / diagonal : 0.0;
    relative_mean = mean * s;
    relative_rms = rms * s;
    relative_p99 = p99 * s;
    relative_max = max * s;
  }
};

/// \brief Per-level fit errors of a model against the cloud it was fitted to.
struct Fit_report {
  std::size_t number_of_points = 0; ///< points measured
  /// points of the cloud; more than `number_of_points` when a sample was measured
  std::size_t number_of_input_points = 0;
  double bbox_diagonal = 0;         ///< diagonal of the points' bounding box
  std::vector<Level_fit_error> levels; ///< one row per level, coarsest first
};

/// \brief Distance from one level's closed surface back to the cloud
/// (`compute_surface_to_cloud_distance`): what the point → surface report cannot
/// see, a surface that strays from the object. A web spanned across the gap
/// between two parts, or a patch over a region without samples, is far from every
/// point. Area-weighted over the surface; distances to the nearest input point
/// (not to a surface through the points), so about half a point spacing even on a
/// perfect fit.
struct Surface_to_cloud_distance {
  int level = 0;                ///< j
  std::size_t faces = 0;        ///< triangles of the level-j surface
  double mean = 0;              ///< area-weighted mean distance to the nearest input point
  double p99 = 0;               ///< area-weighted 99th percentile
  double max = 0;               ///< largest distance (one-sided Hausdorff, surface → cloud, on the samples)
  /// `mean`, `p99` and `max` divided by the bounding-box diagonal.
  ///@{
  double relative_mean = 0, relative_p99 = 0, relative_max = 0; ///< the same / bbox diagonal
  ///@}
  double far_distance = 0;      ///< the threshold of `far_area_fraction`: 2 % of the bbox diagonal, or 3 point spacings if more
  double relative_far_distance = 0; ///< `far_distance` / bbox diagonal
  double far_area_fraction = 0; ///< share of the surface's area farther than `far_distance` from every point
};

/// \brief Prints `d` in one line (relative distances and the far share, with
/// what a large share usually means).
inline void print_surface_to_cloud_distance(std::ostream& os, const Surface_to_cloud_distance& d) {
  char line[320];
  std::snprintf(line, sizeof line,
                "distance from level %d's surface back to the nearest input point: mean %.3e, p99 %.3e, max %.3e of "
                "the diagonal; %.1f %% of its area is farther than %.3g (%.3g of the diagonal) from every point%s\n",
                d.level, d.relative_mean, d.relative_p99, d.relative_max, 100.0 * d.far_area_fraction, d.far_distance,
                d.relative_far_distance,
                d.far_area_fraction >= 0.01 ? " (webs across gaps between parts, or parts without samples)" : "");
  os << line;
}

/// \brief Prints `report` as a fixed-width table, one row per level, with a
/// one-line heading naming the point count and the diagonal.
/// \param os output stream (not modified beyond the text written)
/// \param report the report to print
inline void print_fit_report(std::ostream& os, const Fit_report& report) {
  char line[256];
  if (report.number_of_input_points > report.number_of_points)
    std::snprintf(line, sizeof line,
                  "distance from a sample of %zu of the %zu input points (spread evenly in space) to each level's "
                  "closed surface (bbox diagonal %.6g)\n",
                  report.number_of_points, report.number_of_input_points, report.bbox_diagonal);
  else
    std::snprintf(line, sizeof line, "distance from %zu input points to each level's closed surface (bbox diagonal %.6g)\n",
                  report.number_of_points, report.bbox_diagonal);
  os << line;
  std::snprintf(line, sizeof line, "%5s %10s %11s %11s %11s %11s %10s %10s %10s %10s\n", "level", "faces", "mean",
                "rms", "p99", "max", "mean/diag", "rms/diag", "p99/diag", "max/diag");
  os << line;
  for (const Level_fit_error& l : report.levels) {
    std::snprintf(line, sizeof line, "%5d %10zu %11.4e %11.4e %11.4e %11.4e %10.3e %10.3e %10.3e %10.3e\n", l.level,
                  l.faces, l.mean, l.rms, l.p99, l.max, l.relative_mean, l.relative_rms, l.relative_p99,
                  l.relative_max);
    os << line;
  }
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
