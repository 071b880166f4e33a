// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example: acquisition-noise filtering in the wavelet domain (paper
// §6.1, Figs 10–11; denoise.h, doc/denoising.md).
//
//   denoise_model            (no arguments; about two seconds)
//
// A vase with known truth is sampled, noise is added, the dome is fitted and
// the model built. Each filter below works on a copy of the model and is judged
// by the distance from the level-J closed surface to the true vase.
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/denoise.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>

#include <CGAL/Simple_cartesian.h>

#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace SY = CGAL::Spherical_wavelet::synthetic;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;
using Model = SW::Multiresolution_model<K>;

constexpr int J = 5; // the model's finest level: 20480 nodes

int main() {
  try {
    const auto vase = SY::Surface_of_revolution<K>::vase();
    auto cloud = vase.sample(50000, 1);
    SY::add_gaussian_noise(cloud, 0.005, 2); // σ = 0.5 % of the bounding-box diagonal
    const auto dome = SW::fit_geodesic_dome(cloud.points, SWP::level(J));
    const Model noisy = SW::make_multiresolution_model(dome, "spherical");

    const SW::Icosahedral_hierarchy h(J);
    // Mean distance from the vertices of level j's closed surface to the true vase, relative to its size.
    auto error = [&](const Model& m, int j) {
      const auto vertices = SW::surface_vertices_from_facet_values(h, j, m.level_points(j));
      double s = 0;
      for (const auto& v : vertices) s += vase.distance(K::Point_3(v[0], v[1], v[2]));
      return s / double(vertices.size()) / vase.bounding_radius();
    };
    const double raw = error(noisy, J);
    auto show = [&](const std::string& what, const std::function<void(Model&)>& filter, int j = J) {
      Model m = noisy; // filters work in place: keep the original
      filter(m);
      const double e = error(m, j), base = j == J ? raw : error(noisy, j);
      std::printf("  %-46s level %d  %.2e  %+5.0f %%\n", what.c_str(), j, e, 100 * (e / base - 1));
    };

    std::printf("vase, 50000 points, noise 0.5 %% of the diagonal, level %d model\n", J);
    std::printf("mean distance of the surface to the truth (of the vase's radius), change vs unfiltered\n"
                "at the same level:\n");
    show("unfiltered", [](Model&) {});

    // (a) The paper: zero the details of chosen levels. Level j's details are
    // what level j+1 adds, so zeroing level J−1 makes every node of level J
    // equal to its parent ("filtered at level 4" of this level-5 model).
    show("zero level 4 (paper Fig. 10c)", [](Model& m) { SW::zero_detail_levels(m, {4}); });
    show("zero levels 3, 4 (paper Fig. 11c)", [](Model& m) { SW::zero_detail_levels(m, {3, 4}); });
    show("zero levels 2, 3, 4: too far, the shape goes", [](Model& m) { SW::zero_detail_levels(m, {2, 3, 4}); });

    // (b) Beyond the paper: threshold the details. The geometry's details are
    // 3-vectors whose tangential part only says where each child sits on the
    // surface; the noise is in the part along the normal, and that is what is
    // thresholded. The universal threshold σ·√(2 ln n) uses a robust (MAD)
    // estimate σ per level; the levels are chosen automatically.
    show("threshold auto, hard", [](Model& m) { SW::denoise(m, SWP::threshold(SW::Universal_threshold())); });
    show("threshold auto, soft", [](Model& m) {
      SW::denoise(m, SWP::threshold(SW::Universal_threshold()).soft_threshold(true));
    });
    show("threshold auto, soft, on the vector norm", [](Model& m) {
      SW::denoise(m, SWP::threshold(SW::Universal_threshold()).soft_threshold(true).geometry_details(
                         SW::Geometry_details::Vector));
    });

    // What the automatic threshold did, level by level.
    Model m = noisy;
    const SW::Denoise_report report = SW::denoise(m, SWP::threshold(SW::Universal_threshold()));
    for (const auto& l : report.front().levels)
      std::printf("    level %d: sigma %.2e, threshold %.2e, %zu of %zu normal components zeroed\n", l.level, l.sigma,
                  l.threshold, l.zeroed, l.coefficients);

    // Stop at a coarser level (Figs 10d, 11b/d): synthesise level 4 only.
    show("unfiltered", [](Model&) {}, 4);
    show("threshold auto, hard", [](Model& mm) { SW::denoise(mm, SWP::threshold(SW::Universal_threshold())); }, 4);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "denoise_model: %s\n", e.what());
    return 1;
  }
}
