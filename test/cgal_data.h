// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// CGAL's data set for the tests that use it when it is installed.
#ifndef SPHERICAL_WAVELET_TEST_CGAL_DATA_H
#define SPHERICAL_WAVELET_TEST_CGAL_DATA_H

#include <CGAL/Bbox_3.h>
#include <CGAL/Simple_cartesian.h>

#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

// The vertices of a mesh of CGAL's data set (libcgal-demo's, unpacked by
// scripts/install_deps.sh --demo or pointed to by SW_DATA_DIR), as a scan gives
// them; empty when the file is not there. `file` is set to the path looked at.
inline std::vector<CGAL::Simple_cartesian<double>::Point_3> cgal_mesh_vertices(const std::string& name,
                                                                                std::string& file) {
  using Point = CGAL::Simple_cartesian<double>::Point_3;
  const char* env = std::getenv("SW_DATA_DIR");
  file = std::string(env ? env : SW_BINARY_DIR "/data/data") + "/meshes/" + name;
  std::ifstream in(file);
  std::vector<Point> pts;
  if (!in) return pts;
  std::string tok;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> tok >> nv >> nf >> ne;
  if (tok != "OFF" && tok != "COFF") return pts; // COFF: a color after each vertex (dino.off)
  pts.resize(nv);
  for (auto& p : pts) {
    double x, y, z;
    in >> x >> y >> z;
    in.ignore(1 << 20, '\n');
    p = Point(x, y, z);
  }
  if (!in.good()) pts.clear();
  return pts;
}

// The indices of the points of `points` (a cloud of one of CGAL's meshes) that an
// uneven sampling keeps: every point up to the middle of the box's longest axis,
// one in 10 beyond it (the paper's Fig. 7; fixed seed). bench_fit_suite's
// `uneven` variant and the tests of the fit on it.
template <class Point>
std::vector<std::size_t> uneven_subset(const std::vector<Point>& points) {
  const CGAL::Bbox_3 b = CGAL::bbox_3(points.begin(), points.end());
  int axis = 0;
  for (int d = 1; d < 3; ++d)
    if (b.max(d) - b.min(d) > b.max(axis) - b.min(axis)) axis = d;
  const double middle = 0.5 * (b.min(axis) + b.max(axis));
  std::mt19937 rng(20261225);
  std::uniform_int_distribution<int> tenth(0, 9);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i][axis] <= middle || tenth(rng) == 0) kept.push_back(i);
  return kept;
}

#endif
