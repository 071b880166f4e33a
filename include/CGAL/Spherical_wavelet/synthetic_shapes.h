// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file synthetic_shapes.h
/// \ingroup PkgSphericalWaveletInput
/// \brief Synthetic point clouds with known truth, for tests and benchmarks.
///
/// Shapes (all centerd at the origin; move them with `apply_random_similarity()`):
/// `Sphere`, `Ellipsoid`, `Superquadric`, `Surface_of_revolution` (`vase()`,
/// `amphora()`), `Torus` (genus 1), `Arrow_tip` (cone with a sharp tip closed by
/// a disk, paper Fig. 4), `Box`, `Capsule_union` (bent limbs, a U, a long neck:
/// not star-shaped). Every shape has
/// - `Point_cloud<K> sample(std::size_t n, std::uint64_t seed) const`: n points on
///   the surface with the true unit outward normals;
/// - `double distance(const Point_3& p) const`: unsigned distance from p to the
///   surface (exact or bounded as each class states);
/// - `double bounding_radius() const`: radius of a ball centerd at the origin
///   enclosing the surface; `std::string name() const`.
///
/// Modifiers, in place on a `Point_cloud`: `add_gaussian_noise()`, `add_spikes()`,
/// `subsample_half()` (paper Fig. 7), `cut_hole()`, `apply_random_similarity()`.
///
/// Determinism: randomness comes only from `std::mt19937_64` (fully specified by
/// the standard) through the package's own uniform and Box–Muller transforms, so a
/// seed gives the same cloud with any standard library (up to the last-bit accuracy
/// of `std::log`, `std::sin`, `std::cos`, `std::sqrt` of the platform's libm).
#ifndef CGAL_SPHERICAL_WAVELET_SYNTHETIC_SHAPES_H
#define CGAL_SPHERICAL_WAVELET_SYNTHETIC_SHAPES_H

