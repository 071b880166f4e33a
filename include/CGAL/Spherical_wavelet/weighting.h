// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file weighting.h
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
/// positive measure gives a perfect-reconstruction transform.
///
/// | policy                  | α(T)                                         | cost (level 10) |
/// |-------------------------|----------------------------------------------|-----------------|
/// | `Uniform`               | 1 (eq. 13 / 17)                              | none            |
/// | `Planar_area`           | flat triangle area                           | 1×              |
/// | `Spherical_area`        | spherical excess in doubles, edge form       | 1×              |
/// | `Exact_spherical_area`  | spherical excess at `precision` bits, rounded once | ≈ 1× (certified double-double, MPFR fallback) |
/// | `Face_area_map<PMap>`   | user values on the finest level, summed upwards | —            |
#ifndef CGAL_SPHERICAL_WAVELET_WEIGHTING_H
#define CGAL_SPHERICAL_WAVELET_WEIGHTING_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/spherical_area_double.h>
#include <CGAL/Spherical_wavelet/internal/spherical_area_mpfr.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {

/// Uniform weights 1/4 (eqs 13 and 17 of the paper).
struct Uniform {
  static constexpr bool is_uniform = true; ///< the transform skips the areas
  /// "uniform"
  std::string name() const { return "uniform"; }
  /// F_level ones (unused by the transform: `is_uniform`).
  std::vector<double> facet_areas(const Icosahedral_hierarchy&, int level) const {
    return std::vector<double>(number_of_facets(level), 1.0);
  }
};

/// Area of the flat triangle through the facet's 3 vertices. An approximation:
/// the 4 children's flat areas do not sum to the parent's (22 % off at level 0,
/// about 4× less per level).
struct Planar_area {
  static constexpr bool is_uniform = false; ///< needs areas
  static constexpr bool is_rotation_symmetric = true; ///< a function of the facet's shape only
  /// "planar"
  std::string name() const { return "planar"; }
  /// Flat areas of the F_level facets of `level`.
  std::vector<double> facet_areas(const Icosahedral_hierarchy& h, int level) const {
    std::vector<double> a(number_of_facets(level));
    const auto& V = h.vertices();
    const auto& F = h.facets(level);
    for (std::size_t k = 0; k < a.size(); ++k)
      a[k] = internal::triangle_area(V[F[k][0]], V[F[k][1]], V[F[k][2]]);
    return a;
  }
};

/// Spherical excess in doubles (eq. 12/16 with the closed formula of
/// Van Oosterom–Strackee, edge form of the numerator) of the hierarchy's double
/// vertices. Relative error against the exact area of the ideal facet
/// (`Exact_spherical_area`), max of 2000 random facets a level (test
/// `Weighting.SphericalAreaErrorPerLevelOnDeepFacets`, which requires ≤ 4·2^j·2^-52):
/// 0.6–1.15 × 2^j·2^-52, i.e. 1.5e-14 at level 6, 2.5e-13 at level 10, 8.8e-13 at
/// level 12 (in 20,000 facets a level: up to 1.45 ×, and 2.9e-13 at level 10). Nearly all
/// of it is the rounding of the vertices seen through edges of length ≈ 2^-j; the
/// formula itself, on given vertices, errs by ≤ 1e-13 at level 10 (doc/DESIGN.md §3).
struct Spherical_area {
  static constexpr bool is_uniform = false; ///< needs areas
  static constexpr bool is_rotation_symmetric = true; ///< a function of the facet's shape only
  /// "spherical"
  std::string name() const { return "spherical"; }
  /// Spherical areas (doubles) of the F_level facets of `level`.
  std::vector<double> facet_areas(const Icosahedral_hierarchy& h, int level) const {
    std::vector<double> a(number_of_facets(level));
    const auto& V = h.vertices();
    const auto& F = h.facets(level);
    for (std::size_t k = 0; k < a.size(); ++k)
      a[k] = internal::spherical_triangle_area(V[F[k][0]], V[F[k][1]], V[F[k][2]]);
    return a;
  }
};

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
/// (about 2^-83 relative at level 10, 2^-79 at level 13). When every value within
/// ρ + βα of the double-double result rounds to the same double, that double is both
/// the correctly rounded area and the rounding of the MPFR value, and is returned;
/// otherwise (never seen at levels 0..13 with 128 bits; always when β ≥ 1 ulp, e.g. at
/// 64 bits) the facet is evaluated in MPFR. ≈ 0.3 µs a facet instead of ≈ 6 µs.
/// The certificate is checked against `facet_area` (pure MPFR) on every facet of
/// levels 0..6 and random facets of levels 7..13 (test_core, `FastPaths`).
///
/// Cost: the subdivided icosahedron is invariant under its 60 rotations, which act
/// simply transitively on (facet, first vertex) pairs of level 0; since subdivision
/// is a rule on ordered triples, facet `f·4^j + i` of level j has the same area as
/// facet `i` of root facet 0. Only F_j/20 facets are evaluated, by a depth-first walk
/// that computes each node's midpoints once. A level costs about what
/// `Spherical_area` costs (benchmark/README.md §Core, `BM_area_precompute`).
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

/// \brief User-supplied measure: a readable property map from the hierarchical
/// facet index (`std::size_t`, or a `Surface_mesh::Face_index` of the finest-level
/// mesh, whose index equals it) of level `finest_level` to a positive `double`.
/// Coarser levels get the sums of their children, so the measure is additive
/// like an area.
template <class FaceAreaMap>
struct Face_area_map {
  static constexpr bool is_uniform = false; ///< needs areas
  FaceAreaMap map;  ///< facet index of `finest_level` → weight
  int finest_level; ///< the level the map's keys index
  /// Wraps `m`, whose keys are the facets of level `finest`.
  Face_area_map(FaceAreaMap m, int finest) : map(m), finest_level(finest) {}
  /// "user"
  std::string name() const { return "user"; }
  /// The map's values at `finest_level`, summed over descendants for a coarser `level`.
  /// \throws Invalid_input if `level` > `finest_level` or a value is not positive and finite.
  std::vector<double> facet_areas(const Icosahedral_hierarchy&, int level) const {
    if (level > finest_level)
      throw Invalid_input("Face_area_map: level " + std::to_string(level) + " is finer than the map's level " +
                          std::to_string(finest_level));
    using Key = typename boost::property_traits<FaceAreaMap>::key_type;
    std::vector<double> a(number_of_facets(finest_level));
    for (std::size_t k = 0; k < a.size(); ++k) {
      a[k] = double(get(map, Key(k)));
      if (!(a[k] > 0) || !std::isfinite(a[k]))
        throw Invalid_input("Face_area_map: facet " + std::to_string(k) + " has a non-positive or non-finite weight");
    }
    for (int j = finest_level; j > level; --j) {
      std::vector<double> p(number_of_facets(j - 1));
      for (std::size_t k = 0; k < p.size(); ++k) p[k] = a[4 * k] + a[4 * k + 1] + a[4 * k + 2] + a[4 * k + 3];
      a.swap(p);
    }
    return a;
  }
};

/// Convenience: `Face_area_map<FaceAreaMap>(m, finest_level)`.
template <class FaceAreaMap>
Face_area_map<FaceAreaMap> make_face_area_map(FaceAreaMap m, int finest_level) {
  return Face_area_map<FaceAreaMap>(m, finest_level);
}

} // namespace Spherical_wavelet
} // namespace CGAL

#endif
