// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the core: Icosahedral_hierarchy.h, hierarchy_meshes.h, weighting.h,
// Multiresolution_coefficients.h, bio_haar_transform.h.
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/weighting.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <list>
#include <map>
#include <random>
#include <set>

namespace SW = CGAL::Spherical_wavelet;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using SW::number_of_facets;
using SW::number_of_vertices;

namespace {
const double kPi = 3.14159265358979323846;

const SW::Icosahedral_hierarchy& hier6() {
  static SW::Icosahedral_hierarchy h(6);
  return h;
}

double norm(const SW::Icosahedral_hierarchy::Vertex& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

double mpfr_area(const SW::Icosahedral_hierarchy& h, int level, std::size_t k, int prec) {
  SW::internal::Mpfr_spherical_area eval(prec);
  mpfr_t r;
  mpfr_init2(r, prec);
  eval.area(h.facet(0, k >> (2 * level)), level, k, r);
  double d = mpfr_get_d(r, MPFR_RNDN);
  mpfr_clear(r);
  return d;
}
} // namespace

// ---------------------------------------------------------------- hierarchy

TEST(Hierarchy, CountsAndEuler) {
  const auto& h = hier6();
  for (int j = 0; j <= 6; ++j) {
    EXPECT_EQ(h.facets(j).size(), 20u << (2 * j));
    EXPECT_EQ(number_of_vertices(j), (10u << (2 * j)) + 2);
    // χ = V − E + F = 2 for a sphere
    EXPECT_EQ(long(number_of_vertices(j)) - long(SW::number_of_edges(j)) + long(number_of_facets(j)), 2);
    // every vertex index of level j is below V_j: vertices of level j are a prefix
    std::uint32_t mx = 0;
    for (auto& f : h.facets(j)) mx = std::max({mx, f[0], f[1], f[2]});
    EXPECT_EQ(mx + 1, number_of_vertices(j));
  }
  EXPECT_EQ(h.vertices().size(), number_of_vertices(6));
}

TEST(Hierarchy, VerticesOnUnitSphereAndMidpointsCreatedOnce) {
  const auto& h = hier6();
  for (auto& v : h.vertices()) EXPECT_NEAR(norm(v), 1.0, 1e-15);
  // no duplicate vertex positions: each edge midpoint created once
  std::set<std::array<long long, 3>> seen;
  for (auto& v : h.vertices())
    seen.insert({std::llround(v[0] * 1e9), std::llround(v[1] * 1e9), std::llround(v[2] * 1e9)});
  EXPECT_EQ(seen.size(), h.vertices().size());
}

TEST(Hierarchy, OutwardOrientationAndChildrenRule) {
  const auto& h = hier6();
  const auto& V = h.vertices();
  for (int j = 0; j <= 6; ++j)
    for (auto& f : h.facets(j)) {
      const auto &a = V[f[0]], &b = V[f[1]], &c = V[f[2]];
      const auto n = SW::internal::cross(SW::internal::sub(b, a), SW::internal::sub(c, a));
      EXPECT_GT(SW::internal::dot(n, a), 0.0);
    }
  for (int j = 0; j < 6; ++j)
    for (std::size_t k = 0; k < h.facets(j).size(); ++k) {
      const auto& p = h.facet(j, k);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(h.facet(j + 1, 4 * k + 1 + i)[0], p[i]); // corner child at v_i
      const auto& c0 = h.facet(j + 1, 4 * k);
      // center child's vertices are the midpoints, shared with the corner children
      EXPECT_EQ(h.facet(j + 1, 4 * k + 1)[1], c0[0]);
      EXPECT_EQ(h.facet(j + 1, 4 * k + 2)[1], c0[1]);
      EXPECT_EQ(h.facet(j + 1, 4 * k + 3)[1], c0[2]);
      EXPECT_EQ(SW::Icosahedral_hierarchy::parent(4 * k + 3), k);
    }
}

TEST(Hierarchy, NeighborsShareTheirEdgeReversed) {
  const auto& h = hier6();
  for (int j = 0; j <= 6; ++j)
    for (std::size_t k = 0; k < h.facets(j).size(); ++k)
      for (int e = 0; e < 3; ++e) {
        const std::size_t g = h.neighbors(j, k)[e];
        ASSERT_NE(g, k);
        const int e2 = h.edge_towards(j, g, k);
        ASSERT_GE(e2, 0) << "neighbor relation not symmetric at level " << j;
        EXPECT_EQ(h.facet(j, k)[e], h.facet(j, g)[(e2 + 1) % 3]);
        EXPECT_EQ(h.facet(j, k)[(e + 1) % 3], h.facet(j, g)[e2]);
      }
}

TEST(Hierarchy, VertexFacetsCounterClockwise) {
  const auto& h = hier6();
  for (int j : {0, 1, 4}) {
    const auto vf = h.vertex_facets(j);
    std::vector<int> count(number_of_facets(j), 0);
    for (std::size_t v = 0; v < number_of_vertices(j); ++v) {
      ASSERT_EQ(vf.valence(v), v < 12 ? 5u : 6u);
      const std::size_t n = vf.valence(v);
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t f = vf.begin(v)[i], g = vf.begin(v)[(i + 1) % n];
        ++count[f];
        EXPECT_GE(SW::Icosahedral_hierarchy::corner_of(h.facet(j, f), std::uint32_t(v)), 0);
        EXPECT_GE(h.edge_towards(j, f, g), 0); // consecutive facets are edge-neighbors
        // counter-clockwise: (centroid_f − v) × (centroid_g − v) points outwards
        auto cf = h.facet_direction(j, f), cg = h.facet_direction(j, g);
        const auto& p = h.vertex(v);
        auto n3 = SW::internal::cross(SW::internal::sub(cf, p), SW::internal::sub(cg, p));
        EXPECT_GT(SW::internal::dot(n3, p), 0.0);
      }
    }
    for (int c : count) EXPECT_EQ(c, 3);
  }
}

