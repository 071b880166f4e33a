// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example: selective fusion (paper §6.2, Fig. 13) of a box, whose flat
// sides fuse into large facets while its (rounded) edges stay fine.
//
//   1. sample a box (flat sides) and fit a level-5 model to it;
//   2. fuse with a rugosity threshold, 1, 2 and all steps (the paper's "one step",
//      "two steps" from level J): count active facets per level and triangles;
//   3. fuse to a face budget instead (smoothest parents first);
//   4. write the crack-free surface and the adaptive dome as OFF files.
//
// Run: ./simplify_model   (no arguments; a few seconds; writes two .off files here)
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/selective_fusion.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <fstream>

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main() {
  // 1. A box with half-extents 1, 0.6, 0.4: 81,920 points, a level-5 dome (20,480 nodes).
  const int J = 5;
  const SW::synthetic::Box<K> box(1.0, 0.6, 0.4);
  const auto cloud = box.sample(4 * SW::number_of_facets(J), 1);
  const auto dome = SW::fit_geodesic_dome(cloud.points, SWP::level(J));
  const auto model = SW::make_multiresolution_model(dome, "spherical");
  const SW::Icosahedral_hierarchy h(J);
  std::printf("box, %zu points, level %d: %zu facets\n\n", cloud.size(), J, SW::number_of_facets(J));

  // 2. Threshold 0.01 on the rugosity (mean distance of the children to the
  //    parent's tangent plane, in units of the parent's size).
  std::printf("%-22s %8s %9s   active facets per level 0..%d\n", "fusion", "active", "triangles", J);
  auto row = [&](const char* name, const SW::Adaptive_facets& a) {
    std::printf("%-22s %8zu %9zu  ", name, a.facets.size(), a.surface_faces);
    for (int j = 0; j <= J; ++j) std::printf(" %5zu", a.count(j));
    std::printf("\n");
  };
  row("threshold, 1 step", SW::selective_fusion(model, h, SWP::threshold(0.01).fusion_steps(1)));
  row("threshold, 2 steps", SW::selective_fusion(model, h, SWP::threshold(0.01).fusion_steps(2)));
  const auto all = SW::selective_fusion(model, h, SWP::threshold(0.01));
  row("threshold, all steps", all);

  // 3. A face budget: the smoothest parents first until 2,000 triangles.
  const auto budget = SW::selective_fusion(model, h, SWP::target_faces(2000));
  row("target 2000 faces", budget);

  // 4. The closed, crack-free surface (neighbors at most one level apart, coarse
  //    facets split at the midpoints of finer neighbors) and the adaptive dome.
  Mesh surface, wire;
  SW::adaptive_surface(model, h, all, surface);
  SW::adaptive_dome(model, h, all, wire);
  std::ofstream("simplified_box.off") << surface;
  std::ofstream("simplified_box_dome.off") << wire;
  std::printf("\nwrote simplified_box.off (%zu triangles, closed: %s) and simplified_box_dome.off (%zu nodes)\n",
              std::size_t(surface.number_of_faces()), CGAL::is_closed(surface) ? "yes" : "no",
              std::size_t(wire.number_of_vertices()));
  return 0;
}
