// SPDX-License-Identifier: GPL-3.0-or-later
/*!
\class WeightingPolicy CGAL/Spherical_wavelet/weighting.h
\ingroup PkgSphericalWaveletConcepts
\cgalConcept

A weighting policy gives the facet measure α of the bio-Haar transform (paper
eqs 12 and 16): the weight w_l of child l of a parent is α of that child over
the sum of α of the 4 children. `CGAL::Spherical_wavelet::make_transform_weights()`
computes the weights once from a policy; any positive measure gives a
perfect-reconstruction transform.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Spherical_wavelet::Uniform}
\cgalHasModels{CGAL::Spherical_wavelet::Planar_area}
\cgalHasModels{CGAL::Spherical_wavelet::Spherical_area}
\cgalHasModels{CGAL::Spherical_wavelet::Exact_spherical_area}
\cgalHasModels{CGAL::Spherical_wavelet::Face_area_map}
\cgalHasModelsEnd

\sa `CGAL::Spherical_wavelet::Transform_weights`
*/
class WeightingPolicy {
public:
  /// \name Constants
  /// @{

  /// `true`: every child weight is 1/4 (eqs 13 and 17) and `facet_areas()` is
  /// never called.
  static constexpr bool is_uniform = false;

  /// Optional (`false` when absent): α depends only on the facet's shape on the
  /// sphere, hence is the same on the 20 rotated subtrees of the icosahedron's
  /// faces, and the weights of one subtree serve for all.
  static constexpr bool is_rotation_symmetric = false;

  /// @}

  /// \name Operations
  /// @{

  /// The policy's name, stored in model files: a built-in name makes a model
  /// file readable without the policy object.
  std::string name() const;

  /// α of every facet of `level` (size F_level = 20·4^level), positive; only
  /// called when `is_uniform` is `false`.
  std::vector<double> facet_areas(const CGAL::Spherical_wavelet::Icosahedral_hierarchy& h, int level) const;

  /// @}
};