TEST(Hierarchy, MemoryGuardFailsUpFront) {
  try {
    SW::Icosahedral_hierarchy h(12, SW::parameters::memory_limit(std::uint64_t(1) << 20));
    FAIL() << "expected Memory_limit_exceeded";
  } catch (const SW::Memory_limit_exceeded& e) {
    EXPECT_NE(std::string(e.what()).find("needs"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(std::to_string(SW::Icosahedral_hierarchy::memory_needed(12))),
              std::string::npos);
  }
  EXPECT_THROW(SW::Icosahedral_hierarchy(-1), SW::Invalid_input);
  EXPECT_THROW(SW::Icosahedral_hierarchy(14), SW::Invalid_input);
  // the estimate is what is needed: level 10 ≈ 0.9 GiB, fits on this kind of machine
  EXPECT_LT(SW::Icosahedral_hierarchy::memory_needed(10), std::uint64_t(2) << 30);
}

namespace {
/// Level j exported into the empty graph `m` and its dome into the empty `dome`,
/// any MutableFaceGraph: the counts, closed, triangles; the dome's 12 pentagons
/// among hexagons, each of its vertices (nodes) with exactly 3 neighbors (paper §3.2).
template <class Graph>
void check_level_and_dome_export(const SW::Icosahedral_hierarchy& h, int j, Graph& m, Graph& dome) {
  SW::level_to_face_graph(h, j, m);
  EXPECT_EQ(num_faces(m), number_of_facets(j));
  EXPECT_EQ(num_vertices(m), number_of_vertices(j));
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  SW::dome_to_face_graph(h, j, dome);
  EXPECT_EQ(num_vertices(dome), number_of_facets(j));
  EXPECT_EQ(num_faces(dome), number_of_vertices(j));
  EXPECT_TRUE(CGAL::is_closed(dome));
  int pentagons = 0;
  for (auto f : faces(dome)) {
    auto d = degree(f, dome);
    EXPECT_TRUE(d == 5 || d == 6);
    pentagons += (d == 5);
  }
  EXPECT_EQ(pentagons, 12);
  for (auto v : vertices(dome)) EXPECT_EQ(degree(v, dome), 3u);
}
} // namespace

TEST(Hierarchy, SurfaceMeshExportKeepsIndices) {
  const auto& h = hier6();
  Mesh m, dome;
  check_level_and_dome_export(h, 3, m, dome);
  for (auto f : faces(m)) {
    auto hd = halfedge(f, m);
    std::set<std::uint32_t> a, b;
    for (int i = 0; i < 3; ++i, hd = next(hd, m)) a.insert(std::uint32_t(target(hd, m)));
    for (auto v : h.facet(3, std::size_t(f))) b.insert(v);
    EXPECT_EQ(a, b);
  }
}

TEST(Hierarchy, PolyhedronExportIsTheSameMesh) {
  // the exports are generic over MutableFaceGraph: a Polyhedron_3 gets the same
  // facets in the same order (its i-th face is facet i: faces are added in order)
  const auto& h = hier6();
  using Poly = CGAL::Polyhedron_3<CGAL::Simple_cartesian<double>>;
  Poly p, dome;
  check_level_and_dome_export(h, 3, p, dome);
  EXPECT_TRUE(p.is_valid());
  std::size_t i = 0;
  for (auto f : faces(p)) {
    // the face's corners, in its cyclic order, are facet i's from some rotation
    std::vector<std::array<double, 3>> got, want;
    auto hd = halfedge(f, p);
    for (int k = 0; k < 3; ++k, hd = next(hd, p)) {
      const auto& q = target(hd, p)->point();
      got.push_back({q.x(), q.y(), q.z()});
    }
    for (auto v : h.facet(3, i)) want.push_back(h.vertex(v));
    const auto start = std::find(got.begin(), got.end(), want[0]);
    ASSERT_NE(start, got.end()) << "face " << i;
    std::rotate(got.begin(), start, got.end());
    EXPECT_EQ(got, want) << "face " << i;
    ++i;
  }
}

// ---------------------------------------------------------------- weights

TEST(Weighting, LevelSumsTo4Pi) {
  const auto& h = hier6();
  for (int j = 0; j <= 6; ++j) {
    auto s = SW::Spherical_area().facet_areas(h, j);
    auto e = SW::Exact_spherical_area().facet_areas(h, j);
    double ss = 0, se = 0;
    for (double x : s) ss += x;
    for (double x : e) se += x;
    EXPECT_NEAR(ss, 4 * kPi, 1e-12) << j;
    EXPECT_NEAR(se, 4 * kPi, 1e-12) << j;
  }
}

TEST(Weighting, ChildrenSumToParent) {
  // Exact policy: the children c_i and the parent P are the doubles nearest the true
  // areas C_i and P* = Σ C_i (up to β ≪ ulp, weighting.h). Each child is less than
  // half its parent, so with P* in [2^e, 2^(e+1)) every C_i < 2^e, ulp(c_i) ≤
  // ulp(P*)/2 and Σ|c_i − C_i| ≤ 4·ulp(P*)/4 = ulp(P*). S = Σ c_i, summed exactly
  // (MPFR) and rounded once, thus lies in [P* − ulp, P* + ulp]; rounding to nearest is
  // monotone and moves by exactly one ulp when its argument does, so rn(S) is within
  // 1 ulp of rn(P*) = P: the 1-ulp additivity. The plain double sum
  // ((c0 + c1) + c2) + c3 adds 3 roundings of up to ulp(P)/2: no 1-ulp guarantee
  // there; 2 ulps asserted, 1.00 measured.
  const auto& h = hier6();
  double worst_double = 0, worst_exact_ulps = 0, worst_naive_ulps = 0;
  mpfr_t acc;
  mpfr_init2(acc, 256); // 4 doubles within a factor 2^10 of each other: their sum is exact
  for (int j = 0; j < 6; ++j) {
    auto pe = SW::Exact_spherical_area().facet_areas(h, j), ce = SW::Exact_spherical_area().facet_areas(h, j + 1);
    auto pd = SW::Spherical_area().facet_areas(h, j), cd = SW::Spherical_area().facet_areas(h, j + 1);
    for (std::size_t k = 0; k < pe.size(); ++k) {
      mpfr_set_d(acc, ce[4 * k], MPFR_RNDN);
      for (int l = 1; l < 4; ++l) mpfr_add_d(acc, acc, ce[4 * k + l], MPFR_RNDN);
      const double rounded = mpfr_get_d(acc, MPFR_RNDN);
      const double se = ce[4 * k] + ce[4 * k + 1] + ce[4 * k + 2] + ce[4 * k + 3];
      const double sd = cd[4 * k] + cd[4 * k + 1] + cd[4 * k + 2] + cd[4 * k + 3];
      const double ulp = std::nextafter(pe[k], 1e9) - pe[k];
      worst_exact_ulps = std::max(worst_exact_ulps, std::abs(rounded - pe[k]) / ulp);
      worst_naive_ulps = std::max(worst_naive_ulps, std::abs(se - pe[k]) / ulp);
      worst_double = std::max(worst_double, std::abs(sd - pd[k]) / pd[k]);
    }
  }
  mpfr_clear(acc);
  EXPECT_LE(worst_exact_ulps, 1.0);
  EXPECT_LE(worst_naive_ulps, 2.0);
  EXPECT_LT(worst_double, 1e-13);
  std::printf("children-sum vs parent: exact, rounded once %.2f ulp, summed in doubles %.2f ulp; "
              "spherical double %.2e relative\n",
              worst_exact_ulps, worst_naive_ulps, worst_double);
}

TEST(Weighting, PlanarChildrenDoNotSumToParent) {
  const auto& h = hier6();
  // planar areas lose about 4x per level (22 % of the total at level 0)
  double prev = 0;
  for (int j = 0; j < 6; ++j) {
    auto p = SW::Planar_area().facet_areas(h, j), c = SW::Planar_area().facet_areas(h, j + 1);
    double worst = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
      worst = std::max(worst, std::abs(c[4 * k] + c[4 * k + 1] + c[4 * k + 2] + c[4 * k + 3] - p[k]) / p[k]);
    EXPECT_GT(worst, 1e-6) << j;
    if (j > 0) {
      EXPECT_LT(worst, prev / 2.5) << j;
    }
    prev = worst;
  }
  double total0 = 0;
  for (double x : SW::Planar_area().facet_areas(h, 0)) total0 += x;
  EXPECT_NEAR(1.0 - total0 / (4 * kPi), 0.2, 0.05); // flat icosahedron ≈ 76 % of the sphere
}

TEST(Weighting, ExactAgreesWithHigherPrecisionOnDeepFacets) {
  const auto& h = hier6();
  std::mt19937_64 rng(42);
  SW::Exact_spherical_area ex(128);
  double worst_double_rel = 0;
  for (int j = 0; j <= 12; ++j) {
    std::uniform_int_distribution<std::size_t> pick(0, number_of_facets(j) - 1);
    for (int t = 0; t < 40; ++t) {
      const std::size_t k = pick(rng);
      const double e128 = ex.facet_area(h, j, k);
      const double e256 = mpfr_area(h, j, k, 256);
      EXPECT_EQ(e128, e256) << "level " << j << " facet " << k; // rounded once, same double
      if (j <= 6) {
        const auto& f = h.facet(j, k);
        const double d = SW::internal::spherical_triangle_area(h.vertex(f[0]), h.vertex(f[1]), h.vertex(f[2]));
        worst_double_rel = std::max(worst_double_rel, std::abs(d - e256) / e256);
      }
    }
  }
  EXPECT_LT(worst_double_rel, 1e-13);
  // level-wise exact areas equal single-facet evaluations (symmetry used by facet_areas)
  auto a5 = ex.facet_areas(h, 5);
  for (std::size_t k : {std::size_t(0), std::size_t(12345), number_of_facets(5) - 1})
    EXPECT_EQ(a5[k], ex.facet_area(h, 5, k));
  EXPECT_THROW(SW::Exact_spherical_area(8), SW::Invalid_input);
}

namespace {
using V3 = SW::Icosahedral_hierarchy::Vertex;
/// The vertices of facet k of `level` in doubles, with the hierarchy's own midpoint
/// rule along the facet's path from its root: a deep facet without building its level.
std::array<V3, 3> double_facet_vertices(const SW::Icosahedral_hierarchy& h, int level, std::size_t k) {
  const auto& r = h.facet(0, k >> (2 * level));
  V3 a = h.vertex(r[0]), b = h.vertex(r[1]), c = h.vertex(r[2]);
  SW::internal::descend_to_facet(a, b, c, level, k, &SW::Icosahedral_hierarchy::normalized_midpoint);
  return {a, b, c};
}
} // namespace

TEST(Weighting, SphericalAreaErrorPerLevelOnDeepFacets) {
  // Spherical_area (doubles: the hierarchy's rounded vertices, then the edge-form
  // formula) against Exact_spherical_area, 2000 random facets a level. The error is
  // dominated by the vertices' rounding (≈ ε absolute, ε = 2^-52) seen through edges
  // of length ≈ 2^-j: relative ≈ 2^j·ε, as measured (printed below: 0.6–1.15 × 2^j·ε
  // with this seed, ≤ 1.45 × with 20000 facets a level). Bound 4·2^j·ε: a margin ≈ 3.
  const auto& h = hier6();
  const double eps = std::ldexp(1.0, -52);
  const double kBound = 4.0;
  // the walk gives the hierarchy's own vertices, bitwise, where the hierarchy exists
  for (int j = 0; j <= 6; ++j)
    for (std::size_t k = 0; k < number_of_facets(j); k += 97) {
      const auto v = double_facet_vertices(h, j, k);
      for (int i = 0; i < 3; ++i) ASSERT_TRUE(v[i] == h.vertex(h.facet(j, k)[i])) << j << " " << k;
    }
  const SW::Exact_spherical_area ex;
  std::mt19937_64 rng(4096);
  std::printf("Spherical_area vs exact, level: max relative error, / (2^j eps)\n");
  for (int j = 0; j <= 12; ++j) {
    std::uniform_int_distribution<std::size_t> pick(0, number_of_facets(j) - 1);
    double worst = 0;
    for (int t = 0; t < 2000; ++t) {
      const std::size_t k = pick(rng);
      const auto v = double_facet_vertices(h, j, k);
      const double d = SW::internal::spherical_triangle_area(v[0], v[1], v[2]);
      const double e = ex.facet_area(h, j, k);
      worst = std::max(worst, std::abs(d - e) / e);
    }
    std::printf("  %2d: %.2e  %.2f\n", j, worst, worst / std::ldexp(eps, j));
    EXPECT_LE(worst, kBound * std::ldexp(eps, j)) << "level " << j;
  }
}

TEST(Weighting, MpfrErrorBoundBetaHolds) {
  // weighting.h: the MPFR evaluation at p bits of a level-j facet (vertices and area,
  // before the rounding to double) has a relative error ≤ β = 2^-(p − 2j − 8). Checked
  // against 512 bits (whose own β ≤ 2^-462 is added), unrounded, at precisions where
  // β is far above a double's ulp (64, 80) and at the default 128.
  const auto& h = hier6();
  const int ref_prec = 512;
  SW::internal::Mpfr_spherical_area ref(ref_prec);
  mpfr_t r, x, d;
  mpfr_init2(r, ref_prec);
  mpfr_init2(d, 2 * ref_prec);
  std::mt19937_64 rng(512);
  std::printf("MPFR at p bits vs 512 bits, max relative error / beta:");
  for (int p : {64, 80, 128}) {
    SW::internal::Mpfr_spherical_area eval(p);
    mpfr_init2(x, p);
    double worst = 0;
    for (int j : {0, 1, 3, 6, 9, 12, SW::maximum_supported_level}) {
      const double beta = SW::internal::mpfr_relative_error_bound(p, j);
      const double beta_ref = SW::internal::mpfr_relative_error_bound(ref_prec, j);
      std::uniform_int_distribution<std::size_t> pick(0, number_of_facets(j) - 1);
      for (int t = 0; t < 200; ++t) {
        const std::size_t k = pick(rng);
        const auto& root = h.facet(0, k >> (2 * j));
        eval.area(root, j, k, x); // at p bits, not rounded to double
        ref.area(root, j, k, r);
        mpfr_sub(d, x, r, MPFR_RNDN); // exact: 1024 bits hold both
        mpfr_div(d, d, r, MPFR_RNDN);
        const double rel = std::abs(mpfr_get_d(d, MPFR_RNDN));
        ASSERT_LE(rel, beta + beta_ref) << p << " bits, level " << j << " facet " << k;
        worst = std::max(worst, rel / beta);
      }
    }
    std::printf("  %d bits 2^%.1f", p, std::log2(worst));
    mpfr_clear(x);
  }
  std::printf("\n");
  mpfr_clear(r);
  mpfr_clear(d);
}

TEST(Weighting, BuiltInNamesAreOneTable) {
  // The run-time names: each builds its policy's weights, a user's map is not one of them.
  const SW::Icosahedral_hierarchy h(2);
  ASSERT_EQ(SW::built_in_weightings().size(), 4u);
  for (const std::string& name : SW::built_in_weightings()) {
    EXPECT_TRUE(SW::is_built_in_weighting(name));
    EXPECT_EQ(SW::make_transform_weights(h, name).name(), name);
  }
  EXPECT_FALSE(SW::is_built_in_weighting("user"));
  EXPECT_FALSE(SW::is_built_in_weighting(""));
  try {
    SW::make_transform_weights(h, "areal");
    ADD_FAILURE() << "no exception";
  } catch (const SW::Invalid_input& e) {
    EXPECT_STREQ(e.what(), "unknown weighting 'areal' (expected uniform, planar, spherical or exact)");
  }
}

TEST(Weighting, ChildWeightOfEveryFacet) {
  // child_weight(j, c) on every facet of every level (the periodic storage
  // included): 1/4 for uniform; for the area policies the facet's share of its
  // parent's 4 children's areas, computed here from the policy's areas; the 4 of
  // a parent sum to 1.
  const SW::Icosahedral_hierarchy h(3);
  const auto check = [&](const auto& policy) {
    const SW::Transform_weights w = SW::make_transform_weights(h, policy);
    for (int j = 1; j <= 3; ++j) {
      std::vector<double> a;
      if (!w.is_uniform()) a = policy.facet_areas(h, j);
      for (std::size_t k = 0; k < SW::number_of_facets(j - 1); ++k) {
        double sum = 0;
        for (std::size_t l = 0; l < 4; ++l) {
          const double x = w.child_weight(j, 4 * k + l);
          sum += x;
          if (w.is_uniform()) {
            ASSERT_EQ(x, 0.25);
          } else {
            const double share = a[4 * k + l] / (a[4 * k] + a[4 * k + 1] + a[4 * k + 2] + a[4 * k + 3]);
            ASSERT_NEAR(x, share, 1e-15) << w.name() << " " << j << " " << 4 * k + l;
          }
        }
        ASSERT_NEAR(sum, 1.0, 1e-15) << w.name() << " " << j << " " << k;
      }
    }
    EXPECT_THROW(w.child_weight(0, 0), SW::Invalid_input);
    EXPECT_THROW(w.child_weight(4, 0), SW::Invalid_input);
    EXPECT_THROW(w.child_weight(1, SW::number_of_facets(1)), SW::Invalid_input);
  };
  check(SW::Uniform());
  check(SW::Planar_area());
  check(SW::Spherical_area());
  check(SW::Exact_spherical_area());
}

TEST(Weighting, UserFaceAreaMapIsSummedUpwards) {
  const auto& h = hier6();
  Mesh m;
  SW::level_to_face_graph(h, 3, m);
  auto [w, created] = m.add_property_map<Mesh::Face_index, double>("f:sw_weight", 1.0);
  ASSERT_TRUE(created);
  for (auto f : faces(m)) w[f] = 1.0 + double(std::size_t(f) % 7);
  auto policy = SW::make_face_area_map(w, 3);
  auto a1 = policy.facet_areas(h, 1);
  double expect = 0;
  for (std::size_t k = 0; k < 16; ++k) expect += 1.0 + double(k % 7);
  EXPECT_DOUBLE_EQ(a1[0], expect);
  EXPECT_THROW(policy.facet_areas(h, 4), SW::Invalid_input);
  SW::Transform_weights tw(h, policy, 3);
  EXPECT_FALSE(tw.is_uniform());
}

// ---------------------------------------------------------------- transform

namespace {
template <class T>
T random_value(std::mt19937_64& rng);
template <>
double random_value<double>(std::mt19937_64& rng) {
  return std::normal_distribution<double>(0, 1)(rng);
}
template <>
Point random_value<Point>(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return Point(n(rng), n(rng), n(rng));
}
template <>
Vector random_value<Vector>(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return Vector(n(rng), n(rng), n(rng));
}
template <>
std::array<double, 5> random_value<std::array<double, 5>>(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return {n(rng), n(rng), n(rng), n(rng), n(rng)};
}
template <>
Eigen::Vector4d random_value<Eigen::Vector4d>(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Vector4d(n(rng), n(rng), n(rng), n(rng));
}
double magnitude(double x) { return std::abs(x); }
double magnitude(const Point& p) { return std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())); }
double magnitude(const Vector& p) { return std::sqrt(p.squared_length()); }
double magnitude(const std::array<double, 5>& a) {
  double s = 0;
  for (double x : a) s += x * x;
  return std::sqrt(s);
}
double magnitude(const Eigen::Vector4d& v) { return v.norm(); }
template <class T>
double difference(const T& a, const T& b) {
  using VT = SW::Value_traits<T>;
  return magnitude(VT::sub(a, b));
}

