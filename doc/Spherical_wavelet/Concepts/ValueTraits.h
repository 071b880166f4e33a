// SPDX-License-Identifier: GPL-3.0-or-later
/*!
\class ValueTraits CGAL/Spherical_wavelet/Value_traits.h
\ingroup PkgSphericalWaveletConcepts
\cgalConcept

The arithmetic the bio-Haar transform needs on the values it carries (node
positions, colors, normals, scalars): a vector space over `double`.
`CGAL::Spherical_wavelet::Value_traits<T>` is the package's model for a value
type `T`; specialise it for a type of one's own. The transform only forms
affine combinations of the values of a parent's 4 children, whose weights sum
to 1, so points may be treated as their vectors from the origin.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Spherical_wavelet::Value_traits (any T with +\, − and double · T)}
\cgalHasModels{CGAL::Spherical_wavelet::Value_traits<double>}
\cgalHasModels{CGAL::Spherical_wavelet::Value_traits<std::array<FT\,N>>}
\cgalHasModels{CGAL::Spherical_wavelet::Value_traits<CGAL::Point_3<K>>}
\cgalHasModelsEnd
*/
class ValueTraits {
public:
  /// The value type.
  typedef unspecified_type T;

  /// The additive identity (never a default-constructed `T` scaled by 0: such a
  /// value may hold indeterminate coordinates).
  static T zero();

  /// a + b.
  static T add(const T& a, const T& b);

  /// a − b.
  static T sub(const T& a, const T& b);

  /// s · a.
  static T scale(double s, const T& a);
};
