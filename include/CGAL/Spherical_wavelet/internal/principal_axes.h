// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// The package's one principal component analysis: the covariance of 3-D points and
// its eigen decomposition by Eigen's iterative self-adjoint solver. Not
// CGAL::Eigen_diagonalize_traits: its closed-form 3x3 path (computeDirect) gets the
// small eigenvalues only to about 1e-9 of the largest, too coarse to tell a
// collinear cloud from a coplanar one or a flat neighborhood from a curved one.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_PRINCIPAL_AXES_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_PRINCIPAL_AXES_H

#include <Eigen/Eigenvalues>

#include <array>
#include <cstddef>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// Mean, covariance eigenvalues (ascending) and unit eigenvectors (one after the
/// other, in the same order: the first is the normal of the best plane).
struct Principal_axes {
  std::array<double, 3> mean{{0, 0, 0}};
  std::array<double, 3> eigenvalues{{0, 0, 0}};
  std::array<double, 9> eigenvectors{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
};

/// Principal axes of the points `point(0..n−1)` (each read as `p[0], p[1], p[2]`),
/// mapped by `map` first (e.g. a scaling); `with_vectors` false computes the
/// eigenvalues only. \returns false when the solver fails (non-finite input).
template <class Point, class Map>
bool principal_axes(std::size_t n, const Point& point, const Map& map, Principal_axes& a, bool with_vectors = true) {
  a = Principal_axes();
  if (n == 0) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<double, 3> q = map(point(i));
    for (int k = 0; k < 3; ++k) a.mean[k] += q[k];
  }
  for (double& m : a.mean) m /= double(n);
  std::array<double, 6> cov{{0, 0, 0, 0, 0, 0}}; // xx, xy, xz, yy, yz, zz
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<double, 3> q = map(point(i));
    const double x = q[0] - a.mean[0], y = q[1] - a.mean[1], z = q[2] - a.mean[2];
    cov[0] += x * x, cov[1] += x * y, cov[2] += x * z, cov[3] += y * y, cov[4] += y * z, cov[5] += z * z;
  }
  for (double& v : cov) v /= double(n);
  Eigen::Matrix3d m;
  m << cov[0], cov[1], cov[2], cov[1], cov[3], cov[4], cov[2], cov[4], cov[5];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
      m, with_vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success) return false;
  for (int k = 0; k < 3; ++k) a.eigenvalues[k] = solver.eigenvalues()[k];
  if (with_vectors)
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) a.eigenvectors[3 * k + c] = solver.eigenvectors()(c, k);
  return true;
}

/// Principal axes of the points themselves.
template <class Point>
bool principal_axes(std::size_t n, const Point& point, Principal_axes& a, bool with_vectors = true) {
  return principal_axes(n, point, [](const auto& p) { return std::array<double, 3>{{p[0], p[1], p[2]}}; }, a,
                        with_vectors);
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
