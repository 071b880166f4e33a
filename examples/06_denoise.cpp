// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 6: acquisition-noise filtering in the wavelet domain (paper
// §6.1, Figs 10-11; denoise.h, doc/denoising.md).
//
//   06_denoise            (no argument)
//
// A vase with known truth is sampled, noise is added, the dome is fitted and the
// model built. Each filter works on a copy of the model and is judged by the
// distance from the level-J closed surface to the true vase. Writes the level-J
// surface unfiltered (noisy.off), with levels 3, 4 zeroed (zeroed.off), thresholded (thresholded.off).
#include <CGAL/Spherical_wavelet/denoise.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/Spherical_wavelet/write_surfaces.h>
#include <CGAL/Simple_cartesian.h>
#include <cstdio>
#include <exception>
#include <functional>

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;
using Model = SW::Multiresolution_model<K>;
constexpr int J = 5; // the model's finest level: 20480 nodes

int main(int argc, char**) {
  if (argc > 1) return std::fprintf(stderr, "usage: 06_denoise (no argument)\n"), 2;
  try {
    const auto vase = SW::synthetic::Surface_of_revolution<K>::vase();
    auto cloud = vase.sample(50000, 1);
    SW::synthetic::add_gaussian_noise(cloud, 0.005, 2); // sigma = 0.5 % of the bounding-box diagonal
    const Model noisy = SW::make_multiresolution_model(SW::fit_geodesic_dome(cloud.points, SWP::level(J)), "spherical");
    const SW::Icosahedral_hierarchy h(J);

    // Mean distance from the vertices of level j's surface to the true vase, / its radius.
    auto error = [&](const Model& m, int j) {
      double s = 0;
      const auto vertices = SW::surface_vertices_from_facet_values(h, j, m.level_points(j));
      for (const auto& v : vertices) s += vase.distance(K::Point_3(v[0], v[1], v[2]));
      return s / double(vertices.size()) / vase.bounding_radius();
    };
    auto show = [&](const char* what, const std::function<void(Model&)>& filter, int j = J, const char* file = "") {
      Model m = noisy; // the filters work in place: keep the original
      filter(m);
      std::printf("  %-44s level %d  %.3e  %+4.0f %%\n", what, j, error(m, j), 100 * (error(m, j) / error(noisy, j) - 1));
      if (*file) SW::write_level_mesh(file, m, j);
    };
    std::printf("vase, 50000 points, noise 0.5 %% of the diagonal, level %d model\n", J);
    std::printf("  filter, level shown, mean distance to the truth (of the vase's radius), change vs unfiltered:\n");
    show("unfiltered", [](Model&) {}, J, "noisy.off");

    //! [fragment]
    // (a) The paper: zero the details of chosen levels (level j's details are what
    // level j+1 adds: zeroing level J-1 makes every node of level J its parent's).
    show("zero level 4 (paper Fig. 10c)", [](Model& m) { SW::zero_detail_levels(m, {4}); });
    show("zero levels 3, 4 (paper Fig. 11c)", [](Model& m) { SW::zero_detail_levels(m, {3, 4}); }, J, "zeroed.off");
    show("zero levels 2, 3, 4: too far, the shape goes", [](Model& m) { SW::zero_detail_levels(m, {2, 3, 4}); });
    // (b) Beyond the paper: threshold the details' component along the normal with
    // the universal threshold sigma*sqrt(2 ln n) (sigma: robust, per level), on the
    // levels chosen automatically.
    show("threshold auto, hard", [](Model& m) { SW::denoise(m, SWP::threshold(SW::Universal_threshold())); }, J,
         "thresholded.off");
    show("threshold auto, soft", [](Model& m) {
      SW::denoise(m, SWP::threshold(SW::Universal_threshold()).soft_threshold(true));
    });
    //! [fragment]
    Model m = noisy; // what the automatic threshold did, level by level
    const SW::Denoise_report report = SW::denoise(m, SWP::threshold(SW::Universal_threshold()));
    for (const auto& l : report.front().levels)
      std::printf("    detail level %d: sigma %.2e, threshold %.2e, %zu of %zu normal components zeroed\n", l.level,
                  l.sigma, l.threshold, l.zeroed, l.coefficients);
    show("unfiltered, seen at level 4 (Fig. 10d)", [](Model&) {}, 4);
    show("threshold auto, hard, seen at level 4",
         [](Model& mm) { SW::denoise(mm, SWP::threshold(SW::Universal_threshold())); }, 4);
    return 0;
  } catch (const std::exception& e) { // Memory_limit_exceeded, File_error
    std::fprintf(stderr, "06_denoise: %s\n", e.what());
    return 1;
  }
}