template <class T>
void check_perfect_reconstruction(const SW::Transform_weights& w, int J) {
  std::mt19937_64 rng(7);
  std::vector<T> f(number_of_facets(J));
  for (auto& x : f) x = random_value<T>(rng);
  for (int c : {0, 2}) {
    auto m = SW::analyze(f, w, c);
    ASSERT_EQ(m.size(), f.size()); // critically sampled
    auto g = SW::synthesize(m, w);
    double err = 0, mag = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
      err = std::max(err, difference(f[k], g[k]));
      mag = std::max(mag, magnitude(f[k]));
    }
    EXPECT_LE(err / mag, 1e-12) << w.name() << " coarsest " << c;
  }
}
} // namespace

template <class T>
class TransformTyped : public ::testing::Test {};
using ValueTypes = ::testing::Types<double, Point, Vector, std::array<double, 5>, Eigen::Vector4d>;
TYPED_TEST_SUITE(TransformTyped, ValueTypes);

TYPED_TEST(TransformTyped, PerfectReconstructionEveryPolicy) {
  const auto& h = hier6();
  const int J = 5;
  check_perfect_reconstruction<TypeParam>(SW::Transform_weights(J), J);
  check_perfect_reconstruction<TypeParam>(SW::Transform_weights(h, SW::Planar_area(), J), J);
  check_perfect_reconstruction<TypeParam>(SW::Transform_weights(h, SW::Spherical_area(), J), J);
  check_perfect_reconstruction<TypeParam>(SW::Transform_weights(h, SW::Exact_spherical_area(), J), J);
}