#include <CGAL/Spherical_wavelet/Point_cloud.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/geometry.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletInput
 *  @{ */
namespace synthetic {
/** \addtogroup PkgSphericalWaveletInput
 *  @{ */

/// \brief Random numbers identical across standard libraries.
///
/// `std::uniform_real_distribution` and `std::normal_distribution` are
/// implementation-defined; these transforms of `std::mt19937_64` are not.
class Random {
public:
  /// The generator seeded with `seed`.
  explicit Random(std::uint64_t seed) : m_engine(seed) {}
  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return double(m_engine() >> 11) * 0x1.0p-53; }
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Uniform integer in [0, n), n > 0 (bias below 2^-53·n, negligible here).
  std::size_t index(std::size_t n) {
    return (std::min)(std::size_t(uniform() * double(n)), n - 1);
  }
  /// Standard normal, Box–Muller (the second value of each pair is kept for the next call).
  double normal() {
    if (m_has_spare) {
      m_has_spare = false;
      return m_spare;
    }
    const double u1 = double((m_engine() >> 11) + 1) * 0x1.0p-53; // (0, 1]: log finite
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * pi * u2;
    m_spare = r * std::sin(a);
    m_has_spare = true;
    return r * std::cos(a);
  }
  /// π to double precision.
  static constexpr double pi = 3.14159265358979323846;

private:
  std::mt19937_64 m_engine;
  double m_spare = 0;
  bool m_has_spare = false;
};

namespace internal {

using Spherical_wavelet::internal::V3;
using Spherical_wavelet::internal::add;
using Spherical_wavelet::internal::sub;
using Spherical_wavelet::internal::mul;
using Spherical_wavelet::internal::dot;
using Spherical_wavelet::internal::norm;
constexpr double pi = Random::pi;

/// a scaled by 1/|a| (the rounding every shape's samples were drawn with: keeps a
/// seed's cloud the same; `internal::unit` divides each coordinate instead).
inline V3 normalized(const V3& a) { return mul(1.0 / norm(a), a); }

template <class P> V3 to_v3(const P& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

/// Uniform direction on the unit sphere (Archimedes: z uniform).
inline V3 random_direction(Random& rng) {
  const double z = rng.uniform(-1.0, 1.0), a = rng.uniform(0.0, 2.0 * pi);
  const double r = std::sqrt((std::max)(0.0, 1.0 - z * z));
  return {r * std::cos(a), r * std::sin(a), z};
}

/// n draws of (point, normal) from `draw(rng)` into a cloud.
template <class K, class Draw>
Point_cloud<K> sample_cloud(std::size_t n, std::uint64_t seed, Draw draw) {
  Random rng(seed);
  Point_cloud<K> cloud;
  cloud.points.reserve(n);
  cloud.normals.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::pair<V3, V3> pn = draw(rng);
    cloud.points.emplace_back(pn.first[0], pn.first[1], pn.first[2]);
    cloud.normals.emplace_back(pn.second[0], pn.second[1], pn.second[2]);
  }
  return cloud;
}

inline void require(bool ok, const std::string& what) {
  if (!ok) throw Invalid_input(what);
}

/// Distance from q to the segment [a, b] in 2-D.
inline double segment_distance_2(double qx, double qy, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((qx - ax) * dx + (qy - ay) * dy) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(qx - (ax + t * dx), qy - (ay + t * dy));
}

// ---- Point–ellipse / point–ellipsoid distance (D. Eberly, "Distance from a
// point to an ellipse, an ellipsoid, or a hyperellipsoid", 2013): the foot
// point's Lagrange parameter is the root of a monotone function, found by
// bisection to the last bit. First-octant inputs, semi-axes sorted decreasing.

inline double bisect_root(const double* r, const double* z, int dim, double g) {
  double n[3], len = 0;
  for (int i = 0; i < dim; ++i) {
    n[i] = r[i] * z[i];
    len += n[i] * n[i];
  }
  double s0 = z[dim - 1] - 1, s1 = g < 0 ? 0 : std::sqrt(len) - 1, s = 0;
  for (int it = 0; it < 2200; ++it) { // enough to reach adjacent doubles
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    double f = -1;
    for (int i = 0; i < dim; ++i) {
      const double ratio = n[i] / (s + r[i]);
      f += ratio * ratio;
    }
    if (f > 0) s0 = s;
    else if (f < 0) s1 = s;
    else break;
  }
  return s;
}

// e0 >= e1 > 0, y0, y1 >= 0.
inline double ellipse_distance(double e0, double e1, double y0, double y1) {
  if (y1 > 0) {
    if (y0 > 0) {
      const double z[2] = {y0 / e0, y1 / e1};
      const double g = z[0] * z[0] + z[1] * z[1] - 1;
      if (g == 0) return 0;
      const double r[2] = {(e0 / e1) * (e0 / e1), 1.0};
      const double s = bisect_root(r, z, 2, g);
      return std::hypot(r[0] * y0 / (s + r[0]) - y0, y1 / (s + 1) - y1);
    }
    return std::abs(y1 - e1);
  }
  const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
  if (numer0 < denom0) {
    const double xde0 = numer0 / denom0;
    return std::hypot(e0 * xde0 - y0, e1 * std::sqrt(1 - xde0 * xde0));
  }
  return std::abs(y0 - e0);
}

// e0 >= e1 >= e2 > 0, y0, y1, y2 >= 0.
inline double ellipsoid_distance(const V3& e, const V3& y) {
  if (y[2] > 0) {
    if (y[1] > 0) {
      if (y[0] > 0) {
        const double z[3] = {y[0] / e[0], y[1] / e[1], y[2] / e[2]};
        const double g = z[0] * z[0] + z[1] * z[1] + z[2] * z[2] - 1;
        if (g == 0) return 0;
        const double r[3] = {(e[0] / e[2]) * (e[0] / e[2]), (e[1] / e[2]) * (e[1] / e[2]), 1.0};
        const double s = bisect_root(r, z, 3, g);
        V3 x;
        for (int i = 0; i < 3; ++i) x[i] = r[i] * y[i] / (s + r[i]);
        return norm(sub(x, y));
      }
      return ellipse_distance(e[1], e[2], y[1], y[2]);
    }
    if (y[0] > 0) return ellipse_distance(e[0], e[2], y[0], y[2]);
    return std::abs(y[2] - e[2]);
  }
  const double denom0 = e[0] * e[0] - e[2] * e[2], denom1 = e[1] * e[1] - e[2] * e[2];
  const double numer0 = e[0] * y[0], numer1 = e[1] * y[1];
  if (numer0 < denom0 && numer1 < denom1) {
    const double xde0 = numer0 / denom0, xde1 = numer1 / denom1;
    const double discr = 1 - xde0 * xde0 - xde1 * xde1;
    if (discr > 0)
      return norm({e[0] * xde0 - y[0], e[1] * xde1 - y[1], e[2] * std::sqrt(discr)});
  }
  return ellipse_distance(e[0], e[1], y[0], y[1]);
}

/// Corners (min, max) of the bounding box of a non-empty range of points.
template <class PointRange> std::pair<V3, V3> bounding_box(const PointRange& points) {
  V3 lo = to_v3(points[0]), hi = lo;
  for (const auto& p : points) {
    const V3 q = to_v3(p);
    for (int c = 0; c < 3; ++c) {
      lo[c] = (std::min)(lo[c], q[c]);
      hi[c] = (std::max)(hi[c], q[c]);
    }
  }
  return {lo, hi};
}
template <class PointRange> double bounding_box_diagonal(const PointRange& points) {
  if (points.empty()) return 0;
  const auto box = bounding_box(points);
  return Spherical_wavelet::internal::box_diagonal(box.first, box.second);
}
template <class PointRange> V3 bounding_box_center(const PointRange& points) {
  if (points.empty()) return {0, 0, 0};
  const auto box = bounding_box(points);
  return mul(0.5, add(box.first, box.second));
}

} // namespace internal

// =====================================================================================

/// \brief Sphere of radius r. Sampling exactly area-uniform; distance exact.
/// \cgalModels{SyntheticShape}
template <class K = CGAL::Simple_cartesian<double>>
class Sphere {
public:
  /// the kernel's point type
  using Point_3 = typename K::Point_3;
  /// \throws Invalid_input if `radius` is not positive and finite.
  explicit Sphere(double radius = 1.0) : m_r(radius) {
    internal::require(radius > 0 && std::isfinite(radius), "sphere radius must be positive");
  }
  /// n points on the surface with their true unit outward normals, the same for the same `seed`
  Point_cloud<K> sample(std::size_t n, std::uint64_t seed) const {
    return internal::sample_cloud<K>(n, seed, [&](Random& rng) {
      const internal::V3 u = internal::random_direction(rng);
      return std::make_pair(internal::mul(m_r, u), u);
    });
  }
  /// Unsigned distance from `p` to the surface (see the class's description).
  double distance(const Point_3& p) const { return std::abs(internal::norm(internal::to_v3(p)) - m_r); }
  /// Radius of a ball centered at the origin enclosing the surface.
  double bounding_radius() const { return m_r; }
  /// The shape's name.
  std::string name() const { return "sphere"; }

private:
  double m_r;
};

/// \brief Axis-aligned ellipsoid x²/a² + y²/b² + z²/c² = 1.
///
/// Sampling: exactly area-uniform (uniform sphere directions mapped by diag(a,b,c),
/// kept with probability proportional to the map's area factor).
/// Distance: exact to rounding (Eberly's bisection on the foot point's parameter).
/// \cgalModels{SyntheticShape}
template <class K = CGAL::Simple_cartesian<double>>
class Ellipsoid {
public:
  /// the kernel's point type
  using Point_3 = typename K::Point_3;
  /// \throws Invalid_input if a semi-axis is not positive and finite.
  Ellipsoid(double a = 1.0, double b = 0.7, double c = 0.5) : m_e{a, b, c} {
    for (double e : m_e)
      internal::require(e > 0 && std::isfinite(e), "ellipsoid semi-axes must be positive");
  }
  /// n points on the surface with their true unit outward normals, the same for the same `seed`
  Point_cloud<K> sample(std::size_t n, std::uint64_t seed) const {
    const double emin = (std::min)({m_e[0], m_e[1], m_e[2]});
    return internal::sample_cloud<K>(n, seed, [&](Random& rng) {
      for (;;) {
        const internal::V3 u = internal::random_direction(rng);
        // Area factor of u -> diag(e)·u is abc·|diag(1/e)·u|, at most abc/emin.
        const internal::V3 g = {u[0] / m_e[0], u[1] / m_e[1], u[2] / m_e[2]};
        const double factor = internal::norm(g) * emin;
        if (rng.uniform() < factor)
          return std::make_pair(internal::V3{m_e[0] * u[0], m_e[1] * u[1], m_e[2] * u[2]},
                                internal::normalized(g));
      }
    });
  }
  /// Unsigned distance from `p` to the surface (see the class's description).
  double distance(const Point_3& p) const {
    const internal::V3 q = internal::to_v3(p);
    std::array<int, 3> order = {0, 1, 2}; // semi-axes decreasing
    std::sort(order.begin(), order.end(), [&](int i, int j) { return m_e[i] > m_e[j]; });
    internal::V3 e, y;
    for (int i = 0; i < 3; ++i) {
      e[i] = m_e[order[i]];
      y[i] = std::abs(q[order[i]]);
    }
    return internal::ellipsoid_distance(e, y);
  }
  /// Radius of a ball centered at the origin enclosing the surface.
  double bounding_radius() const { return (std::max)({m_e[0], m_e[1], m_e[2]}); }
  /// The shape's name.
  std::string name() const { return "ellipsoid"; }

private:
  internal::V3 m_e;
};

/// \brief Superquadric (superellipsoid)
/// F(x,y,z) = (|x/a|^(2/e2) + |y/b|^(2/e2))^(e2/e1) + |z/c|^(2/e1) = 1,
/// e1, e2 in [0.1, 1.9] (< 1 boxy, 1 ellipsoid, > 1 pinched).
///
/// Sampling: directions uniform on the sphere projected radially onto the surface
/// (F is homogeneous: the surface point on the ray through u is u·F(u)^(-e1/2)),
/// kept with probability proportional to the area factor r²/(n·u); its maximum is
/// estimated on a 200×400 grid of directions ×1.25, so sampling is area-uniform
/// unless the factor somewhere exceeds that estimate.
///
/// Distance: |p − x| for the surface point x found by a descent from the radial
/// projection of p (Newton steps in the tangent plane with the shape operator from
/// finite differences, backtracking so that |p − x| decreases), so always an upper
/// bound of the true distance. The surface is convex (exponents ≤ 2), and from
/// outside the descent reaches the nearest point: tests check 1e-9 relative on
/// outward offsets p + d·n (whose distance is d), d up to the size, for exponents
/// 0.2..1.9, and 1e-10 against the exact ellipsoid (e1 = e2 = 1) inside and out.
/// Deep inside (beyond a quarter of the smallest semi-axis) the descent restarts
/// from the 6 axis and 8 diagonal directions too; a local minimum missed by all of them
/// would give an overestimate.
/// \cgalModels{SyntheticShape}
template <class K = CGAL::Simple_cartesian<double>>
class Superquadric {
public:
  /// the kernel's point type
  using Point_3 = typename K::Point_3;
  /// \throws Invalid_input if a semi-axis is not positive or an exponent is outside [0.1, 1.9].
  Superquadric(double a = 1.0, double b = 0.8, double c = 0.6, double e1 = 0.5, double e2 = 0.5)
      : m_e{a, b, c}, m_e1(e1), m_e2(e2) {
    for (double e : m_e)
      internal::require(e > 0 && std::isfinite(e), "superquadric semi-axes must be positive");
    internal::require(e1 >= 0.1 && e1 <= 1.9 && e2 >= 0.1 && e2 <= 1.9,
                      "superquadric exponents must be in [0.1, 1.9]");
    const int rows = 200, cols = 400;
    for (int i = 0; i <= rows; ++i)
      for (int j = 0; j < cols; ++j) {
        const double t = internal::pi * i / rows, f = 2 * internal::pi * j / cols;
        const internal::V3 u = {std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), std::cos(t)};
        m_max_factor = (std::max)(m_max_factor, area_factor(u));
      }
    m_max_factor *= 1.25;
  }

  /// n points on the surface with their true unit outward normals, the same for the same `seed`
  Point_cloud<K> sample(std::size_t n, std::uint64_t seed) const {
    return internal::sample_cloud<K>(n, seed, [&](Random& rng) {
      for (;;) {
        const internal::V3 u = internal::random_direction(rng);
        if (rng.uniform() * m_max_factor < area_factor(u)) {
          const internal::V3 x = radial(u);
          return std::make_pair(x, normal(x, u));
        }
      }
    });
  }

  /// Unsigned distance from `p` to the surface (see the class's description).
  double distance(const Point_3& p) const {
    using namespace internal;
    const V3 q = to_v3(p);
    double best = descend(q, norm(q) > 0 ? radial(q) : V3{0, 0, m_e[2]});
    // Deep inside, the distance has several local minima: restart from the
    // axis and diagonal directions too.
    if (best > 0.25 * (std::min)({m_e[0], m_e[1], m_e[2]}) && inside_outside(q) < 1)
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
          for (int k = -1; k <= 1; ++k)
            if ((i != 0 || j != 0 || k != 0) && std::abs(i) + std::abs(j) + std::abs(k) != 2)
              best = (std::min)(best, descend(q, radial(V3{double(i), double(j), double(k)})));
    return best;
  }
  /// Radius of a ball centered at the origin enclosing the surface.
  double bounding_radius() const {
    // |x| ≤ |(a,b,c)| componentwise bound; tight for the boxiest shapes.
    return internal::norm(m_e);
  }
  /// The shape's name.
  std::string name() const { return "superquadric"; }

private:
  // The inside-outside function F (1 on the surface).
  double inside_outside(const internal::V3& p) const {
    const double ax = std::pow(std::abs(p[0] / m_e[0]), 2 / m_e2);
    const double ay = std::pow(std::abs(p[1] / m_e[1]), 2 / m_e2);
    return std::pow(ax + ay, m_e2 / m_e1) + std::pow(std::abs(p[2] / m_e[2]), 2 / m_e1);
  }

  internal::V3 radial(const internal::V3& u) const {
    return internal::mul(std::pow(inside_outside(u), -m_e1 / 2), u);
  }
  // Unit outward normal at surface point x (ray direction `fallback` where ∇F vanishes).
  internal::V3 normal(const internal::V3& x, const internal::V3& fallback) const {
    const double ax = std::pow(std::abs(x[0] / m_e[0]), 2 / m_e2);
    const double ay = std::pow(std::abs(x[1] / m_e[1]), 2 / m_e2);
    const double A = ax + ay;
    const double outer = A > 0 ? std::pow(A, m_e2 / m_e1 - 1) : 0.0;
    auto partial = [](double v, double e, double expo) {
      const double s = v / e;
      return s == 0 ? 0.0 : std::copysign(std::pow(std::abs(s), expo), s) / e;
    };
    const internal::V3 g = {outer * partial(x[0], m_e[0], 2 / m_e2 - 1),
                            outer * partial(x[1], m_e[1], 2 / m_e2 - 1),
                            partial(x[2], m_e[2], 2 / m_e1 - 1)}; // ∇F·e1/2
    const double len = internal::norm(g);
    return len > 0 && std::isfinite(len) ? internal::mul(1 / len, g) : internal::normalized(fallback);
  }
  // Local minimum of |q − x| over surface points x, from x: Newton steps in the
  // tangent plane, (I + d·S)·s = r, r the tangential part of q − x, d its normal
  // part and S the shape operator (forward differences of the normal), with
  // backtracking so that |q − x| decreases at every step; a gradient step where
  // I + d·S is not positive definite.
  double descend(const internal::V3& q, internal::V3 x) const {
    using namespace internal;
    const double scale = m_e[0] + m_e[1] + m_e[2];
    double h = norm(sub(q, x));
    for (int it = 0; it < 100; ++it) {
      const V3 n = normal(x, x), w = sub(q, x);
      const double dn = dot(n, w);
      const V3 r = sub(w, mul(dn, n));
      const double rl = norm(r);
      if (!(rl > 1e-13 * scale)) break;
      const V3 t1 = mul(1 / rl, r);
      const V3 t2 = {n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]};
      const double delta = 1e-7 * scale;
      const V3 n1 = sub(normal(radial(add(x, mul(delta, t1))), x), n);
      const V3 n2 = sub(normal(radial(add(x, mul(delta, t2))), x), n);
      const double s11 = dot(n1, t1) / delta, s22 = dot(n2, t2) / delta;
      const double s12 = 0.5 * (dot(n2, t1) + dot(n1, t2)) / delta;
      const double m11 = 1 + dn * s11, m22 = 1 + dn * s22, m12 = dn * s12;
      const double det = m11 * m22 - m12 * m12;
      double a = rl, b = 0; // gradient step
      if (m11 > 0 && det > 0 && std::isfinite(det)) {
        a = m22 * rl / det;
        b = -m12 * rl / det;
      }
      bool moved = false;
      for (int halving = 0; halving < 40 && !moved; ++halving) {
        const V3 next = radial(add(x, add(mul(a, t1), mul(b, t2))));
        const double hn = norm(sub(q, next));
        if (hn < h) {
          x = next;
          h = hn;
          moved = true;
        }
        a *= 0.5;
        b *= 0.5;
      }
      if (!moved) break;
    }
    return h;
  }
  double area_factor(const internal::V3& u) const {
    const internal::V3 x = radial(u);
    const double cosine = internal::dot(normal(x, u), u);
    return internal::dot(x, x) / (std::max)(cosine, 1e-3);
  }

  internal::V3 m_e;
  double m_e1, m_e2;
  double m_max_factor = 0;
};

