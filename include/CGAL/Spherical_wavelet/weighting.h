// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file weighting.h
/// \ingroup PkgSphericalWaveletWeighting
/// \brief Weighting policies of the bio-Haar transform: the facet measure α
/// of eqs 12/16 (DESIGN §3).
///
/// A model of the concept `WeightingPolicy` provides
/// \code
///   static constexpr bool is_uniform;     // true: w = 1/4, no areas needed (eqs 13/17)
///   static constexpr bool is_rotation_symmetric; // optional (default false): α depends only on
///                                        // the facet's shape on the sphere, hence is the same on
///                                        // the 20 rotated subtrees of the icosahedron's faces
///   std::string name() const;
///   // α of every facet of `level` (size F_level); only called when !is_uniform
///   std::vector<double> facet_areas(const Icosahedral_hierarchy& h, int level) const;
/// \endcode
/// The transform normalises α over the 4 children of each parent, so any
/// positive measure gives a perfect-reconstruction transform. The built-in
/// policies have one header each in `Policies/Weighting/`; this header includes
/// them all. `make_transform_weights(h, name)` (Transform_weights.h) is their
/// run-time table.
///
/// | policy                  | α(T)                                                 |
/// |-------------------------|------------------------------------------------------|
/// | `Uniform`               | 1 (eq. 13 / 17): no areas computed                   |
/// | `Planar_area`           | flat triangle area                                   |
/// | `Spherical_area`        | spherical excess in doubles, edge form               |
/// | `Exact_spherical_area`  | spherical excess at `precision` bits, rounded once (certified double-double, MPFR fallback) |
/// | `Face_area_map<PMap>`   | user values on the finest level, summed upwards      |
///
/// benchmark/README.md (§Core) times their precomputation.
#ifndef CGAL_SPHERICAL_WAVELET_WEIGHTING_H
#define CGAL_SPHERICAL_WAVELET_WEIGHTING_H

#include <CGAL/Spherical_wavelet/Policies/Weighting/Exact_spherical_area.h>
#include <CGAL/Spherical_wavelet/Policies/Weighting/Face_area_map.h>
#include <CGAL/Spherical_wavelet/Policies/Weighting/Planar_area.h>
#include <CGAL/Spherical_wavelet/Policies/Weighting/Spherical_area.h>
#include <CGAL/Spherical_wavelet/Policies/Weighting/Uniform.h>

#endif
