// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 8: the global shape label of a point cloud (paper §6.3,
// Fig. 14; rules: doc/labelling.md).
//
//   08_label [CLOUD]     (default: an amphora standing on +z: foot, wide shoulder,
//                         long thin neck, lip, sampled with 0.2 % noise)
//
// Labels the cloud and prints each slice's 2-D tag and size, then the runs of
// slices at each description level, finest first. Writes label_runs.ply: a
// level-4 model of the cloud, each vertex colored by the trend of its slice's run
// (constant yellow, increasing red, decreasing blue, convex green, concave purple).
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/label_shape.h>
#include <CGAL/Spherical_wavelet/read_point_cloud.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/Spherical_wavelet/write_surfaces.h>
#include <CGAL/Simple_cartesian.h>
#include <cmath>
#include <cstdio>
#include <exception>

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;

int main(int argc, char** argv) {
  if (argc > 2) return std::fprintf(stderr, "usage: 08_label [CLOUD]\n"), 2;
  try {
    auto cloud = argc == 2 ? SW::read_point_cloud<K>(argv[1])
                           : SW::synthetic::Surface_of_revolution<K>::amphora().sample(20000, 1);
    if (argc == 1) SW::synthetic::add_gaussian_noise(cloud, 0.002, 2); // 0.2 % of the bounding-box diagonal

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

    // The runs of the finest description on a model of the cloud: a vertex takes
    // the color of the trend of the run whose slice its position along the axis falls in.
    const auto model = SW::make_multiresolution_model(SW::fit_geodesic_dome(cloud.points, SWP::level(4)), "spherical");
    SW::Level_surface_mesh mesh;
    SW::make_level_mesh(model, 4, SW::Icosahedral_hierarchy(4), mesh);
    const auto& runs = label.levels.front();
    const unsigned char hue[5][3] = {{240, 190, 40}, {230, 80, 50}, {40, 110, 210}, // by Trend
                                     {60, 170, 80},  {150, 70, 170}};
    auto color = mesh.add_property_map<SW::Level_surface_mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      const std::size_t s = label.slice_of({p.x(), p.y(), p.z()});
      std::size_t r = 0;
      while (r + 1 < runs.size() && runs[r].last_slice < s) ++r;
      const unsigned char* c = hue[int(runs[r].trend)];
      color[v] = CGAL::IO::Color(c[0], c[1], c[2]);
    }
    SW::write_mesh("label_runs.ply", mesh);
    std::printf("wrote label_runs.ply (%zu runs colored)\n", runs.size());
    return 0;
  } catch (const std::exception& e) { // File_error, Corrupt_file, Invalid_input, Memory_limit_exceeded
    std::fprintf(stderr, "08_label: %s\n", e.what());
    return 1;
  }
}