/// \brief Closed surface of revolution about the z axis: the profile
/// (ρ(s), h·s), s in [−1, 1], with ρ(±1) = 0 and ρ > 0 inside.
///
/// Sampling: area-uniform up to the discretisation (the profile is cut into 4096
/// pieces weighted by their frustum areas; inside a piece the parameter follows
/// the frustum's density): points lie exactly on the surface.
/// Distance: the 2-D distance from (√(x²+y²), z) to the profile curve, exact up
/// to the minimiser's convergence (≈1e-12 of the size): 256 chords with certified
/// deviation bounds select the candidate pieces, golden-section search refines them.
/// \cgalModels{SyntheticShape}
template <class K = CGAL::Simple_cartesian<double>>
class Surface_of_revolution {
public:
  /// the kernel's point type
  using Point_3 = typename K::Point_3;
  /// the profile ρ(s), s in [−1, 1]
  using Profile = std::function<double(double)>;

  /// \param radius ρ(s) on [−1, 1], zero at both ends, positive and smooth inside.
  /// \param half_height h.
  /// \param name the shape's name, returned by `name()`.
  /// \throws Invalid_input if `half_height` is not positive or ρ is negative or not finite.
  Surface_of_revolution(Profile radius, double half_height, std::string name = "revolution")
      : m_rho(std::move(radius)), m_h(half_height), m_name(std::move(name)) {
    internal::require(half_height > 0 && std::isfinite(half_height),
                      "surface of revolution: half height must be positive");
    const int pieces = 4096;
    m_s.resize(pieces + 1);
    m_cumulative_area.assign(pieces + 1, 0.0);
    for (int i = 0; i <= pieces; ++i) {
      m_s[i] = -1.0 + 2.0 * i / pieces;
      const double r = rho(m_s[i]);
      internal::require(r >= 0 && std::isfinite(r),
                        "surface of revolution: the profile radius must be finite and >= 0");
      m_bounding_radius = (std::max)(m_bounding_radius, std::hypot(r, m_h * m_s[i]));
      if (i > 0) {
        const double r0 = rho(m_s[i - 1]);
        const double slant = std::hypot(r - r0, m_h * (m_s[i] - m_s[i - 1]));
        m_cumulative_area[i] = m_cumulative_area[i - 1] + internal::pi * (r0 + r) * slant;
      }
    }
    const int probes = 16;
    for (int i = 0; i <= chords; ++i) {
      m_chord_s[i] = -1.0 + 2.0 * i / chords;
      m_chord_rho[i] = rho(m_chord_s[i]);
    }
    for (int i = 0; i < chords; ++i) {
      double dev = 0;
      const double a = m_chord_s[i], b = m_chord_s[i + 1];
      for (int k = 1; k < probes; ++k) {
        const double s = a + (b - a) * k / probes;
        dev = (std::max)(dev, internal::segment_distance_2(rho(s), m_h * s, m_chord_rho[i], m_h * a,
                                                           m_chord_rho[i + 1], m_h * b));
      }
      // Probes can miss the worst point: twice their maximum, plus rounding.
      m_chord_deviation[i] = 2 * dev + 1e-12 * m_bounding_radius;
      m_bounding_radius = (std::max)(m_bounding_radius, std::hypot(m_chord_rho[i], m_h * a) + dev);
    }
  }

