// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 4: the levels of detail of a model. Every level j of the
// model is a closed triangle surface (vertex = mean of the nodes of its 5 or 6
// facets); coarse levels keep the overall shape, fine levels the details.
//
//   04_levels [CLOUD]      (default: CGAL's meshes/bull.off, a shape with limbs,
//                           else a generated U of capsules)
//
// Writes level_j.off for every level j here and prints, per level, its size,
// whether it is closed, its volume and how far the cloud's points are from it.
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/fit_report.h>
#include <CGAL/Spherical_wavelet/read_point_cloud.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/Spherical_wavelet/wrap_start.h>
#include <CGAL/Spherical_wavelet/write_surfaces.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>

#include "cgal_data.h"

#include <cstdio>
#include <exception>
#include <string>

namespace SW = CGAL::Spherical_wavelet;
using K = CGAL::Simple_cartesian<double>;

int main(int argc, char** argv) {
  if (argc > 2) return std::fprintf(stderr, "usage: 04_levels [CLOUD]\n"), 2;
  try {
    const std::string name = argc == 2 ? argv[1] : "meshes/bull.off", file = argc == 2 ? name : cgal_data(name);
    const SW::Point_cloud<K> cloud =
        file.empty() ? SW::synthetic::Capsule_union<K>::u_shape().sample(20000, 1) : SW::read_point_cloud<K>(file);
    const auto model = SW::make_multiresolution_model(SW::fit_geodesic_dome_from_wrap(cloud.points).dome, "spherical");
    const SW::Fit_report report = SW::compute_fit_report(model, cloud.points);
    std::printf("%s, %zu points, levels 0..%d\n", file.empty() ? "generated U of capsules" : name.c_str(),
                cloud.size(), model.finest_level());
    std::printf("volume: in %% of level J's; mean, max: distance from the points to the surface, %% of the diagonal\n");
    std::printf("%5s %9s %9s %7s %9s %8s %8s\n", "level", "vertices", "faces", "closed", "volume", "mean", "max");

    const SW::Icosahedral_hierarchy h(model.finest_level()); // one hierarchy for every level
    double volume_J = 0;
    for (int j = model.finest_level(); j >= 0; --j) { // finest first: level J's volume is the reference
      //! [fragment]
      // Level j of the model as a closed Surface_mesh: 20*4^j triangles, face k
      // beside node k; the same mesh as a file (the format from the extension).
      SW::Level_surface_mesh mesh;
      SW::make_level_mesh(model, j, h, mesh);
      SW::write_mesh("level_" + std::to_string(j) + ".off", mesh);

      // Its size, its volume, and the distance from the cloud to it.
      const double volume = CGAL::Polygon_mesh_processing::volume(mesh);
      if (j == model.finest_level()) volume_J = volume;
      const SW::Level_fit_error& e = report.levels[std::size_t(j - model.coarsest_level())];
      std::printf("%5d %9zu %9zu %7s %8.2f%% %7.3f%% %7.3f%%\n", j, std::size_t(mesh.number_of_vertices()),
                  std::size_t(mesh.number_of_faces()), CGAL::is_closed(mesh) ? "yes" : "no", 100 * volume / volume_J,
                  100 * e.relative_mean, 100 * e.relative_max);
      //! [fragment]
    }
    std::printf("wrote level_0.off .. level_%d.off\n", model.finest_level());
    return 0;
  } catch (const std::exception& e) { // File_error, Corrupt_file, Invalid_input, Memory_limit_exceeded
    std::fprintf(stderr, "04_levels: %s\n", e.what());
    return 1;
  }
}
