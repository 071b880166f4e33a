// SPDX-License-Identifier: GPL-3.0-or-later
/*!
\class SyntheticShape CGAL/Spherical_wavelet/synthetic_shapes.h
\ingroup PkgSphericalWaveletConcepts
\cgalConcept

A synthetic shape is a closed surface centered at the origin with known truth:
it samples point clouds with their true normals and measures the distance of
any point to itself, for tests and benchmarks (synthetic_shapes.h).

\cgalHasModelsBegin
\cgalHasModels{CGAL::Spherical_wavelet::synthetic::Sphere}
\cgalHasModels{CGAL::Spherical_wavelet::synthetic::Ellipsoid}
\cgalHasModels{CGAL::Spherical_wavelet::synthetic::Superquadric}
\cgalHasModels{CGAL::Spherical_wavelet::synthetic::Surface_of_revolution}
\cgalHasModels{CGAL::Spherical_wavelet::synthetic::Torus}
\cgalHasModels{CGAL::Spherical_wavelet::synthetic::Arrow_tip}
\cgalHasModels{CGAL::Spherical_wavelet::synthetic::Box}
\cgalHasModels{CGAL::Spherical_wavelet::synthetic::Capsule_union}
\cgalHasModelsEnd
*/
class SyntheticShape {
public:
  /// The point type of a CGAL kernel `K`.
  typedef unspecified_type Point_3;

  /// `n` points on the surface with their true unit outward normals; the same
  /// `seed` gives the same cloud with any standard library.
  CGAL::Spherical_wavelet::Point_cloud<K> sample(std::size_t n, std::uint64_t seed) const;

  /// The unsigned distance from `p` to the surface (exact or bounded as each
  /// model states).
  double distance(const Point_3& p) const;

  /// The radius of a ball centered at the origin enclosing the surface.
  double bounding_radius() const;

  /// The shape's name.
  std::string name() const;
};
