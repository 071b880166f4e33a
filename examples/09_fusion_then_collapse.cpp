// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 9: selective fusion as the fast first stage of a simplification,
// CGAL's Lindstrom-Turk edge collapse as the last one (fusion_edge_collapse.h).
//
//   09_fusion_then_collapse      (no argument)
//
// An ellipsoid's level-5 model (20480 facets) is simplified to 1000 triangles: by
// fusion alone, by edge collapse alone, by fusion to at most min(16 N, (N + F)/2) =
// 10740 triangles then edge collapse. Fusion's triangles are the hierarchy's, edge
// collapse's follow the curvature and come closer, but each edge it removes costs a
// priority-queue update: fusion removes most of them for nearly nothing.
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/fusion_edge_collapse.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <cmath>
#include <cstdio>
#include <exception>

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;
namespace SMS = CGAL::Surface_mesh_simplification;
using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

double mean_distance(const Mesh& from, const Mesh& to) { // from the vertices of `from` to the surface `to`
  CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>> tree(faces(to).first, faces(to).second, to);
  double sum = 0;
  for (auto v : from.vertices()) sum += std::sqrt(tree.squared_distance(from.point(v)));
  return sum / double(from.number_of_vertices());
}

int main(int argc, char**) {
  if (argc > 1) return std::fprintf(stderr, "usage: 09_fusion_then_collapse (no argument)\n"), 2;
  try {
    const int J = 5;           // the model's level
    const std::size_t N = 1000; // the triangles wanted
    const auto cloud = SW::synthetic::Ellipsoid<K>(1.0, 0.6, 0.3).sample(4 * SW::number_of_facets(J), 1);
    const auto model = SW::make_multiresolution_model(SW::fit_geodesic_dome(cloud.points, SWP::level(J)), "spherical");
    const SW::Icosahedral_hierarchy h(J);
    Mesh full;
    SW::surface_from_facet_values(h, J, model.level_points(J), full);

    //! [fragment]
    // Fusion alone: the smoothest parents first until N triangles.
    Mesh fused;
    SW::adaptive_surface(model, h, SW::selective_fusion(model, h, SWP::target_faces(N)), fused);
    // Edge collapse alone, from the full resolution: stop once E < 3N/2 + 1.
    Mesh collapsed = full;
    const int removed = SMS::edge_collapse(collapsed, SMS::Count_stop_predicate<Mesh>(3 * N / 2 + 1),
                                           CGAL::parameters::get_cost(SMS::LindstromTurk_cost<Mesh>())
                                               .get_placement(SMS::LindstromTurk_placement<Mesh>()));
    collapsed.collect_garbage();
    // Both: fusion to min(16 N, (N + F)/2) triangles, then edge collapse to N.
    Mesh both;
    const SW::Fusion_collapse_result r = SW::fusion_edge_collapse(model, h, N, both);
    //! [fragment]

    std::printf("ellipsoid, level %d: %zu triangles -> %zu; mean distance: from the full-resolution vertices\n\n"
                "%-26s %9s %15s %15s\n", J, std::size_t(full.number_of_faces()), N, "method", "triangles",
                "edges collapsed", "mean distance");
    std::printf("%-26s %9zu %15d %15.3e\n", "fusion alone", std::size_t(fused.number_of_faces()), 0,
                mean_distance(full, fused));
    std::printf("%-26s %9zu %15d %15.3e\n", "edge collapse alone", std::size_t(collapsed.number_of_faces()), removed,
                mean_distance(full, collapsed));
    std::printf("%-26s %9zu %15zu %15.3e   (fusion to %zu first)\n", "fusion, then edge collapse", r.faces,
                r.collapsed_edges, mean_distance(full, both), r.fused_faces);
    return CGAL::is_closed(both) ? 0 : 1;
  } catch (const std::exception& e) { // Memory_limit_exceeded
    std::fprintf(stderr, "09_fusion_then_collapse: %s\n", e.what());
    return 1;
  }
}