TEST(Transform, PerfectReconstructionWithUserWeights) {
  // the Face_area_map path (weighting.h): random positive weights on level J, summed
  // upwards; not rotation-symmetric, so every parent keeps its own weights
  const auto& h = hier6();
  const int J = 5;
  Mesh mesh;
  SW::level_to_face_graph(h, J, mesh);
  auto wmap = mesh.add_property_map<Mesh::Face_index, double>("f:sw_weight", 1.0).first;
  std::mt19937_64 rng(17);
  // log-uniform over a factor 100: sibling weights w_l from ≈ 0.003 to ≈ 0.97
  std::uniform_real_distribution<double> e(-1.0, 1.0);
  for (auto fi : faces(mesh)) wmap[fi] = std::pow(10.0, e(rng));
  const SW::Transform_weights w(h, SW::make_face_area_map(wmap, J), J);
  ASSERT_FALSE(w.is_uniform());
  ASSERT_FALSE(w.is_periodic());
  ASSERT_EQ(w.name(), "user");
  check_perfect_reconstruction<double>(w, J);
  check_perfect_reconstruction<Point>(w, J); // the packed SSE2 kernels
  check_perfect_reconstruction<std::array<double, 5>>(w, J);
  // partial synthesis to level j equals the analysis stopped at j (its λ_j, eq. 12)
  std::vector<Point> f(number_of_facets(J));
  for (auto& x : f) x = random_value<Point>(rng);
  const auto m = SW::analyze(f, w);
  double mag = 0;
  for (const Point& p : f) mag = std::max(mag, magnitude(p));
  for (int j = 0; j <= J; ++j) {
    const auto lj = SW::synthesize(m, j, w);
    const auto mj = SW::analyze(f, w, j);
    ASSERT_EQ(lj.size(), number_of_facets(j));
    double err = 0;
    for (std::size_t k = 0; k < lj.size(); ++k) err = std::max(err, difference(lj[k], mj.scaling(k)));
    EXPECT_LE(err / mag, 1e-12) << "level " << j;
  }
}

TEST(Transform, ConstantFunctionHasZeroDetails) {
  const auto& h = hier6();
  for (const SW::Transform_weights& w : {SW::Transform_weights(6), SW::Transform_weights(h, SW::Spherical_area())}) {
    std::vector<Point> f(number_of_facets(6), Point(1.5, -2, 3));
    auto m = SW::analyze(f, w);
    for (int j = 0; j < 6; ++j)
      for (const Point* d = m.details_begin(j); d != m.details_end(j); ++d) EXPECT_LT(magnitude(*d), 1e-14);
    for (std::size_t k = 0; k < 20; ++k) EXPECT_LT(difference(m.scaling(k), Point(1.5, -2, 3)), 1e-14);
  }
}

TEST(Transform, AreaWeightedIntegralIsPreservedOnlyWithAreaWeights) {
  const auto& h = hier6();
  const int J = 6;
  // A rough function: for a smooth one the uniform drift nearly cancels
  // ((3/4)(α_corner − α_center)(λ_c0 − mean of corners) per parent, second order).
  std::mt19937_64 rng(11);
  std::vector<double> f(number_of_facets(J));
  for (std::size_t k = 0; k < f.size(); ++k) {
    auto d = h.facet_direction(J, k);
    f[k] = 1.0 + d[2] * d[2] + std::uniform_real_distribution<double>(0, 1)(rng);
  }
  auto drift = [&](const auto& policy) {
    SW::Transform_weights w(h, policy, J);
    auto m = SW::analyze(f, w);
    double base = 0, worst = 0;
    for (int j = J; j >= 0; --j) {
      auto lj = SW::synthesize(m, j, w);
      auto a = SW::Exact_spherical_area().facet_areas(h, j);
      double I = 0;
      for (std::size_t k = 0; k < lj.size(); ++k) I += a[k] * lj[k];
      if (j == J) base = I;
      worst = std::max(worst, std::abs(I - base) / std::abs(base));
    }
    return worst;
  };
  const double exact = drift(SW::Exact_spherical_area());
  const double sph = drift(SW::Spherical_area());
  const double unif = drift(SW::Uniform());
  std::printf("integral drift over levels 6..0: exact %.2e, spherical %.2e, uniform %.2e\n", exact, sph, unif);
  EXPECT_LT(exact, 1e-13);
  EXPECT_LT(sph, 1e-12);
  EXPECT_GT(unif, 1e-5); // uniform weights ignore the facets' unequal areas
}

TEST(Transform, SymmetricPoliciesStoreOneSubtree) {
  // the 20 faces' subtrees have the same areas (rotations of the icosahedron), so a
  // rotation-symmetric policy keeps one subtree's weights; they must be the weights of
  // every facet: bitwise for the exact policy, to the doubles' rounding otherwise
  const auto& h = hier6();
  const int J = 6;
  auto check = [&](const auto& policy, double tol) {
    SW::Transform_weights w(h, policy, J);
    EXPECT_TRUE(w.is_periodic()) << policy.name();
    double worst = 0;
    for (int j = 1; j <= J; ++j) {
      std::vector<double> a = policy.facet_areas(h, j);
      const std::size_t P = number_of_facets(j - 1), period = P / 20;
      for (std::size_t k = 0; k < P; ++k) {
        const double s = a[4 * k] + a[4 * k + 1] + a[4 * k + 2] + a[4 * k + 3];
        const double* W = w.child_weights(j, k);
        for (int l = 0; l < 4; ++l) worst = std::max(worst, std::abs(W[l] - a[4 * k + l] / s) / (a[4 * k + l] / s));
        ASSERT_EQ(w.contiguous_parents(j, k), period - k % period);
        if (k + 1 < P && (k + 1) % period != 0) {
          ASSERT_EQ(w.child_weights(j, k + 1), W + 4);
        }
      }
    }
    std::printf("%s: one subtree's weights vs every facet's own: largest relative difference %.2e\n",
                policy.name().c_str(), worst);
    EXPECT_LE(worst, tol) << policy.name();
  };
  check(SW::Exact_spherical_area(), 0.0);
  check(SW::Spherical_area(), 1e-12);
  check(SW::Planar_area(), 1e-12);
  // a policy derived from a symmetric one inherits the flag, not the symmetry: kept whole
  struct Skewed : SW::Spherical_area {
    std::vector<double> facet_areas(const SW::Icosahedral_hierarchy& hh, int level) const {
      std::vector<double> a = SW::Spherical_area::facet_areas(hh, level);
      a.back() *= 1.5; // the last face's subtree only
      return a;
    }
  };
  const SW::Transform_weights skewed(h, Skewed(), J);
  EXPECT_FALSE(skewed.is_periodic());
  const auto last = Skewed().facet_areas(h, J);
  const std::size_t p = number_of_facets(J - 1) - 1;
  const double s4 = last[4 * p] + last[4 * p + 1] + last[4 * p + 2] + last[4 * p + 3];
  EXPECT_DOUBLE_EQ(skewed.child_weights(J, p)[3], last[4 * p + 3] / s4);
  // user weights are stored whole, and the transform agrees with the symmetric one
  Mesh m;
  SW::level_to_face_graph(h, J, m);
  auto wmap = m.add_property_map<Mesh::Face_index, double>("f:sw_weight", 1.0).first;
  const auto areas = SW::Spherical_area().facet_areas(h, J);
  for (auto f : faces(m)) wmap[f] = areas[std::size_t(f)];
  const SW::Transform_weights user(h, SW::make_face_area_map(wmap, J), J), sym(h, SW::Spherical_area(), J);
  EXPECT_FALSE(user.is_periodic());
  EXPECT_EQ(user.contiguous_parents(J, 5), number_of_facets(J - 1) - 5);
  std::mt19937_64 rng(5);
  std::vector<Point> f(number_of_facets(J));
  for (auto& p : f) p = random_value<Point>(rng);
  const auto mu = SW::analyze(f, user), ms = SW::analyze(f, sym);
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    diff = std::max(diff, std::sqrt(CGAL::squared_distance(mu.data()[i], ms.data()[i])));
    scale = std::max(scale, std::sqrt(CGAL::squared_distance(mu.data()[i], Point(CGAL::ORIGIN))));
  }
  EXPECT_LE(diff, 1e-12 * scale);
  const auto g = SW::synthesize(ms, sym);
  double rec = 0;
  for (std::size_t i = 0; i < f.size(); ++i) rec = std::max(rec, std::sqrt(CGAL::squared_distance(g[i], f[i])));
  EXPECT_LE(rec, 1e-12 * scale);
}

