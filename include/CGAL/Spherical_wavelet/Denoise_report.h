// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Denoise_report.h
/// \ingroup PkgSphericalWaveletDenoising
/// \brief The choices and the report of the detail filters (denoise.h): how σ_j
/// is obtained, which part of a geometric detail is thresholded, the universal
/// threshold, and what filtering did to each level of each channel.
#ifndef CGAL_SPHERICAL_WAVELET_DENOISE_REPORT_H
#define CGAL_SPHERICAL_WAVELET_DENOISE_REPORT_H

#include <CGAL/Spherical_wavelet/name_tables.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletDenoising
 *  @{ */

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

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
