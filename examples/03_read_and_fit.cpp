// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 3: the whole front of the package in a few calls: read a point
// cloud, fit the geodesic dome to it, make the multiresolution model, and see
// how close each level of the model comes to the points (the fit report).
//
//   03_read_and_fit [CLOUD]      (.xyz, .pwn, .ply or .off; default: CGAL's
//                                 meshes/bunny00.off, else a generated ellipsoid)
//
// CGAL's data set is looked for in $SW_DATA_DIR, then in the build tree's
// data/data (as the tests do).
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/fit_report.h>
#include <CGAL/Spherical_wavelet/read_point_cloud.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/Spherical_wavelet/wrap_start.h>

#include <CGAL/Simple_cartesian.h>

#include "cgal_data.h"

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

namespace SW = CGAL::Spherical_wavelet;
using K = CGAL::Simple_cartesian<double>;

int main(int argc, char** argv) {
  if (argc > 2) return std::fprintf(stderr, "usage: 03_read_and_fit [CLOUD]\n"), 2;
  try {
    const std::string name = argc == 2 ? argv[1] : "meshes/bunny00.off", file = argc == 2 ? name : cgal_data(name);
    SW::Point_cloud<K> cloud;
    if (!file.empty()) cloud = SW::read_point_cloud<K>(file);
    else cloud = SW::synthetic::Ellipsoid<K>(1.0, 0.6, 0.4).sample(20000, 1);
    std::printf("input: %s, %zu points\n", file.empty() ? "generated ellipsoid" : name.c_str(), cloud.size());

    //! [fragment]
    // cloud -> fitted dome: the finest level J follows the cloud's size (about
    // 2 points per node); the fit starts from the cloud's alpha wrap mapped onto
    // the sphere, or from the sphere itself when no wrap has genus 0.
    const SW::Wrap_fit<K> fit = SW::fit_geodesic_dome_from_wrap<CGAL::Parallel_if_available_tag>(cloud.points);
    std::printf("fitted level %d (%zu nodes), started from the %s\n", fit.dome.level, fit.dome.nodes.size(),
                fit.start == SW::Fit_start::Wrap ? "alpha wrap" : "sphere");

    // fitted dome -> model: the bio-Haar analysis of the node positions with
    // spherical-area weights (eqs 12-17): 20 coarse nodes and 3 details per parent.
    const SW::Multiresolution_model<K> model = SW::make_multiresolution_model(fit.dome, "spherical");

    // model -> how well each level j approximates the cloud: the distance from
    // every point to the closed surface of level j.
    const SW::Fit_report report = SW::compute_fit_report(model, cloud.points);
    SW::print_fit_report(std::cout, report);
    //! [fragment]
    std::printf("(faces: triangles of level j's closed surface; mean, rms, p99 (99th percentile), max:\n"
                " distances from the points to it, then the same divided by the cloud's box diagonal)\n");
    return 0;
  } catch (const std::exception& e) { // File_error, Corrupt_file, Invalid_input, Memory_limit_exceeded
    std::fprintf(stderr, "03_read_and_fit: %s\n", e.what());
    return 1;
  }
}
