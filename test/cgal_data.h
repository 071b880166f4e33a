// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// CGAL's data set for the tests that use it when it is installed.
#ifndef SPHERICAL_WAVELET_TEST_CGAL_DATA_H
#define SPHERICAL_WAVELET_TEST_CGAL_DATA_H

#include <CGAL/Simple_cartesian.h>

#include <cstdlib>
#include <fstream>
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
  if (tok != "OFF") return pts;
  pts.resize(nv);
  for (auto& p : pts) {
    double x, y, z;
    in >> x >> y >> z;
    p = Point(x, y, z);
  }
  if (!in.good()) pts.clear();
  return pts;
}

#endif