TEST(Transform, FaceInterleavedWalkEqualsPlainWalkBitwise) {
  // periodic weights walk node q of the 20 faces in turn below level J − D
  // (fused_interleave_depth); any depth, coarsest level, target level or thread
  // count must give the bits of the plain depth-first walk (interleave 0)
  const auto& h = hier6();
  const int J = 6;
  const SW::Transform_weights w(h, SW::Spherical_area(), J);
  ASSERT_TRUE(w.is_periodic());
  std::mt19937_64 rng(11);
  auto run = [&](auto zero) {
    using T = decltype(zero);
    std::vector<T> f(number_of_facets(J));
    for (auto& v : f) v = random_value<T>(rng);
    for (int c : {0, 2})
      for (bool par : {false, true}) {
        const std::size_t n = number_of_facets(J);
        std::vector<T> plain(n), inter(n);
        SW::internal::fused_analysis<T, SW::Value_traits<T>>(f.data(), J, c, w, plain.data(), par, 0);
        for (int depth : {2, 3, 5, 8}) {
          SW::internal::fused_analysis<T, SW::Value_traits<T>>(f.data(), J, c, w, inter.data(), par, depth);
          ASSERT_EQ(0, std::memcmp(plain.data(), inter.data(), n * sizeof(T))) << "analysis depth " << depth << " c " << c;
        }
        for (int L : {J, 4}) {
          const std::size_t m = number_of_facets(L);
          std::vector<T> sp(m), si(m);
          SW::internal::fused_synthesis<T, SW::Value_traits<T>>(plain.data(), c, L, w, sp.data(), par, 0);
          for (int depth : {2, 3, 5, 8}) {
            SW::internal::fused_synthesis<T, SW::Value_traits<T>>(plain.data(), c, L, w, si.data(), par, depth);
            ASSERT_EQ(0, std::memcmp(sp.data(), si.data(), m * sizeof(T)))
                << "synthesis depth " << depth << " c " << c << " L " << L;
          }
        }
      }
  };
  run(Point(CGAL::ORIGIN)); // the packed SSE2 kernels
  run(0.0);                 // the generic ones
}

namespace {
/// Eqs 12–17 written out by hand for levels 0 -> 1 -> 2 (all 20 roots, all 80
/// level-1 parents, every child), against analyze/synthesize with weights `w`.
/// `alpha1`, `alpha2`: the measure α of the facets of levels 1 and 2 (empty: uniform,
/// w_l = 1/4). Integer data, so the uniform case is exact in doubles (sums of a few
/// small integers, divisions by 4 and 16) and is compared bitwise.
void check_hand_computed_two_levels(const SW::Transform_weights& w, const std::vector<double>& alpha1,
                                    const std::vector<double>& alpha2) {
  const bool uniform = alpha1.empty();
  ASSERT_EQ(w.is_uniform(), uniform);
  // w_l = α(c_l) / Σ_m α(c_m) of the 4 children 4p..4p+3 (definition under eq. 12)
  auto weights = [&](const std::vector<double>& alpha, std::size_t p) {
    std::array<double, 4> wl{0.25, 0.25, 0.25, 0.25};
    if (uniform) return wl;
    const double s = alpha[4 * p] + alpha[4 * p + 1] + alpha[4 * p + 2] + alpha[4 * p + 3];
    for (int l = 0; l < 4; ++l) wl[l] = alpha[4 * p + l] / s;
    return wl;
  };
  // uniform: bitwise; otherwise the code's rounding order differs from the literal
  // formulas (and eq. 16 divides by w_0): measured ≤ 1.1e-14
  auto expect_close = [&](double got, double want, const char* eq, int j, std::size_t p, int l) {
    if (uniform) {
      EXPECT_EQ(got, want) << eq << " level " << j << " parent " << p << " child " << l;
    } else {
      // relative: eq. 16 divides by w_0 (down to 0.077 here), which scales the values
      EXPECT_NEAR(got, want, 1e-13 * std::max(1.0, std::abs(want)))
          << eq << " level " << j << " parent " << p << " child " << l;
    }
  };
  // ---- analysis of integer data f on level 2
  std::vector<double> f(number_of_facets(2));
  for (std::size_t k = 0; k < f.size(); ++k) f[k] = double((k * 37) % 11) - 3.0;
  // eq. 12 (eq. 13 when uniform: (Σ_l λ_cl)/4) for every parent of level 1, then of level 0
  std::vector<double> l1(number_of_facets(1)), l0(number_of_facets(0));
  for (std::size_t p = 0; p < l1.size(); ++p) {
    const auto wl = weights(alpha2, p);
    l1[p] = uniform ? (f[4 * p] + f[4 * p + 1] + f[4 * p + 2] + f[4 * p + 3]) / 4
                    : wl[0] * f[4 * p] + wl[1] * f[4 * p + 1] + wl[2] * f[4 * p + 2] + wl[3] * f[4 * p + 3];
  }
  for (std::size_t p = 0; p < l0.size(); ++p) {
    const auto wl = weights(alpha1, p);
    l0[p] = uniform ? (l1[4 * p] + l1[4 * p + 1] + l1[4 * p + 2] + l1[4 * p + 3]) / 4
                    : wl[0] * l1[4 * p] + wl[1] * l1[4 * p + 1] + wl[2] * l1[4 * p + 2] + wl[3] * l1[4 * p + 3];
  }
  const char* eq_mean = uniform ? "eq. 13" : "eq. 12";
  const auto m = SW::analyze(f, w);     // levels 2 -> 0
  const auto m1 = SW::analyze(f, w, 1); // levels 2 -> 1: λ_1 itself
  for (std::size_t p = 0; p < l1.size(); ++p) expect_close(m1.scaling(p), l1[p], eq_mean, 1, p, 0);
  for (std::size_t p = 0; p < l0.size(); ++p) expect_close(m.scaling(p), l0[p], eq_mean, 0, p, 0);
  // eq. 14: γ_l = λ_cl − λ for l = 1..3, every parent of both levels
  for (int l = 1; l <= 3; ++l) {
    for (std::size_t p = 0; p < l1.size(); ++p) {
      expect_close(m.detail(1, p, l), f[4 * p + l] - l1[p], "eq. 14", 1, p, l);
      expect_close(m.coefficient(1, p, l), f[4 * p + l] - l1[p], "eq. 14", 1, p, l);
      expect_close(m1.detail(1, p, l), f[4 * p + l] - l1[p], "eq. 14", 1, p, l);
    }
    for (std::size_t p = 0; p < l0.size(); ++p)
      expect_close(m.detail(0, p, l), l1[4 * p + l] - l0[p], "eq. 14", 0, p, l);
  }
  // ---- synthesis of coefficients chosen here (not an analysis output), integers
  SW::Multiresolution_coefficients<double> c(0, 2);
  for (std::size_t i = 0; i < c.size(); ++i) c.data()[i] = double((i * 53) % 13) - 6.0;
  // eq. 15: λ_cl = γ_l + λ (l = 1..3); eq. 16: λ_c0 = (λ − Σ_{l≥1} w_l λ_cl) / w_0,
  // eq. 17 when uniform: λ_c0 = 4λ − Σ_{l≥1} λ_cl
  auto children = [&](double lambda, const double* gamma, const std::array<double, 4>& wl) {
    std::array<double, 4> ch;
    for (int l = 1; l <= 3; ++l) ch[l] = gamma[l - 1] + lambda;
    ch[0] = uniform ? 4 * lambda - ch[1] - ch[2] - ch[3]
                    : (lambda - wl[1] * ch[1] - wl[2] * ch[2] - wl[3] * ch[3]) / wl[0];
    return ch;
  };
  std::vector<double> s1(number_of_facets(1)), s2(number_of_facets(2));
  for (std::size_t p = 0; p < 20; ++p) {
    const auto ch = children(c.scaling(p), &c.detail(0, p, 1), weights(alpha1, p));
    std::copy(ch.begin(), ch.end(), s1.begin() + std::ptrdiff_t(4 * p));
  }
  for (std::size_t p = 0; p < s1.size(); ++p) {
    const auto ch = children(s1[p], &c.detail(1, p, 1), weights(alpha2, p));
    std::copy(ch.begin(), ch.end(), s2.begin() + std::ptrdiff_t(4 * p));
  }
  const char* eq_center = uniform ? "eq. 17" : "eq. 16";
  const auto g1 = SW::synthesize(c, 1, w), g2 = SW::synthesize(c, 2, w);
  for (std::size_t k = 0; k < s1.size(); ++k)
    expect_close(g1[k], s1[k], k % 4 == 0 ? eq_center : "eq. 15", 1, k / 4, int(k % 4));
  for (std::size_t k = 0; k < s2.size(); ++k)
    expect_close(g2[k], s2[k], k % 4 == 0 ? eq_center : "eq. 15", 2, k / 4, int(k % 4));
}
} // namespace

