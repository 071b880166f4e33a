// SPDX-License-Identifier: GPL-3.0-or-later
// Uses the installed package: builds level 3, analyses and synthesises a function.
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <cmath>
#include <cstdio>

int main() {
  namespace SW = CGAL::Spherical_wavelet;
  SW::Icosahedral_hierarchy h(3);
  SW::Transform_weights w(h, SW::Spherical_area());
  std::vector<double> f(SW::number_of_facets(3));
  for (std::size_t k = 0; k < f.size(); ++k) f[k] = h.facet_direction(3, k)[2];
  auto m = SW::analyze(f, w);
  auto g = SW::synthesize(m, w);
  double e = 0;
  for (std::size_t k = 0; k < f.size(); ++k) e = std::max(e, std::abs(f[k] - g[k]));
  std::printf("consumer: %zu facets, max reconstruction error %.3g\n", f.size(), e);
  return e < 1e-12 ? 0 : 1;
}
