// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 1: the subdivided icosahedron and its dual, the geodesic dome.
//
//   hierarchy_to_off [j]        (default j = 3)
//
// Builds levels 0..j, writes level j as a triangle mesh (level_j.off) and its
// dome as a polygon mesh (dome_j.off, one pentagon or hexagon per vertex of
// level j), and prints the counts V, E, F and the cell kinds.
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
// The OFF-only IO header: CGAL/IO/polygon_mesh_io.h would pull in every format
// and cost much more compile time for the same result.
#include <CGAL/boost/graph/IO/OFF.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace SW = CGAL::Spherical_wavelet;
using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main(int argc, char** argv) {
  try {
    const int j = argc > 1 ? std::atoi(argv[1]) : 3;

    // Levels 0..j as flat arrays; throws Invalid_input for j outside [0, 13]
    // and Memory_limit_exceeded, before allocating, if j is too deep for this machine.
    SW::Icosahedral_hierarchy h(j);

    // Level j as a Surface_mesh. Faces are added in hierarchical order, so face
    // index k of `level` is facet k of the hierarchy (its children are 4k..4k+3
    // at level j+1).
    Mesh level;
    SW::level_to_face_graph(h, j, level);

    // The dome: one node per facet (at the facet's direction on the unit sphere),
    // one cell per primal vertex. Every node has exactly 3 neighbors.
    Mesh dome;
    SW::dome_to_face_graph(h, j, dome);

    const std::string level_file = "level_" + std::to_string(j) + ".off";
    const std::string dome_file = "dome_" + std::to_string(j) + ".off";
    if (!CGAL::IO::write_OFF(level_file, level) || !CGAL::IO::write_OFF(dome_file, dome)) {
      std::fprintf(stderr, "hierarchy_to_off: cannot write %s or %s\n", level_file.c_str(), dome_file.c_str());
      return 1;
    }

    // The 12 original icosahedron vertices keep valence 5 at every level: they
    // become the dome's 12 pentagons; every vertex created later has valence 6.
    std::size_t pentagons = 0, hexagons = 0;
    for (auto f : faces(dome)) (degree(f, dome) == 5 ? pentagons : hexagons) += 1;

    std::printf("level %d: V = %zu, E = %zu, F = %zu  (formulas: 10*4^j+2, 30*4^j, 20*4^j)\n", j,
                std::size_t(num_vertices(level)), std::size_t(num_edges(level)), std::size_t(num_faces(level)));
    std::printf("dome  %d: nodes = %zu, edges = %zu, cells = %zu (%zu pentagons, %zu hexagons)\n", j,
                std::size_t(num_vertices(dome)), std::size_t(num_edges(dome)), std::size_t(num_faces(dome)),
                pentagons, hexagons);
    std::printf("wrote %s and %s\n", level_file.c_str(), dome_file.c_str());
    return 0;
  } catch (const std::exception& e) {
    // Every error of the package is a CGAL::Spherical_wavelet::Error (a std::runtime_error).
    std::fprintf(stderr, "hierarchy_to_off: %s\n", e.what());
    return 1;
  }
}
