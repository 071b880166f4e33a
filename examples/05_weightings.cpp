// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 5: which weighting? The child weights w_l of eqs 12 and 16 from
// four policies side by side: uniform (eq. 13, w = 1/4), planar (flat triangles'
// areas), spherical (spherical triangles' areas), exact (those in MPFR, rounded once).
//
//   05_weightings [J]      (J in 1..8, default 5)
//
// Prints the weights of the children of facet 7 of level 0 and of a facet of level
// J-1, then each level's distance to an ellipsoid under each weighting. Writes
// weights_<name>.ply: level 1, facet 7's children colored by weight (blue 0.21, white 0.25, red 0.29).
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/Spherical_wavelet/weighting.h>
#include <CGAL/Spherical_wavelet/write_surfaces.h>
#include <CGAL/Simple_cartesian.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;

int main(int argc, char** argv) {
  char* end = nullptr;
  const long arg = argc == 2 ? std::strtol(argv[1], &end, 10) : 5;
  if (argc > 2 || (argc == 2 && (end == argv[1] || *end || arg < 1 || arg > 8)))
    return std::fprintf(stderr, "usage: 05_weightings [J], J an integer in 1..8\n"), 2;
  const int J = int(arg);
  try {
    const SW::Icosahedral_hierarchy h(J);
    //! [fragment]
    // A policy gives each facet an area, made into the normalised weights of every parent's 4 children.
    const SW::Transform_weights weights[] = {
        SW::make_transform_weights(h, SW::Uniform()), SW::make_transform_weights(h, SW::Planar_area()),
        SW::make_transform_weights(h, SW::Spherical_area()), SW::make_transform_weights(h, SW::Exact_spherical_area())};
    std::printf("w_0..w_3: weights of the children 4k+l of parent k (l = 0 the central child)\n");
    for (const SW::Transform_weights& w : weights)
      for (const int j : {1, J}) { // children of facet 7 of level 0, of facet 7*4^(J-1) of level J-1
        const std::size_t c = std::size_t(4 * 7) << (2 * (j - 1)); // the first child
        std::printf("%-9s children at level %d: %.15f %.15f %.15f %.15f\n", w.name().c_str(), j, w.child_weight(j, c),
                    w.child_weight(j, c + 1), w.child_weight(j, c + 2), w.child_weight(j, c + 3));
      }
    //! [fragment]
    for (const SW::Transform_weights& w : weights) { // level 1, facet 7's children colored by weight
      SW::Level_surface_mesh m;
      SW::level_to_face_graph(h, 1, m);
      auto color = m.add_property_map<SW::Level_surface_mesh::Face_index, CGAL::IO::Color>("f:color").first;
      for (auto f : faces(m)) { // x: -1 blue, 0 white, 1 red
        const double x = std::clamp((w.child_weight(1, f) - 0.25) / 0.04, -1.0, 1.0);
        color[f] = f / 4 != 7 ? CGAL::IO::Color(90, 90, 90)
                              : CGAL::IO::Color(255 * std::min(1.0, 1 + x), 255 * (1 - std::abs(x)), 255 * std::min(1.0, 1 - x));
      }
      SW::write_mesh("weights_" + w.name() + ".ply", m, CGAL::parameters::use_binary_mode(false));
    }
    const SW::synthetic::Ellipsoid<K> truth(1.0, 0.7, 0.5);
    std::vector<Point> nodes; // one ellipsoid's dome: node k is facet k's direction, stretched
    for (std::size_t k = 0; k < SW::number_of_facets(J); ++k)
      nodes.emplace_back(h.facet_direction(J, k)[0], 0.7 * h.facet_direction(J, k)[1], 0.5 * h.facet_direction(J, k)[2]);

    std::printf("\nmean distance from level j's surface vertices to the ellipsoid (1 x 0.7 x 0.5), 1e-3 units:\n"
                "%5s %10s %10s %10s %10s\n", "level", "uniform", "planar", "spherical", "exact");
    for (int j = 0; j <= J; ++j) {
      std::printf("%5d", j);
      for (const SW::Transform_weights& w : weights) {
        const auto v = SW::surface_vertices_from_facet_values(h, j, SW::synthesize(SW::analyze(nodes, w), j, w));
        double s = 0;
        for (const auto& p : v) s += truth.distance(Point(p[0], p[1], p[2]));
        std::printf(" %10.5f", 1e3 * s / double(v.size()));
      }
      std::printf("\n");
    }
    return 0;
  } catch (const std::exception& e) { // Memory_limit_exceeded
    std::fprintf(stderr, "05_weightings: %s\n", e.what());
    return 1;
  }
}
