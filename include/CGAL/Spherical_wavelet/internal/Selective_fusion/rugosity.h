// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// The computations behind the rugosity measures (Policies/Selective_fusion/):
// one level's details against the parent's plane, and the level-J patch inside
// each parent against the plane of its corners.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_RUGOSITY_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_SELECTIVE_FUSION_RUGOSITY_H

#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/internal/Selective_fusion/Active_state.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {
namespace fusion {

/// What a one-level measure divides the parent's details by, and which part of them it keeps.
struct Detail_measure {
  bool normal_part = true;   ///< |n·γ_l| (false: |γ_l|)
  bool over_object = false;  ///< divide by the object's size D (false: by the parent's size s)
};

/// ρ_j,k of every parent k of level j from λ_j and λ_j+1 (selective_fusion.h's file
/// comment); the caller has checked the sizes.
template <class PointRange>
std::vector<double> detail_rugosity(const Icosahedral_hierarchy& h, int level, const PointRange& parents,
                                    const PointRange& children, Detail_measure measure, double diagonal) {
  std::vector<double> r(number_of_facets(level));
  for (std::size_t k = 0; k < r.size(); ++k) {
    const V3 p = xyz(parents[k]);
    const auto& N = h.neighbors(level, k);
    const V3 q0 = xyz(parents[N[0]]), q1 = xyz(parents[N[1]]), q2 = xyz(parents[N[2]]);
    const double s = (norm(sub(p, q0)) + norm(sub(p, q1)) + norm(sub(p, q2))) / 3.0;
    V3 g[4];
    for (int l = 0; l < 4; ++l) g[l] = sub(xyz(children[4 * k + std::size_t(l)]), p); // γ_l, eq. 14
    double num = 0;
    if (!measure.normal_part) {
      for (int l = 0; l < 4; ++l) num += norm(g[l]);
    } else {
      V3 n = cross(sub(q1, q0), sub(q2, q0));
      double nn = norm(n);
      if (!(nn > 1e-12 * s * s)) { // neighbors (nearly) collinear: use the corner children's plane
        n = cross(sub(g[2], g[1]), sub(g[3], g[1]));
        nn = norm(n);
      }
      if (nn > 0)
        for (int l = 0; l < 4; ++l) num += std::abs(dot(n, g[l])) / nn;
      else
        for (int l = 0; l < 4; ++l) num += norm(g[l]);
    }
    const double size = measure.over_object ? diagonal : s;
    r[k] = size > 0 ? num / (4.0 * size) : (num > 0 ? std::numeric_limits<double>::infinity() : 0.0);
  }
  return r;
}

/// The object's size D: the model's bounding-box diagonal, or that of λ_J
/// (`finest`, already synthesized by the caller) for a model made from nodes alone
/// (1 when all nodes coincide: every rugosity is 0 then).
template <class K>
double object_size(const Multiresolution_model<K>& model, const std::vector<typename K::Point_3>& finest) {
  double D = model.bbox_diagonal();
  if (D > 0) return D;
  std::array<double, 6> b{{1e300, 1e300, 1e300, -1e300, -1e300, -1e300}};
  for (const auto& p : finest)
    for (int i = 0; i < 3; ++i) {
      b[i] = std::min(b[i], CGAL::to_double(p[i]));
      b[3 + i] = std::max(b[3 + i], CGAL::to_double(p[i]));
    }
  D = internal::box_diagonal(b);
  return D > 0 ? D : 1.0;
}

/// One-level measure of every parent level c..J−1 (`result[j]`, empty below c).
template <class K>
std::vector<std::vector<double>> detail_rugosity_levels(const Multiresolution_model<K>& model,
                                                        const Icosahedral_hierarchy& h, int c, Detail_measure m) {
  const int J = model.finest_level();
  std::vector<std::vector<double>> r(std::size_t(std::max(J, 0)));
  auto fine = model.level_points(J);
  const double D = object_size(model, fine);
  for (int j = J - 1; j >= c; --j) {
    auto coarse = model.level_points(j);
    r[j] = detail_rugosity(h, j, coarse, fine, m, D);
    fine.swap(coarse);
  }
  return r;
}

/// The level-J patch inside each parent of levels c..J−1 against the plane of the
/// parent's corners: its largest corner distance over D (`by_area` false), or the
/// increase of its area-integrated distance over its 4 children's, over D³.
template <class K>
std::vector<std::vector<double>> patch_rugosity_levels(const Multiresolution_model<K>& model,
                                                       const Icosahedral_hierarchy& h, int c, bool by_area) {
  const int J = model.finest_level();
  std::vector<std::vector<double>> r(std::size_t(std::max(J, 0)));
  const auto finest = model.level_points(J);
  const double D = object_size(model, finest);
  // The level-J surface inside parent (j, k) is the range of level-J facets
  // [k·4^(J−j), (k+1)·4^(J−j)); both measures compare it with the plane through the
  // parent's corners (at their level-J positions, where the adaptive surface puts
  // them before the offset): replacing that patch by one triangle.
  const auto P = surface_vertices_from_facet_values(h, J, finest);
  const auto& FJ = h.facets(J);
  std::vector<double> area; // of the level-J triangles (area_error)
  if (by_area) {
    area.resize(FJ.size());
    for (std::size_t t = 0; t < FJ.size(); ++t)
      area[t] = 0.5 * norm(cross(sub(P[FJ[t][1]], P[FJ[t][0]]), sub(P[FJ[t][2]], P[FJ[t][0]])));
  }
  // area_error: E(j, k) = Σ over those triangles t of area(t) × the mean distance
  // of t's corners to the plane, the L1 error of the patch once fused. Fusing (j, k)
  // replaces its 4 active children, so its cost is E(j, k) − Σ_l E(j+1, 4k+l), with
  // E = 0 at level J. deviation: the largest corner distance.
  std::vector<double> below; // E of level j + 1 (empty: level J)
  for (int j = J - 1; j >= c; --j) {
    const std::size_t m = std::size_t(1) << (2 * (J - j));
    std::vector<double> E(by_area ? number_of_facets(j) : 0);
    r[j].assign(number_of_facets(j), 0.0);
    for (std::size_t k = 0; k < r[j].size(); ++k) {
      const auto& F = h.facet(j, k);
      const Corner_plane plane(P[F[0]], P[F[1]], P[F[2]]);
      double e = 0;
      for (std::size_t t = k * m; t < (k + 1) * m; ++t) {
        if (by_area) {
          double d = 0;
          for (int i = 0; i < 3; ++i) d += plane.distance(P[FJ[t][i]]);
          e += area[t] * d / 3;
        } else {
          for (int i = 0; i < 3; ++i) e = std::max(e, plane.distance(P[FJ[t][i]]));
        }
      }
      if (!by_area) {
        r[j][k] = e / D;
        continue;
      }
      E[k] = e;
      const double children = below.empty() ? 0.0 : below[4 * k] + below[4 * k + 1] + below[4 * k + 2] + below[4 * k + 3];
      r[j][k] = std::max(0.0, e - children) / (D * D * D);
    }
    below.swap(E);
  }
  return r;
}

} // namespace fusion
} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