TEST(Transform, HandComputedTwoLevels) {
  // Levels 0 -> 1 -> 2, literally eqs 12–17, every child of every parent: uniform
  // weights (eqs 13, 17), spherical areas (nearly uniform) and user weights far
  // from uniform (w_0 anywhere in [0.077, 0.57], so eq. 16 ≠ eq. 17 by O(1))
  const auto& h = hier6();
  check_hand_computed_two_levels(SW::Transform_weights(2), {}, {});
  check_hand_computed_two_levels(SW::Transform_weights(h, SW::Spherical_area(), 2),
                                 SW::Spherical_area().facet_areas(h, 1), SW::Spherical_area().facet_areas(h, 2));
  Mesh mesh;
  SW::level_to_face_graph(h, 2, mesh);
  auto wmap = mesh.add_property_map<Mesh::Face_index, double>("f:sw_weight", 1.0).first;
  std::mt19937_64 rng(13);
  std::vector<double> a2(number_of_facets(2)), a1(number_of_facets(1));
  for (auto fi : faces(mesh)) wmap[fi] = a2[std::size_t(fi)] = std::uniform_real_distribution<double>(0.5, 2.0)(rng);
  // Face_area_map's coarser measure is the sum of the children's
  for (std::size_t k = 0; k < a1.size(); ++k) a1[k] = a2[4 * k] + a2[4 * k + 1] + a2[4 * k + 2] + a2[4 * k + 3];
  check_hand_computed_two_levels(SW::Transform_weights(h, SW::make_face_area_map(wmap, 2), 2), a1, a2);
}

TEST(Transform, PartialReconstructionAndZeroedDetails) {
  const int J = 5;
  SW::Transform_weights w(J);
  std::mt19937_64 rng(3);
  std::vector<double> f(number_of_facets(J));
  for (auto& x : f) x = random_value<double>(rng);
  auto m = SW::analyze(f, w);
  // λ_j from synthesis equals the direct analysis to level j
  auto m3 = SW::analyze(f, w, 3);
  auto l3 = SW::synthesize(m, 3, w);
  for (std::size_t k = 0; k < l3.size(); ++k) EXPECT_NEAR(l3[k], m3.scaling(k), 1e-13);
  // zeroing the finest details gives, at level J, each parent's value repeated
  auto z = m;
  z.zero_details(J - 1);
  auto g = SW::synthesize(z, w);
  auto l4 = SW::synthesize(m, J - 1, w);
  for (std::size_t k = 0; k < g.size(); ++k) EXPECT_NEAR(g[k], l4[k / 4], 1e-13);
  EXPECT_THROW(z.zero_details(J), SW::Invalid_input);
  EXPECT_THROW(m.coefficient(1, 0, 0), SW::Invalid_input);
  EXPECT_THROW(m.coefficient(0, 0, 4), SW::Invalid_input);
  EXPECT_THROW(SW::synthesize(m, J + 1, w), SW::Invalid_input);
  std::vector<double> bad(100);
  EXPECT_THROW(SW::analyze(bad, w), SW::Invalid_input);
}

TEST(Transform, ParallelEqualsSequential) {
  const auto& h = hier6();
  SW::Transform_weights w(h, SW::Spherical_area());
  std::mt19937_64 rng(9);
  std::vector<Point> f(number_of_facets(6));
  for (auto& x : f) x = random_value<Point>(rng);
  auto a = SW::analyze(f, w, 0), b = SW::analyze<CGAL::Parallel_if_available_tag>(f, w, 0);
  EXPECT_TRUE(a.data() == b.data());
  EXPECT_TRUE(SW::synthesize(a, w) == SW::synthesize<CGAL::Parallel_if_available_tag>(a, w));
}

TEST(Transform, WeightsByName) {
  const auto& h = hier6();
  EXPECT_TRUE(SW::make_transform_weights(h, "uniform", 3).is_uniform());
  for (const char* n : {"planar", "spherical", "exact"}) {
    auto w = SW::make_transform_weights(h, n, 3);
    EXPECT_FALSE(w.is_uniform());
    EXPECT_EQ(w.name(), n);
  }
  EXPECT_THROW(SW::make_transform_weights(h, "bogus", 3), SW::Invalid_input);
}

// ---------------------------------------------------------------- fast paths
// The fused transform (bio_haar_transform.h) against the level-by-level steps, and
// the certified exact areas (spherical_area_mpfr.h) against pure MPFR.

namespace {
/// Bitwise equality of two arrays of trivially copyable values.
template <class T>
bool same_bits(const T* a, const T* b, std::size_t n) {
  return std::memcmp(static_cast<const void*>(a), static_cast<const void*>(b), n * sizeof(T)) == 0;
}

/// The transform one level at a time (eqs 12–17 through analysis_step), as the
/// original implementation did it.
template <class T>
std::vector<T> stepwise_analysis(std::vector<T> fine, const SW::Transform_weights& w, int c) {
  const int J = SW::internal::level_of_size(fine.size(), "test");
  std::vector<T> out(fine.size()), coarse;
  for (int j = J - 1; j >= c; --j) {
    coarse.resize(number_of_facets(j));
    SW::internal::analysis_step<T>(fine.data(), coarse.size(), w, j + 1, coarse.data(), out.data() + number_of_facets(j),
                                   false);
    fine.swap(coarse);
  }
  std::copy(fine.begin(), fine.end(), out.begin());
  return out;
}

template <class T>
std::vector<T> stepwise_synthesis(const SW::Multiresolution_coefficients<T>& m, int level,
                                  const SW::Transform_weights& w) {
  const T* in = m.data().data();
  std::vector<T> cur(in, in + number_of_facets(m.coarsest_level())), next;
  for (int j = m.coarsest_level(); j < level; ++j) {
    next.resize(number_of_facets(j + 1));
    SW::internal::synthesis_step<T>(cur.data(), in + number_of_facets(j), number_of_facets(j), w, j + 1, next.data(),
                                    false);
    cur.swap(next);
  }
  return cur;
}

// The transform with TBB or not, chosen at run time (the API takes a ConcurrencyTag).
template <class... A> auto analyze_p(bool par, const A&... a) {
  return par ? SW::analyze<CGAL::Parallel_if_available_tag>(a...) : SW::analyze(a...);
}
template <class... A> void analyze_into_p(bool par, A&&... a) {
  par ? SW::analyze_into<CGAL::Parallel_if_available_tag>(a...) : SW::analyze_into(a...);
}
template <class... A> auto synthesize_p(bool par, const A&... a) {
  return par ? SW::synthesize<CGAL::Parallel_if_available_tag>(a...) : SW::synthesize(a...);
}
template <class... A> void synthesize_into_p(bool par, A&&... a) {
  par ? SW::synthesize_into<CGAL::Parallel_if_available_tag>(a...) : SW::synthesize_into(a...);
}

template <class T>
void check_fused_equals_stepwise(const SW::Transform_weights& w, int J) {
  std::mt19937_64 rng(100 + J);
  std::vector<T> f(number_of_facets(J));
  for (auto& x : f) x = random_value<T>(rng);
  for (int c : {0, J / 2, J - 1, J}) {
    if (c < 0) continue;
    const std::vector<T> ref = stepwise_analysis(f, w, c);
    for (bool par : {false, true}) {
      auto m = analyze_p(par, f, w, c);
      ASSERT_TRUE(same_bits(m.data().data(), ref.data(), ref.size())) << w.name() << " J " << J << " c " << c;
      for (int L = c; L <= J; ++L) {
        const std::vector<T> g = stepwise_synthesis(m, L, w);
        ASSERT_TRUE(same_bits(synthesize_p(par, m, L, w).data(), g.data(), g.size()))
            << w.name() << " J " << J << " c " << c << " L " << L;
      }
    }
  }
}
} // namespace

