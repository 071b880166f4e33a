// SPDX-License-Identifier: GPL-3.0-or-later
// Teaching example 2: analysis and synthesis of a function on the sphere with
// the bio-Haar transform (paper eqs 12, 14, 15, 16) and spherical-area weights.
//
//   02_transform [J]      (J in 2..9, default 6: 81920 facets)
//
// f is sampled once per facet of level J, at the facet's direction. Analysis
// gives 20 coarse values and 3 details per parent; synthesis to level j < J gives
// λ_j, the area-weighted mean of f over each facet of level j.
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/weighting.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;

// A smooth test function: a mix of real spherical harmonics of degree 2 and 3,
// (3z² − 1)/2 and x·y·z, so it varies at every scale the coarse levels see.
double f(const std::array<double, 3>& d) { return 0.5 * (3 * d[2] * d[2] - 1) + 4 * d[0] * d[1] * d[2]; }

// f sampled at the directions of the facets of level j.
std::vector<double> sample(const SW::Icosahedral_hierarchy& h, int j) {
  std::vector<double> v(SW::number_of_facets(j));
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = f(h.facet_direction(j, k));
  return v;
}

int main(int argc, char** argv) {
  char* end = nullptr;
  const long arg = argc == 2 ? std::strtol(argv[1], &end, 10) : 6;
  if (argc > 2 || (argc == 2 && (end == argv[1] || *end || arg < 2 || arg > 9)))
    return std::fprintf(stderr, "usage: 02_transform [J], J an integer in 2..9 (it synthesizes level 2)\n"), 2;
  const int J = int(arg);
  try {
    //! [fragment]
    const SW::Icosahedral_hierarchy h(J);
    // Weights depend only on the hierarchy: compute them once, reuse for any data.
    const SW::Transform_weights w = SW::make_transform_weights(h, SW::Spherical_area());

    const std::vector<double> fJ = sample(h, J);                           // one value per facet of level J
    const SW::Multiresolution_coefficients<double> m = SW::analyze(fJ, w); // J -> 0: λ_0 and every γ_j
    const std::vector<double> l2 = SW::synthesize(m, 2, w);                // 0 -> 2: λ_2, 320 values
    std::printf("J = %d, %zu values -> %zu coefficients (critically sampled), weighting '%s'; lambda_2: %zu values\n",
                J, fJ.size(), m.size(), w.name().c_str(), l2.size());
    // Coefficient access: γ_j(k, l), detail l = 1..3 of parent k of level j (eq. 15).
    std::printf("details of facet 0 of level 0: %.6f %.6f %.6f\n\n", m.detail(0, 0, 1), m.detail(0, 0, 2),
                m.detail(0, 0, 3));
    //! [fragment]

    // Per level j: the RMS of the details γ_j (what level j+1 adds to level j; for a
    // smooth f it halves a level, like the gradient times the facet size), and how far
    // λ_j (a local area-weighted mean) is from f sampled at level j's facet directions:
    // the smoothing of the coarse level, not a transform error, it shrinks about 4x a
    // level (second order in the facet size) and is 0 to rounding at j = J.
    std::printf("%5s %10s %14s %20s\n", "level", "facets", "RMS details", "max|lambda_j - f_j|");
    for (int j = 0; j <= J; ++j) {
      double rms = 0;
      if (j < J) {
        for (const double* d = m.details_begin(j); d != m.details_end(j); ++d) rms += *d * *d;
        rms = std::sqrt(rms / double(m.details_end(j) - m.details_begin(j)));
      }
      const std::vector<double> lj = SW::synthesize(m, j, w); // partial reconstruction
      const std::vector<double> fj = sample(h, j);
      double err = 0;
      for (std::size_t k = 0; k < lj.size(); ++k) err = std::max(err, std::abs(lj[k] - fj[k]));
      if (j < J) std::printf("%5d %10zu %14.3e %20.3e\n", j, lj.size(), rms, err);
      else std::printf("%5d %10zu %14s %20.3e  <- perfect reconstruction\n", j, lj.size(), "-", err);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "02_transform: %s\n", e.what());
    return 1;
  }
}
