// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 3: which weighting? The five weightings on one shape.   compare_weightings [J in 1..8, default 5]
// The dome of a known ellipsoid (node k: the ellipsoid's point on the ray from an
// off-center point o along facet direction k; no fit needed) is analysed with each weighting: uniform (eq. 13), planar, spherical, exact,
// and the data's own facet areas (the level-J surface's triangles, through Face_area_map).
// Printed for every level j, in % of the ellipsoid's diagonal:
// - the mean distance from the vertices of the level-j surface to the ellipsoid;
// - the drift of the exact-area mean of λ_j from level J's (what "keeping the integral" means
//   for a shape: the area-weighted mean of the nodes).
// This is the entry point of the weighting study (benchmark/weighting_study.cpp,
// doc/weighting_study.md), which adds fitted real shapes and more metrics.
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/Spherical_wavelet/weighting.h>

#include <CGAL/Simple_cartesian.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;

int main(int argc, char** argv) try {
  const int J = argc > 1 ? std::atoi(argv[1]) : 5;
  if (J < 1 || J > 8) return std::fprintf(stderr, "compare_weightings: J must be in 1..8\n"), 1;
  const SW::Icosahedral_hierarchy h(J);
  const double a = 1.0, b = 0.7, c = 0.5, diag = 2 * std::sqrt(a * a + b * b + c * c);
  const SW::synthetic::Ellipsoid<K> truth(a, b, c);
  // Rays from o, not from the center: a dome symmetric through the origin would keep its
  // mean there at every level whatever the weights, and the drift would show nothing.
  const double o[3] = {0.3, 0.2, 0.1}, e[3] = {a, b, c};
  std::vector<Point> nodes(SW::number_of_facets(J));
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const auto d = h.facet_direction(J, k);
    double A = 0, B = 0, C = -1; // |(o + t d) / e|² = 1, t > 0
    for (int i = 0; i < 3; ++i)
      A += d[i] * d[i] / (e[i] * e[i]), B += o[i] * d[i] / (e[i] * e[i]), C += o[i] * o[i] / (e[i] * e[i]);
    const double t = (-B + std::sqrt(B * B - A * C)) / A;
    nodes[k] = Point(o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]);
  }

  // the data's own measure: the areas of the level-J surface's triangles
  const auto v = SW::surface_vertices_from_facet_values(h, J, nodes);
  std::vector<double> areas;
  for (const auto& f : h.facets(J)) {
    const Point p(v[f[0]][0], v[f[0]][1], v[f[0]][2]), q(v[f[1]][0], v[f[1]][1], v[f[1]][2]),
        r(v[f[2]][0], v[f[2]][1], v[f[2]][2]);
    areas.push_back(std::sqrt(K::Triangle_3(p, q, r).squared_area()));
  }
  const auto area_map = boost::make_iterator_property_map(areas.begin(), boost::typed_identity_property_map<std::size_t>());
  const char* names[] = {"uniform", "planar", "spherical", "exact", "data"};
  const SW::Transform_weights weights[] = {
      SW::make_transform_weights(h, SW::Uniform()), SW::make_transform_weights(h, SW::Planar_area()),
      SW::make_transform_weights(h, SW::Spherical_area()), SW::make_transform_weights(h, SW::Exact_spherical_area()),
      SW::make_transform_weights(h, SW::make_face_area_map(area_map, J))};

  std::vector<std::vector<double>> exact_areas; // the reference measure of the drift
  for (int j = 0; j <= J; ++j) exact_areas.push_back(SW::Exact_spherical_area().facet_areas(h, j));
  auto exact_mean = [&](const std::vector<Point>& lambda, int j) {
    double m[3] = {0, 0, 0}, s = 0;
    for (std::size_t k = 0; k < lambda.size(); ++k) {
      const double w = exact_areas[std::size_t(j)][k];
      m[0] += w * lambda[k].x(), m[1] += w * lambda[k].y(), m[2] += w * lambda[k].z(), s += w;
    }
    return Point(m[0] / s, m[1] / s, m[2] / s);
  };

  std::printf("ellipsoid %g x %g x %g seen from (%g, %g, %g), J = %d; per level: mean distance surface -> ellipsoid | drift (%% of diagonal)\n",
              a, b, c, o[0], o[1], o[2], J);
  std::printf("level");
  for (const char* n : names) std::printf(" | %-20s", n);
  std::printf("\n");
  std::vector<SW::Multiresolution_coefficients<Point>> coefficients;
  for (const auto& w : weights) coefficients.push_back(SW::analyze(nodes, w));
  for (int j = 0; j <= J; ++j) {
    std::printf("%5d", j);
    for (std::size_t i = 0; i < 5; ++i) {
      const std::vector<Point> lambda = SW::synthesize(coefficients[i], j, weights[i]);
      double distance = 0;
      const auto sv = SW::surface_vertices_from_facet_values(h, j, lambda);
      for (const auto& p : sv) distance += truth.distance(Point(p[0], p[1], p[2]));
      const double drift = std::sqrt(CGAL::squared_distance(exact_mean(lambda, j), exact_mean(nodes, J)));
      std::printf(" | %8.4f  %9.2e ", 100 * distance / double(sv.size()) / diag, 100 * drift / diag);
    }
    std::printf("\n");
  }
  // Reading the table:
  // - at level J every weighting gives the same surface (perfect reconstruction);
  // - on the coarse levels the surfaces differ by a fraction of a percent of their own
  //   error: the weighting is a small correction to a plain mean of 4 children;
  // - spherical and exact keep the exact-area mean to rounding, uniform and planar
  //   drift from it a little, the data's areas keep their own mean (of the surface) instead.
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "compare_weightings: %s\n", e.what());
  return 1;
}