TEST(FastPaths, FusedTransformEqualsStepwiseBitwise) {
  const auto& h = hier6();
  for (int J = 0; J <= 7; ++J) {
    check_fused_equals_stepwise<Point>(SW::Transform_weights(J), J);
    check_fused_equals_stepwise<double>(SW::Transform_weights(J), J);
  }
  for (int J = 0; J <= 6; ++J) {
    check_fused_equals_stepwise<Point>(SW::Transform_weights(h, SW::Spherical_area(), J), J);
    check_fused_equals_stepwise<std::array<double, 5>>(SW::Transform_weights(h, SW::Exact_spherical_area(), J), J);
  }
}

TEST(FastPaths, PackedPointKernelsEqualTheGenericOnesBitwise) {
  // Point_3 runs the SSE2 kernels on raw coordinates, std::array<double, 3> the
  // generic code: same IEEE operations in the same order, so the same bits, on runs
  // of every length (1 parent, odd, even) and at every level
  const auto& h = hier6();
  for (int J : {1, 2, 5, 6}) {
    std::mt19937_64 rng(std::uint64_t(J) + 40);
    std::vector<Point> p(number_of_facets(J));
    std::vector<std::array<double, 3>> a(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      p[i] = random_value<Point>(rng);
      a[i] = {p[i].x(), p[i].y(), p[i].z()};
    }
    for (const SW::Transform_weights& w :
         {SW::Transform_weights(J), SW::Transform_weights(h, SW::Spherical_area(), J),
          SW::Transform_weights(h, SW::Exact_spherical_area(), J)}) {
      for (int c : {0, J - 1}) {
        const auto mp = SW::analyze(p, w, c);
        const auto ma = SW::analyze(a, w, c);
        ASSERT_EQ(mp.size(), ma.size());
        ASSERT_EQ(std::memcmp(mp.data().data(), ma.data().data(), mp.size() * sizeof(Point)), 0)
            << w.name() << " J " << J << " c " << c;
        for (int L = c; L <= J; ++L) {
          const auto gp = SW::synthesize(mp, L, w);
          const auto ga = SW::synthesize(ma, L, w);
          ASSERT_EQ(std::memcmp(gp.data(), ga.data(), gp.size() * sizeof(Point)), 0)
              << w.name() << " J " << J << " c " << c << " L " << L;
        }
      }
    }
  }
}

#if defined(__SSE2__) && CGAL_SW_AVX_TARGET
TEST(FastPaths, AvxAndSse2EncodingsOfThePackedKernelsAgreeBitwise) {
  // the run-time choice between the two encodings must not change a bit: the
  // tests above run whichever this processor gets, this one runs both
  using PK = SW::internal::Packed_point3;
  if (!PK::avx()) GTEST_SKIP() << "no AVX on this processor";
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> U(-1, 1), Wt(0.1, 1);
  for (std::size_t n : {1u, 7u, 64u, 1000u}) {
    std::vector<double> f(12 * n), W(4 * n), V(3 * n), c(3 * n), d(9 * n);
    for (auto& x : f) x = U(rng);
    for (auto& x : c) x = U(rng);
    for (auto& x : d) x = U(rng);
    for (auto& x : W) x = Wt(rng);
    for (auto& x : V) x = Wt(rng);
    for (const bool weighted : {false, true}) {
      std::vector<double> c1(3 * n), d1(9 * n), c2(3 * n), d2(9 * n), f1(12 * n), f2(12 * n);
      PK::analysis_sse2(f.data(), n, weighted ? W.data() : nullptr, c1.data(), d1.data());
      PK::analysis_avx(f.data(), n, weighted ? W.data() : nullptr, c2.data(), d2.data());
      EXPECT_EQ(std::memcmp(c1.data(), c2.data(), c1.size() * sizeof(double)), 0) << n << " " << weighted;
      EXPECT_EQ(std::memcmp(d1.data(), d2.data(), d1.size() * sizeof(double)), 0) << n << " " << weighted;
      PK::synthesis_sse2(c.data(), d.data(), n, weighted ? V.data() : nullptr, f1.data());
      PK::synthesis_avx(c.data(), d.data(), n, weighted ? V.data() : nullptr, f2.data());
      EXPECT_EQ(std::memcmp(f1.data(), f2.data(), f1.size() * sizeof(double)), 0) << n << " " << weighted;
    }
  }
}
#endif

TEST(FastPaths, IntoVariantsReuseStorageAndAgree) {
  const auto& h = hier6();
  const SW::Transform_weights w(h, SW::Spherical_area());
  std::mt19937_64 rng(5);
  std::vector<Point> f(number_of_facets(6));
  for (auto& x : f) x = random_value<Point>(rng);
  SW::Multiresolution_coefficients<Point> m;
  SW::analyze_into(f, w, m);
  const Point* storage = m.data().data();
  SW::analyze_into(f.begin(), f.end(), w, m); // same levels: no reallocation
  EXPECT_EQ(m.data().data(), storage);
  EXPECT_TRUE(m.data() == SW::analyze(f, w).data());
  std::vector<Point> g;
  SW::synthesize_into(m, 6, w, g);
  const Point* gs = g.data();
  SW::synthesize_into<CGAL::Parallel_if_available_tag>(m, 6, w, g);
  EXPECT_EQ(g.data(), gs);
  EXPECT_TRUE(g == SW::synthesize(m, w));
  SW::analyze_into(f, w, m, 2); // other levels: reshaped
  EXPECT_EQ(m.coarsest_level(), 2);
  EXPECT_TRUE(m.data() == SW::analyze(f, w, 2).data());
  // a single-pass range is copied once, same result
  std::list<Point> l(f.begin(), f.end());
  EXPECT_TRUE(SW::analyze(l.begin(), l.end(), w).data() == SW::analyze(f, w).data());
  std::vector<Point> bad(7);
  EXPECT_THROW(SW::analyze_into(bad, w, m), SW::Invalid_input);
  EXPECT_THROW(SW::synthesize_into(m, 7, w, g), SW::Invalid_input);
}

namespace {
template <>
std::array<double, 3> random_value<std::array<double, 3>>(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return {n(rng), n(rng), n(rng)};
}

/// The value-returning API sizes its result without zero fill and lets the transform
/// write every value; `_into` reuses storage holding other values. Both must give the
/// same bits: fresh, reshaped, reused, and, for synthesis, shrunk or grown within capacity.
template <class T>
void check_value_returning_equals_into(const SW::Transform_weights& w, int J) {
  std::mt19937_64 rng(300 + J);
  std::vector<T> f(number_of_facets(J)), other(f.size());
  for (auto& x : f) x = random_value<T>(rng);
  for (auto& x : other) x = random_value<T>(rng);
  for (int c : {0, J / 2, J - 1, J}) { // c = J: the values themselves, no details
    if (c < 0) continue;
    for (const bool par : {false, true}) {
      const SW::Multiresolution_coefficients<T> m = analyze_p(par, f, w, c);
      ASSERT_EQ(m.coarsest_level(), c);
      ASSERT_EQ(m.finest_level(), J);
      ASSERT_EQ(m.size(), f.size());
      SW::Multiresolution_coefficients<T> fresh, reshaped = SW::analyze(other, w, c == 0 ? J : 0),
                                                 reused = SW::analyze(other, w, c);
      analyze_into_p(par, f, w, fresh, c);
      analyze_into_p(par, f, w, reshaped, c);
      const T* storage = reused.data().data();
      analyze_into_p(par, f.begin(), f.end(), w, reused, c);
      ASSERT_EQ(reused.data().data(), storage);
      for (const auto* into : {&fresh, &reshaped, &reused}) {
        ASSERT_EQ(into->coarsest_level(), c);
        ASSERT_EQ(into->size(), m.size());
        ASSERT_TRUE(same_bits(into->data().data(), m.data().data(), m.size())) << w.name() << " J " << J << " c " << c;
      }
      for (int L : {c, (c + J) / 2, J}) {
        const std::vector<T> g = synthesize_p(par, m, L, w);
        ASSERT_EQ(g.size(), number_of_facets(L));
        std::vector<T> empty, full(other), small;
        small.reserve(other.size());
        small.assign(other.begin(), other.begin() + 5);
        for (std::vector<T>* out : {&empty, &full, &small}) {
          synthesize_into_p(par, m, L, w, *out);
          ASSERT_EQ(out->size(), g.size());
          ASSERT_TRUE(same_bits(out->data(), g.data(), g.size()))
              << w.name() << " J " << J << " c " << c << " L " << L;
        }
      }
      const std::vector<T> finest = synthesize_p(par, m, w);
      ASSERT_TRUE(same_bits(finest.data(), synthesize_p(par, m, J, w).data(), finest.size()));
    }
  }
}
} // namespace

