// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Exact_spherical_area.h
/// \ingroup PkgSphericalWaveletWeighting
/// \brief A `WeightingPolicy` (weighting.h): α = the spherical excess of the facet evaluated in MPFR, rounded once.
#ifndef CGAL_SPHERICAL_WAVELET_POLICIES_WEIGHTING_EXACT_SPHERICAL_AREA_H
#define CGAL_SPHERICAL_WAVELET_POLICIES_WEIGHTING_EXACT_SPHERICAL_AREA_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/spherical_area_mpfr.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletWeighting
 *  @{ */

/// \brief Spherical excess with the vertices and the area evaluated in MPFR at
/// `precision` bits (default 128), rounded once to the nearest double.
///
/// Error bound of the MPFR evaluation: a level-j facet has a relative error below
/// β = 2^{-(precision − 2j − 8)} (each of the j normalised midpoints and the final
/// triple product lose at most a few bits, and the cancellation in the triple
/// product of a small triangle costs ≤ 2 bits per level); so the returned double
/// is within 0.5 ulp + β·α of the true area: with 128 bits and j ≤ 13, the
/// correctly rounded value except when the true area lies within 2^-84 relative of
/// a rounding boundary. The test suite checks it against 256 bits.
///
/// Fast path (`facet_areas`), same doubles bitwise: the vertices and the area are
/// first evaluated in double-double (internal/spherical_area_mpfr.h) with a rigorous
/// bound ρ on the error, ρ/α ≤ 4(Δnum/num + Δden/den + 57·2^-106) where, with the
/// vertex error e_j ≤ (8 + 80j)·2^-106 and L the facet's chord perimeter,
/// Δnum ≤ e(1+e)(L + 6e) + 3e² + 54·2^-106·|b−a||c−a| and Δden ≤ 6e + 3e² + 78·2^-106
/// (of order 2^-80 relative at levels 10..13). When every value within
/// ρ + βα of the double-double result rounds to the same double, that double is both
/// the correctly rounded area and the rounding of the MPFR value, and is returned;
/// otherwise (rare with 128 bits; always when β ≥ 1 ulp, e.g. at 64 bits) the facet
/// is evaluated in MPFR, at a far higher cost.
/// The certificate is checked against `facet_area` (pure MPFR) on every facet of
/// levels 0..6 and random facets of levels 7..13 (test_core, `FastPaths`).
///
/// Cost: the subdivided icosahedron is invariant under its 60 rotations, which act
/// simply transitively on (facet, first vertex) pairs of level 0; since subdivision
/// is a rule on ordered triples, facet `f·4^j + i` of level j has the same area as
/// facet `i` of root facet 0. Only F_j/20 facets are evaluated, by a depth-first walk
/// that computes each node's midpoints once. A level costs about what
/// `Spherical_area` costs (benchmark/README.md §Core, `BM_area_precompute`).
/// \cgalModels{WeightingPolicy}
struct Exact_spherical_area {
  static constexpr bool is_uniform = false;            ///< areas, not eq. 13's constant weights
  static constexpr bool is_rotation_symmetric = true; ///< a function of the facet's shape only
  int precision = 128; ///< MPFR precision p in bits of the evaluation (64..4096)
  /// 128 bits: β ≤ 2^-94 to level 13, far below half an ulp (2^-53) of any area.
  Exact_spherical_area() = default;
  /// `bits` of MPFR precision. \throws Invalid_input unless 64 ≤ bits ≤ 4096.
  explicit Exact_spherical_area(int bits) : precision(bits) {
    if (bits < 64 || bits > 4096)
      throw Invalid_input("Exact_spherical_area: precision " + std::to_string(bits) + " not in [64, 4096] bits");
  }
  /// "exact" (the run-time name, `make_transform_weights`).
  std::string name() const { return "exact"; }

  /// Exact area of a single facet k of `level`, without building the level:
  /// pure MPFR (the reference of the fast path).
  double facet_area(const Icosahedral_hierarchy& h, int level, std::size_t k) const {
    internal::Mpfr_spherical_area eval(precision);
    mpfr_t r;
    mpfr_init2(r, precision);
    eval.area(h.facet(0, k >> (2 * level)), level, k, r);
    const double d = mpfr_get_d(r, MPFR_RNDN);
    mpfr_clear(r);
    return d;
  }

  /// Exact areas of every facet of `level` (the certified fast path, see above).
  std::vector<double> facet_areas(const Icosahedral_hierarchy& h, int level) const {
    const std::size_t per_root = std::size_t(1) << (2 * level);
    std::vector<double> a(number_of_facets(level));
    internal::exact_subtree_areas(h.facet(0, 0), level, precision, a.data());
    for (std::size_t f = 1; f < 20; ++f)
      std::copy(a.begin(), a.begin() + per_root, a.begin() + f * per_root);
    return a;
  }
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
