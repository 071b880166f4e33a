// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example: the global shape label of a point cloud (paper §6.3, Fig. 14).
//
//   label_shape
//
// Samples an amphora-like solid of revolution standing on +z (a short foot, a
// body narrowing over most of its height, a neck), labels it and prints the
// slices' 2-D tags and the runs at each description level. The label reads the
// profile along the axis oriented to +z: bottom to top here. Rules: doc/labelling.md.
#include <CGAL/Spherical_wavelet/label_shape.h>

#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <random>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;

// Radius of the amphora at height z in [0, 1]: foot up to z = 0.15, body down to
// the neck at z = 0.85, then a straight neck.
double radius(double z) {
  const auto smooth = [](double a, double b, double s) { return a + (b - a) * s * s * (3 - 2 * s); };
  if (z < 0.15) return smooth(0.12, 0.4, z / 0.15);
  if (z < 0.85) return smooth(0.4, 0.11, (z - 0.15) / 0.7);
  return 0.11;
}

int main() {
  try {
    // Surface points, uniform in height and angle (denser where the amphora is thin:
    // the labelling only needs each slice to have enough points), 0.5 % noise.
    std::mt19937 g(1);
    std::uniform_real_distribution<double> U(0, 1);
    std::normal_distribution<double> noise(0, 0.005);
    std::vector<K::Point_3> points;
    for (int i = 0; i < 8000; ++i) {
      const double z = U(g), a = 2 * CGAL_PI * U(g), r = radius(z);
      points.emplace_back(r * std::cos(a) + noise(g), r * std::sin(a) + noise(g), z + noise(g));
    }

    const SW::Shape_label label = SW::label_shape(points, SWP::number_of_slices(40));

    std::printf("%zu points, %zu slices along the axis (%.3f, %.3f, %.3f)\n", label.number_of_points,
                label.slices.size(), label.axis[0], label.axis[1], label.axis[2]);
    std::printf("slice tags (c circle, e ellipse, p polygon, i irregular, s sparse) and radii:\n ");
    for (const SW::Slice_label& s : label.slices) std::printf(" %c%.2f", SW::to_string(s.shape)[0], s.radius);
    std::printf("\n");
    for (std::size_t l = 0; l < label.levels.size(); ++l) {
      std::printf("description %zu:", l);
      for (const SW::Shape_run& r : label.levels[l])
        std::printf("  [%zu..%zu %s]", r.first_slice, r.last_slice, SW::to_string(r.trend));
      std::printf("\n");
    }
    std::printf("global label: %s circumference over %.0f%% of the axis, cross-sections %s\n",
                SW::to_string(label.label), 100 * label.coverage, SW::to_string(label.shape));
    // Seen from the top (axis oriented to -z), the same amphora widens.
    const SW::Shape_label flipped =
        SW::label_shape(points, SWP::number_of_slices(40).reference_direction(K::Vector_3(0, 0, -1)));
    std::printf("read from the top: %s\n", SW::to_string(flipped.label));
    return label.label == SW::Trend::decreasing && flipped.label == SW::Trend::increasing ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "label_shape: %s\n", e.what());
    return 1;
  }
}