TEST(FastPaths, ValueReturningAndIntoAgreeBitwise) {
  const auto& h = hier6();
  for (int J : {0, 1, 2, 4}) {
    for (const SW::Transform_weights& w :
         {SW::Transform_weights(J), SW::Transform_weights(h, SW::Spherical_area(), J)}) {
      check_value_returning_equals_into<Point>(w, J); // the packed kernels, no zero fill
      check_value_returning_equals_into<std::array<double, 3>>(w, J);
      check_value_returning_equals_into<double>(w, J);
    }
  }
  // level 6: enough values for the parallel split, face-interleaved walk
  const SW::Transform_weights w6(h, SW::Spherical_area(), 6);
  check_value_returning_equals_into<Point>(w6, 6);
  check_value_returning_equals_into<double>(w6, 6);
  // the storage-only construction of the result keeps the levels' checks and size
  const auto z = SW::Multiresolution_coefficients<double>(1, 3);
  EXPECT_EQ(z.size(), number_of_facets(3));
  for (double x : z.data()) ASSERT_EQ(x, 0.0); // the public constructor still zero-fills
  EXPECT_THROW(SW::internal::Coefficients_access::for_overwrite<Point>(2, 1), SW::Invalid_input);
  EXPECT_EQ(SW::internal::Coefficients_access::for_overwrite<Point>(0, 3).size(), number_of_facets(3));
}

namespace {
/// |dd value − 256-bit MPFR area| for facet k of `level`, and the dd bound ρ.
std::pair<double, double> dd_error_and_bound(const SW::Icosahedral_hierarchy& h, int level, std::size_t k) {
  const auto& root = h.facet(0, k >> (2 * level));
  const SW::internal::Dd_spherical_area dd;
  SW::internal::Dd3 v[3];
  dd.facet_vertices(root, level, k, v);
  const SW::internal::Dd_area a = dd.triangle(v[0], v[1], v[2], level);
  SW::internal::Mpfr_spherical_area eval(256);
  mpfr_t r;
  mpfr_init2(r, 256);
  eval.area(root, level, k, r);
  mpfr_sub_d(r, r, a.value.hi, MPFR_RNDN); // exact at 256 bits: the terms are within 2^-70 relative
  mpfr_sub_d(r, r, a.value.lo, MPFR_RNDN);
  const double err = std::abs(mpfr_get_d(r, MPFR_RNDN));
  mpfr_clear(r);
  return {err, a.bound};
}
} // namespace

TEST(FastPaths, ExactAreasEqualPureMpfrOnEveryFacetOfLevels0To6) {
  const auto& h = hier6();
  const SW::Exact_spherical_area ex;
  for (int j = 0; j <= 6; ++j) {
    const std::vector<double> a = ex.facet_areas(h, j); // certified double-double path
    std::size_t differ = 0;
    for (std::size_t k = 0; k < a.size(); ++k) differ += a[k] != ex.facet_area(h, j, k); // pure MPFR
    EXPECT_EQ(differ, 0u) << "level " << j;
    // and the walk took no MPFR fallback (the bound decides every facet)
    std::vector<double> b(std::size_t(1) << (2 * j));
    EXPECT_EQ(SW::internal::exact_subtree_areas(h.facet(0, 0), j, 128, b.data()), 0u) << j;
  }
}

TEST(FastPaths, ExactAreasEqualPureMpfrOnRandomDeepFacets) {
  const auto& h = hier6();
  const SW::Exact_spherical_area ex;
  std::mt19937_64 rng(2024);
  for (int j = 7; j <= SW::maximum_supported_level; ++j) {
    std::uniform_int_distribution<std::size_t> pick(0, number_of_facets(j) - 1);
    int fallbacks = 0;
    for (int t = 0; t < 150; ++t) {
      const std::size_t k = pick(rng);
      bool used_mpfr = true;
      const double fast = SW::internal::exact_facet_area(h.facet(0, k >> (2 * j)), j, k, 128, &used_mpfr);
      EXPECT_EQ(fast, ex.facet_area(h, j, k)) << "level " << j << " facet " << k;
      fallbacks += used_mpfr;
    }
    EXPECT_EQ(fallbacks, 0) << j;
  }
  // walk vs pure MPFR walk on a whole root facet at level 7
  std::vector<double> a(1u << 14), b(1u << 14);
  SW::internal::exact_subtree_areas(h.facet(0, 0), 7, 128, a.data());
  SW::internal::mpfr_subtree_areas(h.facet(0, 0), 7, 128, b.data());
  EXPECT_TRUE(a == b);
}

TEST(FastPaths, DoubleDoubleBoundHoldsAgainst256Bits) {
  const auto& h = hier6();
  std::mt19937_64 rng(77);
  std::printf("level: max |dd - mpfr256| / bound, max bound / area\n");
  for (int j = 0; j <= SW::maximum_supported_level; ++j) {
    std::uniform_int_distribution<std::size_t> pick(0, number_of_facets(j) - 1);
    double worst = 0, rel_bound = 0;
    for (int t = 0; t < 60; ++t) {
      const std::size_t k = pick(rng);
      const auto [err, bound] = dd_error_and_bound(h, j, k);
      ASSERT_LT(err, bound) << "level " << j << " facet " << k;
      worst = std::max(worst, err / bound);
      rel_bound = std::max(rel_bound, bound / SW::Exact_spherical_area().facet_area(h, j, k));
    }
    std::printf("  %2d: %.1e, 2^%.1f\n", j, worst, std::log2(rel_bound));
    EXPECT_LT(rel_bound, std::ldexp(1.0, -75)); // far below the half ulp 2^-53 it has to decide
  }
}

TEST(FastPaths, CertifiedRoundingRefusesWhatItCannotDecide) {
  using SW::internal::Dd;
  using SW::internal::Dd_area;
  double out = 0;
  const double y = 0.1;
  const double half_ulp = 0.5 * (std::nextafter(y, 1.0) - y);
  EXPECT_TRUE(SW::internal::dd_certified_round(Dd_area{Dd{y, 0.25 * half_ulp}, 1e-30}, 0.0, out));
  EXPECT_EQ(out, y);
  // exactly halfway between two doubles, or closer to the boundary than the bound
  EXPECT_FALSE(SW::internal::dd_certified_round(Dd_area{Dd{y, half_ulp}, 1e-30}, 0.0, out));
  EXPECT_FALSE(SW::internal::dd_certified_round(Dd_area{Dd{y, -half_ulp}, 1e-30}, 0.0, out));
  EXPECT_FALSE(SW::internal::dd_certified_round(Dd_area{Dd{y, 0.9 * half_ulp}, 0.2 * half_ulp}, 0.0, out));
  // the MPFR tolerance counts as well: at 64 bits a level-3 facet is never decided
  EXPECT_FALSE(SW::internal::dd_certified_round(Dd_area{Dd{y, 0.0}, 1e-30},
                                                SW::internal::mpfr_relative_error_bound(64, 3), out));
  EXPECT_FALSE(SW::internal::dd_certified_round(Dd_area{Dd{y, 0.0}, HUGE_VAL}, 0.0, out));
  // so a low precision falls back to MPFR and still gives its doubles
  const auto& h = hier6();
  const SW::Exact_spherical_area ex64(64);
  const std::vector<double> a = ex64.facet_areas(h, 3);
  for (std::size_t k = 0; k < a.size(); k += 7) EXPECT_EQ(a[k], ex64.facet_area(h, 3, k));
}
