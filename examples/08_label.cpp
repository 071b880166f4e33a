// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 8: the global shape label of a point cloud (paper §6.3,
// Fig. 14; rules: doc/labelling.md).
//
//   08_label            (no argument)
//
// Samples an amphora standing on +z (foot, wide shoulder, long thin neck, lip),
// labels it and prints each slice's 2-D tag and size, then the runs of slices at
// each description level, finest first. Writes amphora_runs.off: a level-4 model
// of the amphora whose vertices are colored by the run of their slice.
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/label_shape.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/Spherical_wavelet/write_surfaces.h>
#include <CGAL/Simple_cartesian.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;

int main(int argc, char**) {
  if (argc > 1) return std::fprintf(stderr, "usage: 08_label (no argument)\n"), 2;
  try {
    auto cloud = SW::synthetic::Surface_of_revolution<K>::amphora().sample(20000, 1);
    SW::synthetic::add_gaussian_noise(cloud, 0.002, 2); // 0.2 % of the bounding-box diagonal

    //! [fragment]
    // Align the cloud on its maximum elongation axis, cut it into 40 slices, tag
    // each slice in 2-D, group consecutive slices into runs by the trend of their size.
    const SW::Shape_label label = SW::label_shape(cloud.points, SWP::number_of_slices(40));
    std::printf("%zu points, %zu slices along the axis (%.3f, %.3f, %.3f)\n", label.number_of_points,
                label.slices.size(), label.axis[0], label.axis[1], label.axis[2]);
    std::printf("slice tags (c circle, e ellipse, p polygon, i irregular, s sparse) and radii, bottom to top:\n ");
    for (const SW::Slice_label& s : label.slices) std::printf(" %c%.2f", SW::to_string(s.shape)[0], s.radius);
    for (std::size_t l = 0; l < label.levels.size(); ++l) {
      std::printf("\ndescription %zu: [first..last slice, trend]", l);
      for (const SW::Shape_run& r : label.levels[l])
        std::printf("  [%zu..%zu %s]", r.first_slice, r.last_slice, SW::to_string(r.trend));
    }
    std::printf("\nglobal label: %s over %.0f%% of the axis, cross-sections %s\n", SW::to_string(label.label),
                100 * label.coverage, SW::to_string(label.shape));
    //! [fragment]

    // The runs of the finest description on a model of the amphora: a vertex takes
    // the color of the run of the slice its position along the axis falls in.
    const auto model = SW::make_multiresolution_model(SW::fit_geodesic_dome(cloud.points, SWP::level(4)), "spherical");
    SW::Level_surface_mesh mesh;
    SW::make_level_mesh(model, 4, SW::Icosahedral_hierarchy(4), mesh);
    const auto& runs = label.levels.front();
    const unsigned char hue[6][3] = {{230, 80, 50}, {40, 110, 210}, {240, 190, 40},
                                     {60, 170, 80}, {150, 70, 170}, {40, 180, 190}};
    auto color = mesh.add_property_map<SW::Level_surface_mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      double t = -label.axis_start;
      for (int i = 0; i < 3; ++i) t += (p[i] - label.axis_point[i]) * label.axis[i];
      const std::size_t s = std::size_t(std::clamp(t / label.slice_thickness, 0.0, double(label.slices.size() - 1)));
      std::size_t r = 0;
      while (r + 1 < runs.size() && runs[r].last_slice < s) ++r;
      color[v] = CGAL::IO::Color(hue[r % 6][0], hue[r % 6][1], hue[r % 6][2]);
    }
    SW::write_mesh("amphora_runs.off", mesh);
    std::printf("wrote amphora_runs.off (%zu runs colored)\n", runs.size());
    return 0;
  } catch (const std::exception& e) { // Invalid_input, Memory_limit_exceeded, File_error
    std::fprintf(stderr, "08_label: %s\n", e.what());
    return 1;
  }
}
