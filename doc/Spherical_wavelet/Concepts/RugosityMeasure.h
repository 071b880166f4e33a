// SPDX-License-Identifier: GPL-3.0-or-later
/*!
\class RugosityMeasure CGAL/Spherical_wavelet/selective_fusion.h
\ingroup PkgSphericalWaveletConcepts
\cgalConcept

A rugosity measure ranks the parent facets of selective fusion (paper §6.2):
the smaller a parent's rugosity, the sooner its 4 children fuse into it. It is
passed to `CGAL::Spherical_wavelet::selective_fusion()` and
`CGAL::Spherical_wavelet::simplify_model()` as the named parameter
`rugosity_measure`, and to `CGAL::Spherical_wavelet::rugosity_levels()`; the enum
`CGAL::Spherical_wavelet::Rugosity_measure` names the built-in models at run time.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Spherical_wavelet::Relative_rugosity}
\cgalHasModels{CGAL::Spherical_wavelet::Absolute_rugosity}
\cgalHasModels{CGAL::Spherical_wavelet::Magnitude_rugosity}
\cgalHasModels{CGAL::Spherical_wavelet::Deviation_rugosity}
\cgalHasModels{CGAL::Spherical_wavelet::Area_error_rugosity}
\cgalHasModelsEnd
*/
class RugosityMeasure {
public:
  /// The rugosity of every parent k of every level j = `coarsest`..J−1 of
  /// `model`, J its finest level, as `result[j][k]` (`result` has size J, its
  /// entries below `coarsest` are empty); `h` reaches level J and `coarsest` < J.
  template <class K>
  std::vector<std::vector<double>> operator()(const CGAL::Spherical_wavelet::Multiresolution_model<K>& model,
                                              const CGAL::Spherical_wavelet::Icosahedral_hierarchy& h,
                                              int coarsest) const;
};
