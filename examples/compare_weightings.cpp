// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 3: the four weightings on the same data.   compare_weightings [J ≥ 1, default 6]
// - build ms: time to compute the child weights of levels 1..J;
// - drift: max over j of |I_j − I_J| / |I_J|, I_j = Σ_k α_j,k λ_j,k, with exact spherical
//   areas α as the reference measure (I_j approximates the integral of f on the sphere);
// - drop err: zero the finest details (level J−1), synthesise level J, α-weighted relative
//   L2 error to the original samples; (+x) is its relative excess over the exact policy's.
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/weighting.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <random>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
using Coefficients = SW::Multiresolution_coefficients<double>;

int main(int argc, char** argv) try {
  const int J = argc > 1 ? std::atoi(argv[1]) : 6;
  if (J < 1) return std::fprintf(stderr, "compare_weightings: J must be >= 1 (details to drop)\n"), 1;
  SW::Icosahedral_hierarchy h(J);
  std::vector<std::vector<double>> alpha(J + 1); // the reference measure, every level
  for (int j = 0; j <= J; ++j) alpha[j] = SW::Exact_spherical_area().facet_areas(h, j);

  // Smooth data: exp(2 d·u), u a generic direction. (A polynomial of degree < 6 would be
  // a bad test: averaged over the icosahedron's symmetries it is a constant, so uniform
  // weights would show zero drift by symmetry alone.) Rough data: the same plus noise.
  std::vector<double> smooth(SW::number_of_facets(J)), rough(smooth.size());
  std::mt19937 rng(1); // fixed seed: the same table every run
  std::uniform_real_distribution<double> noise(-0.5, 0.5);
  for (std::size_t k = 0; k < smooth.size(); ++k) {
    const auto d = h.facet_direction(J, k);
    smooth[k] = std::exp(2 * (0.36 * d[0] + 0.48 * d[1] + 0.8 * d[2]));
    rough[k] = smooth[k] + noise(rng);
  }
  auto integral = [&](const Coefficients& m, const SW::Transform_weights& w, int j) {
    const std::vector<double> l = SW::synthesize(m, j, w); // λ_j
    double s = 0;
    for (std::size_t k = 0; k < l.size(); ++k) s += alpha[j][k] * l[k];
    return s;
  };
  auto drift = [&](const Coefficients& m, const SW::Transform_weights& w) {
    const double IJ = integral(m, w, J);
    double worst = 0;
    for (int j = 0; j < J; ++j) worst = std::max(worst, std::abs(integral(m, w, j) - IJ) / std::abs(IJ));
    return worst;
  };
  auto drop_error = [&](Coefficients m, const SW::Transform_weights& w, const std::vector<double>& f) {
    m.zero_details(J - 1); // every child of level J now gets its parent's λ_J−1
    const std::vector<double> g = SW::synthesize(m, w);
    double e = 0, n = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
      e += alpha[J][k] * (g[k] - f[k]) * (g[k] - f[k]), n += alpha[J][k] * f[k] * f[k];
    return std::sqrt(e / n);
  };

  struct Row { const char* name; double ms, drift_s, drop_s, drift_r, drop_r; };
  std::vector<Row> rows;
  for (const char* name : {"uniform", "planar", "spherical", "exact"}) {
    const auto t0 = std::chrono::steady_clock::now();
    const SW::Transform_weights w = SW::make_transform_weights(h, name); // the weighting, by name
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const Coefficients s = SW::analyze(smooth, w), r = SW::analyze(rough, w);
    rows.push_back({name, ms, drift(s, w), drop_error(s, w, smooth), drift(r, w), drop_error(r, w, rough)});
  }
  const Row& ex = rows.back();
  std::printf("J = %d, %zu facets\n%-9s %8s | %-12s %-9s %-8s | %-12s %-9s %s\n", J, smooth.size(), "weighting",
              "build ms", "smooth drift", "drop err", "(+x)", "rough drift", "drop err", "(+x)");
  for (const Row& r : rows)
    std::printf("%-9s %8.2f | %-12.2e %-9.3e %-+8.1e | %-12.2e %-9.3e %+.1e\n", r.name, r.ms, r.drift_s, r.drop_s,
                r.drop_s / ex.drop_s - 1, r.drift_r, r.drop_r, r.drop_r / ex.drop_r - 1);
  // Reading the table:
  // - spherical and exact weights keep the integral to rounding: λ_j is the true area mean.
  // - Uniform drifts little on smooth data: per parent the drift is about
  //   (α_corner − α_center)·(λ_center − mean of the corners); the linear part of a smooth f
  //   cancels in the second factor (the center child's centroid is the corners' mean), and
  //   the children's areas grow more equal as facets flatten. Noise does not cancel.
  // - Dropping details replaces 4 children by their weighted mean; the α-weighted mean is
  //   the best constant in the α-weighted L2 norm, and other weights lose only quadratically
  //   in their distance to it: the excess (+x) is tiny.
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "compare_weightings: %s\n", e.what());
  return 1;
}