  /// A vase: rounded base, wide belly, narrow neck, flared lip, closed top.
  static Surface_of_revolution vase() {
    return Surface_of_revolution(
        [](double s) {
          const double body = 0.28 + 0.45 * std::exp(-std::pow((s + 0.3) / 0.4, 2)) +
                              0.12 * std::exp(-std::pow((s - 0.85) / 0.1, 2));
          return closure(s) * body;
        },
        1.0, "vase");
  }
  /// An amphora: narrow foot, high wide shoulder, long thin neck, lip.
  static Surface_of_revolution amphora() {
    return Surface_of_revolution(
        [](double s) {
          const double body = 0.10 + 0.55 * std::exp(-std::pow((s - 0.1) / 0.38, 2)) +
                              0.08 * std::exp(-std::pow((s - 0.88) / 0.08, 2));
          return closure(s) * body;
        },
        1.5, "amphora");
  }

  /// n points on the surface with their true unit outward normals, the same for the same `seed`
  Point_cloud<K> sample(std::size_t n, std::uint64_t seed) const {
    return internal::sample_cloud<K>(n, seed, [&](Random& rng) {
      const double target = rng.uniform() * m_cumulative_area.back();
      std::size_t i = std::size_t(std::upper_bound(m_cumulative_area.begin(),
                                                   m_cumulative_area.end(), target) -
                                  m_cumulative_area.begin());
      i = std::clamp<std::size_t>(i, 1, m_s.size() - 1) - 1;
      // Frustum: density along the piece ∝ r0 + t·(r1 − r0); invert its CDF.
      const double r0 = rho(m_s[i]), r1 = rho(m_s[i + 1]), dr = r1 - r0, u = rng.uniform();
      double t = u;
      if (std::abs(dr) > 1e-12 * (r0 + r1)) {
        const double c = u * (r0 + 0.5 * dr); // solve r0·t + dr·t²/2 = c
        t = (-r0 + std::sqrt(r0 * r0 + 2 * dr * c)) / dr;
      }
      const double s = m_s[i] + std::clamp(t, 0.0, 1.0) * (m_s[i + 1] - m_s[i]);
      const double a = rng.uniform(0.0, 2.0 * internal::pi);
      const double r = rho(s);
      const std::array<double, 2> nn = profile_normal(s);
      return std::make_pair(internal::V3{r * std::cos(a), r * std::sin(a), m_h * s},
                            internal::V3{nn[0] * std::cos(a), nn[0] * std::sin(a), nn[1]});
    });
  }

