// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 7: selective fusion (paper §6.2, Fig. 13) of a box: its flat
// sides fuse into large facets, its rounded edges stay fine.
//
//   07_simplify            (no argument)
//
// Fits a level-5 model to a sampled box, fuses with a rugosity threshold (1, 2
// and all steps) and to a face budget, and prints the active facets per level.
// Writes fusion_pattern.ply (the active facets on the level-J surface, colored
// by level, crack-free or not) and fused_surface.off (the closed, crack-free surface).
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/selective_fusion.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/Spherical_wavelet/write_surfaces.h>
#include <CGAL/Simple_cartesian.h>
#include <cstdio>
#include <exception>

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;
using Mesh = SW::Level_surface_mesh;

int main(int argc, char**) {
  if (argc > 1) return std::fprintf(stderr, "usage: 07_simplify (no argument)\n"), 2;
  try {
    const int J = 5; // half-extents 1, 0.6, 0.4; 81920 points, 20480 nodes
    const auto cloud = SW::synthetic::Box<K>(1.0, 0.6, 0.4).sample(4 * SW::number_of_facets(J), 1);
    const auto model = SW::make_multiresolution_model(SW::fit_geodesic_dome(cloud.points, SWP::level(J)), "spherical");
    const SW::Icosahedral_hierarchy h(J);
    std::printf("box, %zu points, level %d: %zu facets\n", cloud.size(), J, SW::number_of_facets(J));
    std::printf("active: facets left; triangles: of the crack-free surface; then the active facets of level 0..%d\n", J);
    auto row = [&](const char* name, const SW::Adaptive_facets& a) {
      std::printf("%-22s %7zu %9zu  ", name, a.facets.size(), a.surface_faces);
      for (int j = 0; j <= J; ++j) std::printf(" %5zu", a.count(j));
      std::printf("\n");
    };
    std::printf("%-22s %7s %9s\n", "fusion", "active", "triangles");

    //! [fragment]
    // Fuse the 4 children of a parent into it while their rugosity (mean distance
    // to the parent's tangent plane, / the parent's size) is below 0.01; step s
    // fuses at level J-s. Or fuse the smoothest parents first down to a face budget.
    row("threshold, 1 step", SW::selective_fusion(model, h, SWP::threshold(0.01).fusion_steps(1)));
    row("threshold, 2 steps", SW::selective_fusion(model, h, SWP::threshold(0.01).fusion_steps(2)));
    const SW::Adaptive_facets fused = SW::selective_fusion(model, h, SWP::threshold(0.01));
    row("threshold, all steps", fused);
    row("target 2000 faces", SW::selective_fusion(model, h, SWP::target_faces(2000)));

    // The closed, crack-free surface: neighbors at most one level apart, a coarse
    // facet split at the midpoints of its finer neighbors' edges.
    Mesh surface;
    SW::adaptive_surface(model, h, fused, surface);
    SW::write_mesh("fused_surface.off", surface);
    //! [fragment]

    // The pattern itself: each active facet (j, k) as the triangle of its 3
    // corners, vertices of level j and so of level J, placed on the level-J surface.
    const auto at = SW::surface_vertices_from_facet_values(h, J, model.level_points(J));
    Mesh pattern;
    auto color = pattern.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
    const unsigned char hue[6][3] = {{120, 40, 160}, {40, 90, 200}, {40, 170, 190},
                                     {90, 190, 70},  {240, 190, 40}, {230, 80, 50}}; // level 0..5
    for (const SW::Active_facet& f : fused.facets) {
      Mesh::Vertex_index v[3];
      for (int i = 0; i < 3; ++i) {
        const auto& p = at[h.facet(f.level, f.index)[i]];
        v[i] = pattern.add_vertex(K::Point_3(p[0], p[1], p[2]));
      }
      color[pattern.add_face(v[0], v[1], v[2])] = CGAL::IO::Color(hue[f.level % 6][0], hue[f.level % 6][1], hue[f.level % 6][2]);
    }
    SW::write_mesh("fusion_pattern.ply", pattern, CGAL::parameters::use_binary_mode(false));
    std::printf("wrote fused_surface.off (%zu triangles, closed: %s) and fusion_pattern.ply (%zu facets)\n",
                std::size_t(surface.number_of_faces()), CGAL::is_closed(surface) ? "yes" : "no", fused.facets.size());
    return 0;
  } catch (const std::exception& e) { // Memory_limit_exceeded, File_error
    std::fprintf(stderr, "07_simplify: %s\n", e.what());
    return 1;
  }
}
