// SPDX-License-Identifier: GPL-3.0-or-later
// The examples' one helper: where CGAL's data set is on this machine.
#ifndef SPHERICAL_WAVELET_EXAMPLES_CGAL_DATA_H
#define SPHERICAL_WAVELET_EXAMPLES_CGAL_DATA_H

#include <cstdlib>
#include <fstream>
#include <string>

#ifndef SW_EXAMPLE_DATA_DIR
#define SW_EXAMPLE_DATA_DIR ""
#endif

// A file of CGAL's data set ($SW_DATA_DIR, then the build tree's data/data, where
// the tests find it), "" when it is not on this machine.
inline std::string cgal_data(const std::string& name) {
  for (const char* dir : {static_cast<const char*>(std::getenv("SW_DATA_DIR")), SW_EXAMPLE_DATA_DIR})
    if (dir && *dir && std::ifstream(std::string(dir) + "/" + name)) return std::string(dir) + "/" + name;
  return "";
}

#endif