  /// Unsigned distance from `p` to the surface (see the class's description).
  double distance(const Point_3& p) const {
    const internal::V3 q = internal::to_v3(p);
    const double qr = std::hypot(q[0], q[1]), qz = q[2];
    std::array<double, chords> lower;
    double upper = std::numeric_limits<double>::infinity();
    for (int i = 0; i < chords; ++i) {
      const double d = internal::segment_distance_2(qr, qz, m_chord_rho[i], m_h * m_chord_s[i],
                                                    m_chord_rho[i + 1], m_h * m_chord_s[i + 1]);
      lower[i] = d - m_chord_deviation[i];
      upper = (std::min)(upper, d + m_chord_deviation[i]);
    }
    // Branch and bound: refine candidates by increasing lower bound.
    std::array<int, chords> order;
    int count = 0;
    for (int i = 0; i < chords; ++i)
      if (lower[i] <= upper) order[count++] = i;
    std::sort(order.begin(), order.begin() + count, [&](int i, int j) { return lower[i] < lower[j]; });
    double best = upper;
    for (int k = 0; k < count && lower[order[k]] < best; ++k)
      best = (std::min)(best, refine(qr, qz, m_chord_s[order[k]], m_chord_s[order[k] + 1]));
    return best;
  }
  /// Radius of a ball centered at the origin enclosing the surface.
  double bounding_radius() const { return m_bounding_radius; }
  /// The shape's name.
  std::string name() const { return m_name; }
  /// The profile radius ρ(s), and the height of the profile point: z = h·s.
  double rho(double s) const { return m_rho(s); }
  /// The half height h.
  double half_height() const { return m_h; }

private:
  // Rounds the ends off like a sphere's poles, flat over most of the end disks.
  static double closure(double s) { return std::sqrt((std::max)(0.0, 1.0 - std::pow(s, 16))); }

  // Unit outward normal (radial, z) of the profile at s.
  std::array<double, 2> profile_normal(double s) const {
    const double h = 1e-6;
    const double a = (std::max)(-1.0, s - h), b = (std::min)(1.0, s + h);
    const double dr = rho(b) - rho(a), dz = m_h * (b - a);
    const double len = std::hypot(dr, dz);
    return {dz / len, -dr / len}; // tangent (dr, dz) turned clockwise
  }

  // min over s in [a, b] of the distance from (qr, qz) to the profile point.
  double refine(double qr, double qz, double a, double b) const {
    auto f = [&](double s) { return std::hypot(rho(s) - qr, m_h * s - qz); };
    const double g = 0.6180339887498949;
    double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = f(x1), f2 = f(x2);
    double best = (std::min)({f(a), f(b), f1, f2});
    for (int it = 0; it < 80 && b - a > 1e-15; ++it) {
      if (f1 < f2) {
        b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = f(x1);
        best = (std::min)(best, f1);
      } else {
        a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = f(x2);
        best = (std::min)(best, f2);
      }
    }
    return best;
  }

  static constexpr int chords = 256;
  Profile m_rho;
  double m_h;
  std::string m_name;
  std::vector<double> m_s, m_cumulative_area;          // sampling pieces
  std::array<double, chords + 1> m_chord_s, m_chord_rho; // distance candidates
  std::array<double, chords> m_chord_deviation;
  double m_bounding_radius = 0;
};

/// \brief Torus (genus 1) about the z axis: tube radius r around the circle of
/// radius R in the xy plane. Sampling exactly area-uniform; distance exact.
/// \cgalModels{SyntheticShape}
template <class K = CGAL::Simple_cartesian<double>>
class Torus {
public:
  /// the kernel's point type
  using Point_3 = typename K::Point_3;
  /// \throws Invalid_input unless 0 < r < R.
  Torus(double R = 1.0, double r = 0.35) : m_R(R), m_r(r) {
    internal::require(r > 0 && R > r && std::isfinite(R), "torus radii must satisfy 0 < r < R");
  }
  /// n points on the surface with their true unit outward normals, the same for the same `seed`
  Point_cloud<K> sample(std::size_t n, std::uint64_t seed) const {
    return internal::sample_cloud<K>(n, seed, [&](Random& rng) {
      for (;;) {
        const double u = rng.uniform(0.0, 2 * internal::pi), v = rng.uniform(0.0, 2 * internal::pi);
        // Area element ∝ R + r·cos v.
        if (rng.uniform() * (m_R + m_r) >= m_R + m_r * std::cos(v)) continue;
        const internal::V3 n = {std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)};
        const internal::V3 c = {m_R * std::cos(u), m_R * std::sin(u), 0.0};
        return std::make_pair(internal::add(c, internal::mul(m_r, n)), n);
      }
    });
  }
  /// Unsigned distance from `p` to the surface (see the class's description).
  double distance(const Point_3& p) const {
    const internal::V3 q = internal::to_v3(p);
    return std::abs(std::hypot(std::hypot(q[0], q[1]) - m_R, q[2]) - m_r);
  }
  /// Radius of a ball centered at the origin enclosing the surface.
  double bounding_radius() const { return m_R + m_r; }
  /// The shape's name.
  std::string name() const { return "torus"; }

