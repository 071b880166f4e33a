// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file version.h
/// \ingroup PkgSphericalWaveletModel
/// \brief Version of the Spherical_wavelet package, the same as `project(VERSION ...)`
/// in the top-level CMakeLists.txt (a test compares them).
#ifndef CGAL_SPHERICAL_WAVELET_VERSION_H
#define CGAL_SPHERICAL_WAVELET_VERSION_H
/** \addtogroup PkgSphericalWaveletModel
 *  @{ */

/// The major version number.
#define CGAL_SPHERICAL_WAVELET_VERSION_MAJOR 0
/// The minor version number.
#define CGAL_SPHERICAL_WAVELET_VERSION_MINOR 1
/// The patch version number.
#define CGAL_SPHERICAL_WAVELET_VERSION_PATCH 0
/// "MAJOR.MINOR.PATCH"
#define CGAL_SPHERICAL_WAVELET_VERSION "0.1.0"
/// MAJOR * 10000 + MINOR * 100 + PATCH, for comparisons in `#if`
#define CGAL_SPHERICAL_WAVELET_VERSION_NR                                                                         \
  (CGAL_SPHERICAL_WAVELET_VERSION_MAJOR * 10000 + CGAL_SPHERICAL_WAVELET_VERSION_MINOR * 100 +                      \
   CGAL_SPHERICAL_WAVELET_VERSION_PATCH)

/** @} */
#endif
