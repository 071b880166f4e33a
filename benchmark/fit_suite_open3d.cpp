// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file fit_suite_open3d.cpp
/// \brief Open3D's side of `bench_fit_suite` (see fit_suite_open3d.h).
#include "fit_suite_open3d.h"

#include <open3d/geometry/KDTreeSearchParam.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/utility/Logging.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>

namespace sw_bench {

namespace {
/// Open3D's bundled PoissonRecon writes a warning to stderr per coarse evaluation
/// ("getValue assumes leaf node", thousands per run): silenced while it runs, so
/// that neither the terminal nor the timing pays for them.
struct Quiet_stderr {
  int saved = -1;
  Quiet_stderr() {
    std::fflush(stderr);
    saved = dup(2);
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) dup2(null, 2), close(null);
  }
  ~Quiet_stderr() {
    std::fflush(stderr);
    if (saved >= 0) dup2(saved, 2), close(saved);
  }
};
} // namespace

Open3d_poisson_result open3d_poisson(const std::vector<double>& xyz, std::size_t target_faces, int threads) {
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Open3d_poisson_result r;
  try {
    open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
#ifdef _OPENMP
    // Normal estimation runs in Open3D's OpenMP loops: same cap as TBB's.
    if (threads > 0) omp_set_num_threads(threads);
#endif
    open3d::geometry::PointCloud pcd;
    pcd.points_.reserve(xyz.size() / 3);
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) pcd.points_.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);

    const auto t0 = Clock::now();
    pcd.EstimateNormals(open3d::geometry::KDTreeSearchParamKNN(30));
    pcd.OrientNormalsConsistentTangentPlane(30);
    const double normal_seconds = since(t0);

    // Poisson on one thread: its multi-threaded path crashes at random
    // (isl-org/Open3D#6828; seen here on bear after armadillo).
    double best_score = 0;
    std::shared_ptr<open3d::geometry::TriangleMesh> best;
    for (int depth = 4; depth <= 8; ++depth) {
      std::shared_ptr<open3d::geometry::TriangleMesh> mesh;
      double s = 0;
      {
        const Quiet_stderr quiet;
        const auto t1 = Clock::now();
        mesh = std::get<0>(open3d::geometry::TriangleMesh::CreateFromPointCloudPoisson(
            pcd, std::size_t(depth), 0.0f, 1.1f, false, 1));
        s = since(t1);
      }
      const std::size_t faces = mesh ? mesh->triangles_.size() : 0;
      r.tried.emplace_back(depth, faces);
      if (faces == 0) continue;
      const double score = std::abs(std::log(double(faces) / double(target_faces)));
      if (!best || score < best_score) {
        best = mesh, best_score = score, r.depth = depth, r.seconds = normal_seconds + s;
      }
      if (double(faces) > 2.0 * double(target_faces)) break; // deeper only adds faces
    }
    if (!best) {
      r.error = "no surface at depths 4..8";
      return r;
    }
    r.xyz.reserve(3 * best->vertices_.size());
    for (const auto& v : best->vertices_) r.xyz.insert(r.xyz.end(), {v.x(), v.y(), v.z()});
    r.triangles.reserve(3 * best->triangles_.size());
    for (const auto& t : best->triangles_) r.triangles.insert(r.triangles.end(), {t.x(), t.y(), t.z()});
    r.ok = true;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

} // namespace sw_bench