private:
  double m_R, m_r;
};

/// \brief Arrow tip (paper Fig. 4): a cone of base radius R and height H with
/// a sharp apex on +z, closed by its base disk; the origin is at the solid's
/// centroid (H/4 above the base). Sampling exactly area-uniform; distance exact
/// (2-D distance to the two profile segments).
/// \cgalModels{SyntheticShape}
template <class K = CGAL::Simple_cartesian<double>>
class Arrow_tip {
public:
  /// the kernel's point type
  using Point_3 = typename K::Point_3;
  /// \throws Invalid_input if R or H is not positive.
  Arrow_tip(double R = 0.5, double H = 2.0) : m_R(R), m_H(H), m_apex(0.75 * H), m_base(-0.25 * H) {
    internal::require(R > 0 && H > 0 && std::isfinite(R) && std::isfinite(H),
                      "arrow tip radius and height must be positive");
  }
  /// n points on the surface with their true unit outward normals, the same for the same `seed`
  Point_cloud<K> sample(std::size_t n, std::uint64_t seed) const {
    const double slant = std::hypot(m_R, m_H);
    const double lateral = m_R * slant, base = m_R * m_R; // areas / π
    return internal::sample_cloud<K>(n, seed, [&](Random& rng) {
      const bool on_cone = rng.uniform() * (lateral + base) < lateral;
      const double t = std::sqrt(rng.uniform()); // radius fraction, density ∝ radius
      const double a = rng.uniform(0.0, 2 * internal::pi), c = std::cos(a), s = std::sin(a);
      if (on_cone)
        return std::make_pair(internal::V3{t * m_R * c, t * m_R * s, m_apex - t * m_H},
                              internal::V3{m_H * c / slant, m_H * s / slant, m_R / slant});
      return std::make_pair(internal::V3{t * m_R * c, t * m_R * s, m_base}, internal::V3{0, 0, -1});
    });
  }
  /// Unsigned distance from `p` to the surface (see the class's description).
  double distance(const Point_3& p) const {
    const internal::V3 q = internal::to_v3(p);
    const double qr = std::hypot(q[0], q[1]);
    return (std::min)(internal::segment_distance_2(qr, q[2], 0, m_apex, m_R, m_base),
                      internal::segment_distance_2(qr, q[2], m_R, m_base, 0, m_base));
  }
  /// Radius of a ball centered at the origin enclosing the surface.
  double bounding_radius() const { return (std::max)(m_apex, std::hypot(m_R, m_base)); }
  /// The shape's name.
  std::string name() const { return "arrow_tip"; }
  /// The apex, (0, 0, 3H/4).
  Point_3 apex() const { return Point_3(0, 0, m_apex); }

private:
  double m_R, m_H, m_apex, m_base;
};

/// \brief Axis-aligned box with half-extents (a, b, c): flat faces, sharp edges.
/// Sampling exactly area-uniform; distance exact.
/// \cgalModels{SyntheticShape}
template <class K = CGAL::Simple_cartesian<double>>
class Box {
public:
  /// the kernel's point type
  using Point_3 = typename K::Point_3;
  /// \throws Invalid_input if a half-extent is not positive.
  Box(double a = 1.0, double b = 0.6, double c = 0.4) : m_e{a, b, c} {
    for (double e : m_e) internal::require(e > 0 && std::isfinite(e), "box half-extents must be positive");
  }
  /// n points on the surface with their true unit outward normals, the same for the same `seed`
  Point_cloud<K> sample(std::size_t n, std::uint64_t seed) const {
    const internal::V3 area = {m_e[1] * m_e[2], m_e[0] * m_e[2], m_e[0] * m_e[1]}; // face pair ∝
    return internal::sample_cloud<K>(n, seed, [&](Random& rng) {
      const double pick = rng.uniform() * (area[0] + area[1] + area[2]);
      const int axis = pick < area[0] ? 0 : pick < area[0] + area[1] ? 1 : 2;
      const double side = rng.uniform() < 0.5 ? -1.0 : 1.0;
      internal::V3 p, n = {0, 0, 0};
      for (int c = 0; c < 3; ++c) p[c] = rng.uniform(-m_e[c], m_e[c]);
      p[axis] = side * m_e[axis];
      n[axis] = side;
      return std::make_pair(p, n);
    });
  }
  /// Unsigned distance from `p` to the surface (see the class's description).
  double distance(const Point_3& p) const {
    const internal::V3 q = internal::to_v3(p);
    internal::V3 outside;
    double inside = std::numeric_limits<double>::infinity();
    for (int c = 0; c < 3; ++c) {
      outside[c] = (std::max)(std::abs(q[c]) - m_e[c], 0.0);
      inside = (std::min)(inside, m_e[c] - std::abs(q[c]));
    }
    const double out = internal::norm(outside);
    return out > 0 ? out : inside;
  }
  /// Radius of a ball centered at the origin enclosing the surface.
  double bounding_radius() const { return internal::norm(m_e); }
  /// The shape's name.
  std::string name() const { return "box"; }

private:
  internal::V3 m_e;
};

