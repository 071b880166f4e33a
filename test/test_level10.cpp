// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 2: the hierarchy and the transform work to level 10 (20,971,520 facets)
// in doubles on this kind of machine (24 GiB). Kept apart from test_core so that
// this one heavier case (~1.5 GiB, tens of seconds) runs in parallel with the rest.
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace SW = CGAL::Spherical_wavelet;

TEST(Level10, BuildsAnalysesAndSynthesises) {
  const int J = 10;
  SW::Icosahedral_hierarchy h(J);
  ASSERT_EQ(h.facets(J).size(), 20971520u);
  ASSERT_EQ(h.vertices().size(), 10485762u);
  // spot checks of the structure at the deepest level
  for (std::size_t k = 0; k < h.facets(J).size(); k += 99991)
    for (int e = 0; e < 3; ++e) ASSERT_GE(h.edge_towards(J, h.neighbors(J, k)[e], k), 0);
  SW::Transform_weights w(h, SW::Spherical_area());
  std::vector<double> f(SW::number_of_facets(J));
  for (std::size_t k = 0; k < f.size(); ++k) {
    const auto d = h.facet_direction(J, k);
    f[k] = d[0] * d[1] + std::cos(7 * d[2]);
  }
  auto m = SW::analyze(f, w);
  auto g = SW::synthesize(m, w);
  double err = 0;
  for (std::size_t k = 0; k < f.size(); ++k) err = std::max(err, std::abs(f[k] - g[k]));
  EXPECT_LT(err, 1e-12);
}
