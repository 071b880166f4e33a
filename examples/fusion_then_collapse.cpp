// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example: selective fusion as the fast first stage of a simplification,
// CGAL's Lindstrom–Turk edge collapse as the last one (fusion_edge_collapse.h).
//
//   1. sample an ellipsoid (two very different curvatures) and fit a level-5 model;
//   2. simplify its 20,480 facets to 1,000 triangles three ways: fusion alone,
//      edge collapse alone (from the full resolution), fusion to
//      min(16 N, (N + F)/2) = 10,740 triangles then edge collapse;
//   3. compare their distance to the full-resolution surface and the work done.
//
// Fusion's triangles are the hierarchy's (nearly equilateral), edge collapse's
// follow the curvature: at the same count edge collapse is more accurate, but
// every edge it removes costs a priority-queue update. Fusion removes most of them
// for nearly nothing where the surface is flattest.
//
// Run: ./fusion_then_collapse   (no arguments; a few seconds)
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/fusion_edge_collapse.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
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

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;
namespace SMS = CGAL::Surface_mesh_simplification;
using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

// Mean distance from the vertices of `from` to the surface `to`.
double mean_distance(const Mesh& from, const Mesh& to) {
  CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>> tree(
      faces(to).first, faces(to).second, to);
  double sum = 0;
  for (auto v : from.vertices()) sum += std::sqrt(tree.squared_distance(from.point(v)));
  return sum / double(from.number_of_vertices());
}

int main() {
  // 1. An ellipsoid with half-axes 1, 0.6, 0.3 and a level-5 model of it.
  const int J = 5;
  const std::size_t N = 1000;
  const auto cloud = SW::synthetic::Ellipsoid<K>(1.0, 0.6, 0.3).sample(4 * SW::number_of_facets(J), 1);
  const auto model = SW::make_multiresolution_model(SW::fit_geodesic_dome(cloud.points, SWP::level(J)), "spherical");
  const SW::Icosahedral_hierarchy h(J);
  Mesh full;
  SW::surface_from_facet_values(h, J, model.level_points(J), full);

  // 2a. Fusion alone: smoothest parents first until N triangles.
  Mesh fused;
  SW::adaptive_surface(model, h, SW::selective_fusion(model, h, SWP::target_faces(N)), fused);
  // 2b. Edge collapse alone, from the full resolution: stop once E < 3N/2 + 1.
  Mesh collapsed = full;
  const int removed = SMS::edge_collapse(collapsed, SMS::Count_stop_predicate<Mesh>(3 * N / 2 + 1),
                                         CGAL::parameters::get_cost(SMS::LindstromTurk_cost<Mesh>())
                                             .get_placement(SMS::LindstromTurk_placement<Mesh>()));
  collapsed.collect_garbage();
  // 2c. Both: fusion to min(16 N, (N + F)/2), then edge collapse to N (half the collapses).
  Mesh both;
  const SW::Fusion_collapse_result r = SW::fusion_edge_collapse(model, h, N, both);

  // 3. Mean distance of the full-resolution vertices to each result.
  std::printf("ellipsoid, level %d: %zu triangles -> %zu\n\n", J, std::size_t(full.number_of_faces()), N);
  std::printf("%-26s %9s %15s %15s\n", "method", "triangles", "edges collapsed", "mean distance");
  std::printf("%-26s %9zu %15d %15.3e\n", "fusion alone", std::size_t(fused.number_of_faces()), 0,
              mean_distance(full, fused));
  std::printf("%-26s %9zu %15d %15.3e\n", "edge collapse alone", std::size_t(collapsed.number_of_faces()), removed,
              mean_distance(full, collapsed));
  std::printf("%-26s %9zu %15zu %15.3e   (fusion to %zu first)\n", "fusion, then edge collapse", r.faces,
              r.collapsed_edges, mean_distance(full, both), r.fused_faces);
  return CGAL::is_closed(both) ? 0 : 1;
}