/// \brief A union of capsules (segments swept by a ball): genus-0 bodies that are
/// not star-shaped, with limbs, bends and necks (`l_shape()`, `u_shape()`,
/// `long_neck()`). Sampling area-uniform over each capsule, with the parts inside
/// another capsule rejected (the density is uniform on the union's surface).
/// Distance: |min_i (d(p, segment_i) − r_i)|, exact outside the union, a lower
/// bound inside it.
/// \cgalModels{SyntheticShape}
template <class K = CGAL::Simple_cartesian<double>>
class Capsule_union {
public:
  /// the kernel's point type
  using Point_3 = typename K::Point_3;
  /// One capsule: segment (a, b) (a = b gives a ball) and radius r.
  struct Capsule {
    /// the segment's ends (a = b gives a ball)
    ///@{
    internal::V3 a, b;
    ///@}
    /// the radius
    double r;
  };
  /// \throws Invalid_input if there is no capsule or a radius is not positive.
  Capsule_union(std::vector<Capsule> c, std::string name) : m_c(std::move(c)), m_name(std::move(name)) {
    internal::require(!m_c.empty(), "a capsule union needs a capsule");
    for (const Capsule& k : m_c) internal::require(k.r > 0 && std::isfinite(k.r), "capsule radii must be positive");
  }
  /// n points on the surface with their true unit outward normals, the same for the same `seed`
  Point_cloud<K> sample(std::size_t n, std::uint64_t seed) const {
    std::vector<double> area;
    double total = 0;
    for (const Capsule& k : m_c) {
      total += 2 * internal::pi * k.r * internal::norm(internal::sub(k.b, k.a)) + 4 * internal::pi * k.r * k.r;
      area.push_back(total);
    }
    return internal::sample_cloud<K>(n, seed, [&](Random& rng) {
      for (;;) {
        const double pick = rng.uniform() * total;
        std::size_t i = 0;
        while (i + 1 < m_c.size() && pick >= area[i]) ++i;
        const Capsule& k = m_c[i];
        const internal::V3 ax = internal::sub(k.b, k.a);
        const double len = internal::norm(ax);
        const double cyl = 2 * internal::pi * k.r * len;
        internal::V3 x, nrm;
        if (len > 0 && rng.uniform() * (cyl + 4 * internal::pi * k.r * k.r) < cyl) {
          const internal::V3 u = internal::mul(1.0 / len, ax);
          internal::V3 d = internal::random_direction(rng); // radial direction ⊥ u
          d = internal::sub(d, internal::mul(internal::dot(d, u), u));
          if (internal::norm(d) < 1e-9) continue;
          nrm = internal::normalized(d);
          x = internal::add(internal::add(k.a, internal::mul(rng.uniform() * len, u)), internal::mul(k.r, nrm));
        } else {
          nrm = internal::random_direction(rng); // a cap: half a sphere at a or at b
          const double side = len > 0 ? internal::dot(nrm, ax) : 1.0;
          x = internal::add(side >= 0 ? k.b : k.a, internal::mul(k.r, nrm));
        }
        bool inside = false;
        for (std::size_t j = 0; j < m_c.size() && !inside; ++j)
          inside = j != i && segment_distance(x, m_c[j]) < m_c[j].r * (1 - 1e-9);
        if (!inside) return std::make_pair(x, nrm);
      }
    });
  }
  /// Unsigned distance from `p` to the surface (see the class's description).
  double distance(const Point_3& p) const {
    const internal::V3 q = internal::to_v3(p);
    double f = std::numeric_limits<double>::infinity();
    for (const Capsule& k : m_c) f = (std::min)(f, segment_distance(q, k) - k.r);
    return std::abs(f);
  }
  /// Radius of a ball centered at the origin enclosing the surface.
  double bounding_radius() const {
    double r = 0;
    for (const Capsule& k : m_c) r = (std::max)(r, (std::max)(internal::norm(k.a), internal::norm(k.b)) + k.r);
    return r;
  }
  /// The shape's name.
  std::string name() const { return m_name; }

  /// Two capsules along an L (a bent limb): (−0.8, −0.6, 0)–(−0.8, 0.6, 0) and on to (0.8, 0.6, 0), radius 0.22.
  static Capsule_union l_shape() {
    return Capsule_union({{{-0.8, -0.6, 0}, {-0.8, 0.6, 0}, 0.22}, {{-0.8, 0.6, 0}, {0.8, 0.6, 0}, 0.22}}, "L");
  }
  /// Three capsules along a U: two parallel arms 1.2 apart, radius 0.2.
  static Capsule_union u_shape() {
    return Capsule_union({{{-0.6, -0.8, 0}, {-0.6, 0.6, 0}, 0.2},
                          {{-0.6, -0.8, 0}, {0.6, -0.8, 0}, 0.2},
                          {{0.6, -0.8, 0}, {0.6, 0.6, 0}, 0.2}},
                         "U");
  }
  /// A body (ball of radius 0.5), a thin long neck (radius 0.08, length 1.1) and a head (ball of radius 0.18).
  static Capsule_union long_neck() {
    return Capsule_union({{{0, -0.6, 0}, {0, -0.6, 0}, 0.5}, {{0, -0.3, 0}, {0, 0.8, 0}, 0.08}, {{0, 0.85, 0}, {0, 0.85, 0}, 0.18}},
                         "neck");
  }

private:
  static double segment_distance(const internal::V3& q, const Capsule& k) {
    const internal::V3 ab = internal::sub(k.b, k.a), aq = internal::sub(q, k.a);
    const double l2 = internal::dot(ab, ab);
    const double t = l2 > 0 ? (std::max)(0.0, (std::min)(1.0, internal::dot(aq, ab) / l2)) : 0.0;
    return internal::norm(internal::sub(aq, internal::mul(t, ab)));
  }
  std::vector<Capsule> m_c;
  std::string m_name;
};

// =====================================================================================
// Modifiers

/// \brief Adds isotropic Gaussian noise N(0, σ²) to every coordinate, with
/// σ = `relative_sigma` × the cloud's bounding-box diagonal (measured before).
/// The distance to the surface then has standard deviation σ (to first order).
/// Normals are left as they were (the true ones).
/// \return σ, in the cloud's units.
/// \throws Invalid_input if `relative_sigma` is negative or not finite.
template <class K>
double add_gaussian_noise(Point_cloud<K>& cloud, double relative_sigma, std::uint64_t seed) {
  internal::require(relative_sigma >= 0 && std::isfinite(relative_sigma),
                    "noise sigma must be >= 0");
  const double sigma = relative_sigma * internal::bounding_box_diagonal(cloud.points);
  Random rng(seed);
  for (auto& p : cloud.points) {
    const double dx = rng.normal(), dy = rng.normal(), dz = rng.normal();
    p = typename K::Point_3(CGAL::to_double(p.x()) + sigma * dx, CGAL::to_double(p.y()) + sigma * dy,
                            CGAL::to_double(p.z()) + sigma * dz);
  }
  return sigma;
}

