// SPDX-License-Identifier: GPL-3.0-or-later
// Prints the figures quoted in doc/core.md that test_core does not print:
// memory per level and planar children-sum vs parent. With an argument J, also
// builds the hierarchy to level J and prints the process's peak memory.
//   g++ -std=c++17 -O2 -Iinclude doc/core_figures.cpp -o /tmp/core_figures -lmpfr -lgmp
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/weighting.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace SW = CGAL::Spherical_wavelet;

int main(int argc, char** argv) {
  const double MiB = 1 << 20;
  if (argc > 1) { // first, so that the peak is the hierarchy's alone
    const int J = std::atoi(argv[1]);
    SW::Icosahedral_hierarchy big(J);
    std::ifstream s("/proc/self/status");
    for (std::string line; std::getline(s, line);)
      if (line.rfind("VmHWM:", 0) == 0) // "VmHWM:  981240 kB"
        std::printf("Icosahedral_hierarchy(%d): peak RSS %.1f MiB, memory_needed %.1f MiB\n", J,
                    std::atof(line.c_str() + 6) / 1024, double(big.memory_needed(J)) / MiB);
  }
  // weights: Transform_weights stores 4 doubles per parent of levels 0..J-1, i.e. F_j
  // doubles for each level j = 1..J; coefficients: F_J values.
  std::printf("%5s %13s %16s %13s %13s\n", "level", "facets", "hierarchy MiB", "weights MiB", "coef MiB/dbl");
  double w = 0;
  for (int j = 0; j <= SW::maximum_supported_level; ++j) {
    if (j > 0) w += 8.0 * double(SW::number_of_facets(j));
    std::printf("%5d %13zu %16.1f %13.1f %13.1f\n", j, SW::number_of_facets(j),
                double(SW::Icosahedral_hierarchy::memory_needed(j)) / MiB, w / MiB,
                8.0 * double(SW::number_of_facets(j)) / MiB);
  }
  SW::Icosahedral_hierarchy h(8);
  double total = 0;
  for (double a : SW::Planar_area().facet_areas(h, 0)) total += a;
  std::printf("planar: level-0 total / 4 pi = %.4f\n", total / (4 * M_PI));
  for (int j = 0; j < 8; ++j) {
    auto p = SW::Planar_area().facet_areas(h, j), c = SW::Planar_area().facet_areas(h, j + 1);
    double worst = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
      worst = std::max(worst, std::abs(c[4 * k] + c[4 * k + 1] + c[4 * k + 2] + c[4 * k + 3] - p[k]) / p[k]);
    std::printf("planar: children-sum vs parent, level %d -> %d: max relative %.2e\n", j, j + 1, worst);
  }
}
