// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file fit_suite_open3d.h
/// \brief Open3D's screened Poisson reconstruction for `bench_fit_suite`, behind a
/// plain-data interface: Open3D's headers (its own Eigen settings, fmt) stay out of
/// the CGAL translation unit. Built only when CMake finds Open3D (`SW_WITH_OPEN3D`).
#ifndef SW_BENCHMARK_FIT_SUITE_OPEN3D_H
#define SW_BENCHMARK_FIT_SUITE_OPEN3D_H

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace sw_bench {

/// The reconstruction kept, at the depth whose face count is closest (log ratio)
/// to the target.
struct Open3d_poisson_result {
  bool ok = false;
  std::string error;
  int depth = -1;
  double seconds = 0;           ///< normal estimation + orientation + Poisson at `depth`, wall clock
  std::vector<double> xyz;      ///< vertices, x y z interleaved
  std::vector<int> triangles;   ///< vertex indices, 3 per face
  std::vector<std::pair<int, std::size_t>> tried; ///< (depth, faces) of every depth run
};

/// KNN-30 normals, `OrientNormalsConsistentTangentPlane(30)`, then
/// `TriangleMesh::CreateFromPointCloudPoisson` at depths 4..8 (stopping once a depth
/// gives more than twice `target_faces`). `threads` > 0 caps the OpenMP threads of
/// the normal estimation; Poisson itself runs on one thread (its parallel path
/// crashes at random, isl-org/Open3D#6828).
Open3d_poisson_result open3d_poisson(const std::vector<double>& xyz, std::size_t target_faces, int threads);

} // namespace sw_bench

#endif