/// \brief Spikes, as from acquisition errors: round(`fraction`·n) distinct points,
/// chosen at random, are moved along their normal, outwards or inwards at random,
/// by a length uniform in [A/2, A], A = `relative_amplitude` × bounding-box diagonal.
/// \return the indices of the moved points, increasing.
/// \throws Invalid_input if the cloud has no normals, `fraction` is outside [0, 1]
///         or `relative_amplitude` is negative.
template <class K>
std::vector<std::size_t> add_spikes(Point_cloud<K>& cloud, double fraction,
                                    double relative_amplitude, std::uint64_t seed) {
  internal::require(cloud.has_normals(), "add_spikes needs a cloud with normals");
  internal::require(fraction >= 0 && fraction <= 1, "spike fraction must be in [0, 1]");
  internal::require(relative_amplitude >= 0 && std::isfinite(relative_amplitude),
                    "spike amplitude must be >= 0");
  const double amplitude = relative_amplitude * internal::bounding_box_diagonal(cloud.points);
  const std::size_t n = cloud.size(), count = std::size_t(std::llround(fraction * double(n)));
  Random rng(seed);
  std::vector<std::size_t> index(n);
  std::iota(index.begin(), index.end(), std::size_t(0));
  for (std::size_t i = 0; i < count; ++i) std::swap(index[i], index[i + rng.index(n - i)]); // partial Fisher–Yates
  index.resize(count);
  std::sort(index.begin(), index.end());
  for (std::size_t i : index) {
    const internal::V3 nrm = internal::to_v3(cloud.normals[i]);
    const double len = internal::norm(nrm);
    if (!(len > 0)) continue;
    const double sign = rng.uniform() < 0.5 ? -1.0 : 1.0;
    const double shift = sign * amplitude * rng.uniform(0.5, 1.0) / len;
    const internal::V3 q = internal::add(internal::to_v3(cloud.points[i]), internal::mul(shift, nrm));
    cloud.points[i] = typename K::Point_3(q[0], q[1], q[2]);
  }
  return index;
}

/// \brief Irregular sampling (paper Fig. 7): of the points on the positive side of
/// the plane through the bounding-box center normal to `direction`, only every
/// `factor`-th (in cloud order, which is random for sampled shapes) is kept.
/// \return the number of points removed.
/// \throws Invalid_input if `factor` is 0 or `direction` is zero.
template <class K>
std::size_t subsample_half(Point_cloud<K>& cloud, std::size_t factor = 10,
                           const typename K::Vector_3& direction = typename K::Vector_3(0, 0, 1)) {
  internal::require(factor > 0, "subsampling factor must be positive");
  const internal::V3 d = internal::to_v3(direction);
  internal::require(internal::norm(d) > 0, "subsampling direction must be non-zero");
  const internal::V3 c = internal::bounding_box_center(cloud.points);
  std::vector<bool> keep(cloud.size(), true);
  std::size_t seen = 0, removed = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (internal::dot(internal::sub(internal::to_v3(cloud.points[i]), c), d) > 0 && seen++ % factor != 0) {
      keep[i] = false;
      ++removed;
    }
  cloud.keep_if(keep);
  return removed;
}

/// \brief A hole: removes the points whose direction from the bounding-box center
/// is within `angular_radius` (radians) of `direction` — a spherical cap.
/// \return the number of points removed.
/// \throws Invalid_input if `direction` is zero or `angular_radius` is outside [0, π].
template <class K>
std::size_t cut_hole(Point_cloud<K>& cloud, const typename K::Vector_3& direction,
                     double angular_radius) {
  const internal::V3 d = internal::to_v3(direction);
  internal::require(internal::norm(d) > 0, "hole direction must be non-zero");
  internal::require(angular_radius >= 0 && angular_radius <= internal::pi,
                    "hole angular radius must be in [0, pi]");
  const internal::V3 u = internal::normalized(d), c = internal::bounding_box_center(cloud.points);
  const double cos_radius = std::cos(angular_radius);
  std::vector<bool> keep(cloud.size(), true);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const internal::V3 v = internal::sub(internal::to_v3(cloud.points[i]), c);
    const double len = internal::norm(v);
    if (len > 0 && internal::dot(v, u) >= cos_radius * len) {
      keep[i] = false;
      ++removed;
    }
  }
  cloud.keep_if(keep);
  return removed;
}

/// \brief A similarity x ↦ s·R·x + t (R a rotation, s > 0).
template <class K = CGAL::Simple_cartesian<double>>
struct Similarity {
  /// the kernel's point type
  using Point_3 = typename K::Point_3;
  /// the kernel's vector type
  using Vector_3 = typename K::Vector_3;
  std::array<std::array<double, 3>, 3> rotation; ///< row-major, orthonormal, det +1
  /// t
  std::array<double, 3> translation;
  /// s > 0
  double scale;

  /// R·v.
  internal::V3 rotate(const internal::V3& v) const {
    return {internal::dot(rotation[0], v), internal::dot(rotation[1], v), internal::dot(rotation[2], v)};
  }
  /// s·R·p + t.
  Point_3 transform(const Point_3& p) const {
    const internal::V3 q = internal::add(internal::mul(scale, rotate(internal::to_v3(p))), translation);
    return Point_3(q[0], q[1], q[2]);
  }
  /// R·v (normals keep unit length).
  Vector_3 transform(const Vector_3& v) const {
    const internal::V3 q = rotate(internal::to_v3(v));
    return Vector_3(q[0], q[1], q[2]);
  }
  /// Rᵀ·(p − t)/s. The distance from p to the transformed shape is
  /// `scale * shape.distance(inverse(p))`.
  Point_3 inverse(const Point_3& p) const {
    const internal::V3 v = internal::sub(internal::to_v3(p), translation);
    internal::V3 q = {0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) q[j] += rotation[i][j] * v[i] / scale;
    return Point_3(q[0], q[1], q[2]);
  }
};

/// \brief Applies a random similarity to the points (and rotates the normals):
/// rotation uniform over SO(3) (a normalised Gaussian quaternion), translation
/// uniform in [−`max_translation`, `max_translation`]³, scale log-uniform in
/// [`min_scale`, `max_scale`].
/// \return the similarity applied.
/// \throws Invalid_input unless 0 < min_scale ≤ max_scale and max_translation ≥ 0.
template <class K>
Similarity<K> apply_random_similarity(Point_cloud<K>& cloud, std::uint64_t seed,
                                      double max_translation = 10.0, double min_scale = 0.1,
                                      double max_scale = 10.0) {
  internal::require(min_scale > 0 && min_scale <= max_scale && std::isfinite(max_scale),
                    "similarity scale range must satisfy 0 < min_scale <= max_scale");
  internal::require(max_translation >= 0 && std::isfinite(max_translation),
                    "similarity translation bound must be >= 0");
  Random rng(seed);
  double w, x, y, z, len;
  do {
    w = rng.normal(); x = rng.normal(); y = rng.normal(); z = rng.normal();
    len = std::sqrt(w * w + x * x + y * y + z * z);
  } while (!(len > 1e-12));
  w /= len; x /= len; y /= len; z /= len;
  Similarity<K> T;
  T.rotation = {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                 {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                 {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
  for (double& t : T.translation) t = rng.uniform(-max_translation, max_translation);
  T.scale = min_scale * std::exp(rng.uniform() * std::log(max_scale / min_scale));
  for (auto& p : cloud.points) p = T.transform(p);
  for (auto& v : cloud.normals) v = T.transform(v);
  return T;
}

/** @} */
} // namespace synthetic
/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
