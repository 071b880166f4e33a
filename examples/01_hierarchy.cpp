// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 1: the subdivided icosahedron, its numbering, its dual (the dome).
//
//   01_hierarchy [j]        (j in 0..8, default 2)
//
// Builds levels 0..j and prints the children of one facet. Writes level j (level_j.off), its
// dome (dome_j.off: one pentagon or hexagon per vertex of level j) and, for
// i = 0..min(j, 2), numbering_i.ply: facet 7 of level 0 and its descendants colored by
// their child number at level 1 (shaded by the next one), other facets gray by index.
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/write_surfaces.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace SW = CGAL::Spherical_wavelet;
using Mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;

int main(int argc, char** argv) {
  char* end = nullptr;
  const long arg = argc == 2 ? std::strtol(argv[1], &end, 10) : 2;
  if (argc > 2 || (argc == 2 && (end == argv[1] || *end || arg < 0 || arg > 8)))
    return std::fprintf(stderr, "usage: 01_hierarchy [j], j an integer in 0..8\n"), 2;
  const int j = int(arg);
  try {
    const SW::Icosahedral_hierarchy h(j); // levels 0..j, as flat arrays

    //! [fragment]
    // The numbering: facet k of level i has children 4k+l at level i+1 (l = 0 the
    // central one, l = 1+v the one at its corner v) and parent k/4 at level i-1.
    const std::size_t k = 7;
    const auto& p = h.facet(0, k);
    std::printf("facet %zu of level 0: vertices %u %u %u\n", k, p[0], p[1], p[2]);
    for (int l = 0; l < 4 && j > 0; ++l) {
      const std::size_t c = SW::Icosahedral_hierarchy::child(k, l);
      std::printf("  child l = %d: facet %zu of level 1, vertices %2u %2u %2u, parent %zu\n", l, c, h.facet(1, c)[0],
                  h.facet(1, c)[1], h.facet(1, c)[2], SW::Icosahedral_hierarchy::parent(c));
    }

    // Level j as a Surface_mesh (face f is facet f of the hierarchy), and the dome:
    // one node per facet at its direction on the unit sphere, each with 3 neighbors.
    Mesh level, dome;
    SW::level_to_face_graph(h, j, level);
    SW::dome_to_face_graph(h, j, dome);
    SW::write_mesh("level_" + std::to_string(j) + ".off", level);
    SW::write_mesh("dome_" + std::to_string(j) + ".off", dome);
    //! [fragment]

    for (int i = 0; i <= std::min(j, 2); ++i) { // the numbering as face colors
      Mesh m;
      SW::level_to_face_graph(h, i, m);
      auto color = m.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
      const unsigned char hue[4][3] = {{230, 60, 50}, {50, 140, 230}, {60, 180, 80}, {240, 180, 30}};
      for (auto f : faces(m)) {
        const std::size_t n = f, g = 80 + 150 * n / SW::number_of_facets(i); // gray from the index
        const unsigned char* c = hue[i > 0 ? (n >> (2 * (i - 1))) & 3 : 0]; // child number at level 1
        const double s = i > 1 ? 0.55 + 0.15 * double((n >> (2 * (i - 2))) & 3) : 1.0;
        color[f] = (n >> (2 * i)) == k ? CGAL::IO::Color(c[0] * s, c[1] * s, c[2] * s) : CGAL::IO::Color(g, g, g);
      }
      SW::write_mesh("numbering_" + std::to_string(i) + ".ply", m, CGAL::parameters::use_binary_mode(false));
    }

    std::size_t pentagons = 0; // the 12 icosahedron vertices keep valence 5
    for (auto f : faces(dome)) pentagons += degree(f, dome) == 5;
    std::printf("level %d: V = %zu, E = %zu, F = %zu  (V, E, F: vertices, edges, faces = 10*4^j+2, 30*4^j, 20*4^j)\n",
                j, std::size_t(num_vertices(level)), std::size_t(num_edges(level)), std::size_t(num_faces(level)));
    std::printf("dome  %d: %zu nodes, %zu cells (%zu pentagons, the others hexagons)\n", j,
                std::size_t(num_vertices(dome)), std::size_t(num_faces(dome)), pentagons);
    std::printf("wrote level_%d.off, dome_%d.off and numbering_0..%d.ply\n", j, j, std::min(j, 2));
    return 0;
  } catch (const std::exception& e) { // every error of the package is a std::runtime_error
    std::fprintf(stderr, "01_hierarchy: %s\n", e.what());
    return 1;
  }
}
