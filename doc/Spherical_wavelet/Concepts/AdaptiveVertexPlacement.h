// SPDX-License-Identifier: GPL-3.0-or-later
/*!
\class AdaptiveVertexPlacement CGAL/Spherical_wavelet/selective_fusion.h
\ingroup PkgSphericalWaveletConcepts
\cgalConcept

A vertex placement puts the vertices of the crack-free surface of an adaptive
set of active facets (selective fusion, paper §6.2). Every vertex is a vertex
of the hierarchy's level J; the placement gives it a position from what
`CGAL::Spherical_wavelet::Adaptive_surface_input` shows of the surface. It is
passed to `CGAL::Spherical_wavelet::adaptive_surface()` and
`CGAL::Spherical_wavelet::simplify_model()` as the named parameter
`vertex_placement`; the enum `CGAL::Spherical_wavelet::Vertex_placement` names
the built-in models at run time.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Spherical_wavelet::Least_squares_placement}
\cgalHasModels{CGAL::Spherical_wavelet::Offset_placement}
\cgalHasModels{CGAL::Spherical_wavelet::Finest_level_placement}
\cgalHasModels{CGAL::Spherical_wavelet::Coarsest_active_level_placement}
\cgalHasModelsEnd
*/
class AdaptiveVertexPlacement {
public:
  /// A position for every hierarchy vertex of level J that the surface uses
  /// (`result[v]`, size V_J; the entries of unused vertices are not read).
  template <class K>
  std::vector<std::array<double, 3>> operator()(const CGAL::Spherical_wavelet::Adaptive_surface_input<K>& in) const;
};
