// SPDX-License-Identifier: GPL-3.0-or-later
/*!
\class FitVisitor CGAL/Spherical_wavelet/fit_geodesic_dome.h
\ingroup PkgSphericalWaveletConcepts
\cgalConcept

A fit visitor follows `CGAL::Spherical_wavelet::fit_geodesic_dome()` and
`CGAL::Spherical_wavelet::fit_geodesic_dome_from_wrap()` level by level and may
cancel them, in the way of CGAL's `Surface_mesh_simplification` visitors. It is
passed by reference as the named parameter `visitor` (wrap it in `std::ref`).
Deriving from `CGAL::Spherical_wavelet::Fit_visitor_base` gives every member a
default that does nothing.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Spherical_wavelet::Fit_visitor_base}
\cgalHasModelsEnd
*/
class FitVisitor {
public:
  /// Called before the first iteration of `level`, which has `nodes` nodes.
  void on_level_started(int level, std::size_t nodes);

  /// Called after each iteration; returning `false` cancels the fit, which then
  /// throws `CGAL::Spherical_wavelet::Cancelled`.
  bool on_iteration(int level, int iteration, double mean_error);

  /// Called when a level stops, with its report.
  void on_level_finished(const CGAL::Spherical_wavelet::Fit_level_report& report);
};
