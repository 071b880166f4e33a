// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file estimate_genus.h
/// \ingroup PkgSphericalWaveletFitting
/// \brief The genus of the surface a point cloud samples, read from voxels:
/// the handles a genus-0 dome must span (doc/fitting.md §4).
///
/// \code
///   Genus_estimate g = estimate_genus(points);
///   if (g.genus > 0) std::cout << g.genus << " handle(s) at scale " << g.voxel_size << "\n";
/// \endcode
///
/// The union of balls of radius r around the points is a thickened copy of the
/// sampled surface once r closes the gaps of the sampling, as long as r stays below
/// the half-width of the object's holes. It is read on a grid (about 1.5·√n cells
/// along the longest side, at most `maximum_grid_cells`): a cell belongs to it when
/// its distance to a cell holding a point (exact Euclidean distance transform) is at
/// most r; its largest 26-connected component X is kept. The empty cells, 6-connected
/// (the complement of X's closed cubes), split into the outside O and enclosed
/// regions. For a closed shell of genus g, O and the largest enclosed region I both
/// have b1 = g (Alexander duality), each computed from its Euler characteristic
/// (cells − shared faces + shared edges − shared corners). r grows from one cell by
/// √2 to the first radius that encloses a region: there, if the two sides agree,
/// their b1 is the answer; if not (a noisy, thick shell, or parts fused on one side
/// only), the reading is ambiguous, larger radii would only fuse more, and genus is −1.
///
/// What it cannot tell apart: a real handle from two parts of the object closer
/// than 2r (fingers of a fist touching the palm would count as handles). No closed
/// shell at all (large regions without samples, or sparse CAD-like vertex sets) or
/// an ambiguous one gives genus −1: nothing is claimed.
/// Cost: O(n) to bin the points plus O(cells) a radius.
#ifndef CGAL_SPHERICAL_WAVELET_ESTIMATE_GENUS_H
#define CGAL_SPHERICAL_WAVELET_ESTIMATE_GENUS_H

#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/parameters.h>
#include <CGAL/Spherical_wavelet/validate_point_cloud.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletFitting
 *  @{ */

/// Default of `estimate_genus()`'s `maximum_grid_cells`.
constexpr int default_genus_grid_cells = 128;

/// \brief What `estimate_genus()` found.
struct Genus_estimate {
  /// Handles of the closed shell (0 for a sphere-like object); −1 when no radius
  /// gave a closed shell, or the first one was ambiguous (nothing is claimed).
  int genus = -1;
  /// Edge of the grid's cells, in the cloud's units (0 if no shell was closed).
  double voxel_size = 0;
  /// Radius of the balls around the points whose union was read, in the cloud's
  /// units: parts of the object closer than twice this look joined (0 if none).
  double radius = 0;
};

namespace internal {

/// What `voxel_topology()` reads of one grid.
struct Voxel_topology {
  long long b2 = 0;
  long long b1_outside = -1, b1_inside = -1; ///< b1 of the outside and of the largest enclosed region
  std::size_t inside_cells = 0;              ///< cells of the largest enclosed region
};

/// An occupancy grid with one empty layer around it: cell (i, j, k) at
/// i + nx·(j + ny·k).
struct Voxel_grid {
  int nx = 0, ny = 0, nz = 0;
  std::vector<std::uint8_t> cell; // 1 = holds a point
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * std::size_t(k));
  }
};

/// Labels the connected components of the cells s with `member(s)`: `label[s]` =
/// 1 + component (0 for the others), neighbors given by
/// `for_each_neighbor(s, f)`; returns each component's size. Iterative (an
/// explicit stack): no recursion depth grows with the grid.
template <class Member, class Neighbors>
std::vector<std::size_t> label_components(std::size_t cells, std::vector<std::uint32_t>& label, Member member,
                                          Neighbors for_each_neighbor) {
  label.assign(cells, 0);
  std::vector<std::size_t> stack, size;
  for (std::size_t s = 0; s < cells; ++s) {
    if (!member(s) || label[s]) continue;
    const std::uint32_t c = std::uint32_t(size.size() + 1);
    std::size_t n = 0;
    label[s] = c;
    stack.push_back(s);
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      ++n;
      for_each_neighbor(v, [&](std::size_t w) {
        if (member(w) && !label[w]) {
          label[w] = c;
          stack.push_back(w);
        }
      });
    }
    size.push_back(n);
  }
  return size;
}

/// Keeps the largest 26-connected component of the occupied cells; returns the
/// number of components there were.
inline long long keep_largest_component(Voxel_grid& g, std::vector<std::uint32_t>& label) {
  const long long sy = g.nx, sz = (long long)g.nx * g.ny;
  const std::vector<std::size_t> size = label_components(
      g.cell.size(), label, [&](std::size_t s) { return g.cell[s] != 0; },
      [&](std::size_t v, const auto& f) {
        // the empty layer around the grid keeps every occupied cell's neighbors inside
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) f(std::size_t((long long)v + dx + dy * sy + dz * sz));
      });
  if (size.size() > 1) {
    const std::uint32_t keep = std::uint32_t(std::max_element(size.begin(), size.end()) - size.begin() + 1);
    for (std::size_t s = 0; s < g.cell.size(); ++s)
      if (g.cell[s] && label[s] != keep) g.cell[s] = 0;
  }
  return (long long)size.size();
}

/// Labels the components of the empty cells, 6-connected (the cells' closed cubes
/// touch across a shared face, edge or corner, so the gaps between them do not
/// connect): `label[s]` = 1 + component, 0 for an occupied cell; component 0 holds
/// cell 0 (the outside, thanks to the empty layer). Returns each component's size.
inline std::vector<std::size_t> label_empty_components(const Voxel_grid& g, std::vector<std::uint32_t>& label) {
  const std::size_t sy = std::size_t(g.nx), ny = std::size_t(g.ny), sz = sy * ny, nz = std::size_t(g.nz);
  return label_components(
      g.cell.size(), label, [&](std::size_t s) { return g.cell[s] == 0; },
      [&](std::size_t v, const auto& f) {
        const std::size_t i = v % sy, j = (v / sy) % ny, k = v / sz;
        if (i > 0) f(v - 1);
        if (i + 1 < sy) f(v + 1);
        if (j > 0) f(v - sy);
        if (j + 1 < ny) f(v + sy);
        if (k > 0) f(v - sz);
        if (k + 1 < nz) f(v + sz);
      });
}

/// Euler characteristic of the open region made of the empty cells labelled `c`:
/// the dual complex whose vertices are those cells, edges their shared faces, faces
/// their shared edges (4 cells) and cubes their shared corners (8 cells).
inline long long region_euler_characteristic(const Voxel_grid& g, const std::vector<std::uint32_t>& label,
                                             std::uint32_t c) {
  long long chi = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        auto in = [&](int a, int b, int d) {
          return a < g.nx && b < g.ny && d < g.nz && label[g.index(a, b, d)] == c;
        };
        if (!in(i, j, k)) continue;
        ++chi;                                             // the cell
        const bool x = in(i + 1, j, k), y = in(i, j + 1, k), z = in(i, j, k + 1);
        chi -= int(x) + int(y) + int(z);                   // shared faces towards +x, +y, +z
        const bool xy = x && y && in(i + 1, j + 1, k), xz = x && z && in(i + 1, j, k + 1),
                   yz = y && z && in(i, j + 1, k + 1);
        chi += int(xy) + int(xz) + int(yz);                // shared edges (4 cells)
        if (xy && xz && yz && in(i + 1, j + 1, k + 1)) --chi; // shared corner (8 cells)
      }
  return chi;
}

/// Smallest enclosed region taken for the inside of a closed shell, in cells:
/// smaller ones are cavities of a thick, noisy shell.
constexpr std::size_t minimum_inside_cells = 64;

/// Topology of the largest component X of the occupied cells of `g` (modified: the
/// other components are emptied): b2 = enclosed empty components; b1 of the outside
/// region O and of the largest enclosed region I when I has at least
/// `minimum_inside_cells` cells. For a closed shell of genus g, b1(O) = b1(I) = g
/// (Alexander duality), while loops of a noisy, thick shell that link only one side,
/// and parts fused across a gap on one side, make them differ. `label` is scratch.
inline Voxel_topology voxel_topology(Voxel_grid& g, std::vector<std::uint32_t>& label) {
  Voxel_topology r;
  if (keep_largest_component(g, label) == 0) return r;
  const std::vector<std::size_t> size = label_empty_components(g, label);
  r.b2 = (long long)size.size() - 1;
  if (size.size() > 1) {
    const std::uint32_t inner = std::uint32_t(std::max_element(size.begin() + 1, size.end()) - size.begin() + 1);
    r.inside_cells = size[inner - 1];
    if (r.inside_cells >= minimum_inside_cells) {
      // O: a box minus a solid holding X, b0 = 1, b2 = 1; I: b0 = 1, b2 = 0 (X,
      // connected, surrounds it)
      r.b1_outside = 2 - region_euler_characteristic(g, label, 1);
      r.b1_inside = 1 - region_euler_characteristic(g, label, inner);
    }
  }
  return r;
}

constexpr float edt_infinity = 1e30f;

/// 1-D squared distance transform of f (n values) into d (Felzenszwalb and
/// Huttenlocher 2012, lower envelope of parabolas); v, z are scratch.
inline void edt_1d(const float* f, int n, float* d, int* v, float* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -edt_infinity;
  z[1] = edt_infinity;
  for (int q = 1; q < n; ++q) {
    if (f[q] >= edt_infinity) continue;
    for (;;) {
      const int p = v[k];
      if (f[p] >= edt_infinity) { // an empty envelope so far: q replaces it
        v[k] = q;
        z[k] = -edt_infinity;
        z[k + 1] = edt_infinity;
        break;
      }
      const float s = ((f[q] + float(q) * float(q)) - (f[p] + float(p) * float(p))) / (2.0f * float(q - p));
      if (s <= z[k] && k > 0) {
        --k;
        continue;
      }
      ++k;
      v[k] = q;
      z[k] = s;
      z[k + 1] = edt_infinity;
      break;
    }
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < float(q)) ++k;
    const int p = v[k];
    d[q] = f[p] >= edt_infinity ? edt_infinity : float(q - p) * float(q - p) + f[p];
  }
}

/// Squared Euclidean distance transform, in cells, of a grid whose cells are 0
/// (a point) or `edt_infinity`, in place: x, then y, then z lines.
inline void squared_distance_transform(std::vector<float>& g, int nx, int ny, int nz) {
  const int m = std::max({nx, ny, nz});
  const std::size_t ms = static_cast<std::size_t>(m);
  std::vector<float> f(ms), d(ms), z(ms + 1);
  std::vector<int> v(ms);
  const std::size_t sx = 1, sy = std::size_t(nx), sz = std::size_t(nx) * std::size_t(ny);
  auto pass = [&](int len, std::size_t stride, int na, std::size_t sa, int nb, std::size_t sb) {
    for (int b = 0; b < nb; ++b)
      for (int a = 0; a < na; ++a) {
        const std::size_t o = std::size_t(a) * sa + std::size_t(b) * sb;
        for (int q = 0; q < len; ++q) f[std::size_t(q)] = g[o + std::size_t(q) * stride];
        edt_1d(f.data(), len, d.data(), v.data(), z.data());
        for (int q = 0; q < len; ++q) g[o + std::size_t(q) * stride] = d[std::size_t(q)];
      }
  };
  pass(nx, sx, ny, sy, nz, sz);
  pass(ny, sy, nx, sx, nz, sz);
  pass(nz, sz, nx, sx, ny, sy);
}

} // namespace internal

/// \brief Estimates the genus of the closed surface a point cloud samples (the
/// handles a genus-0 fit spans), from the topology of the union of balls around its
/// points, read at the smallest radius where they form a closed shell (file comment).
///
/// \tparam PointRange a range of CGAL `Point_3`.
/// \param points the cloud: as `validate_point_cloud()` accepts it (repeats allowed).
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{maximum_grid_cells}
///     \cgalParamDescription{cells of the grid along the bounding box's longest side, at most,
///       in 16..256 (9 bytes a cell with a margin of up to 16 cells a side: at most 220 MB
///       at 256, 38 MB at 128)}
///     \cgalParamType{`int`}
///     \cgalParamDefault{`default_genus_grid_cells` (128)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the genus (≥ 0) and the radius, or genus −1 when no radius gave a closed
///          shell or the first one was ambiguous.
/// \throws Invalid_input on a cloud `validate_point_cloud()` refuses, or
///         `maximum_grid_cells` outside 16..256.
template <class PointRange, class NamedParameters = parameters::Default_named_parameters>
Genus_estimate estimate_genus(const PointRange& points,
                              const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const int max_cells = choose_parameter(get_parameter(np, internal_np::maximum_grid_cells), default_genus_grid_cells);
  if (max_cells < 16 || max_cells > 256)
    throw Invalid_input("estimate_genus: maximum_grid_cells " + std::to_string(max_cells) + " is not in 16..256");
  validate_point_cloud(points);

  std::array<double, 3> lo{}, hi{};
  bool first = true;
  std::size_t n_points = 0;
  for (const auto& q : points) {
    const std::array<double, 3> a{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
    if (first) lo = hi = a;
    first = false;
    for (std::size_t d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], a[d]);
      hi[d] = std::max(hi[d], a[d]);
    }
    ++n_points;
  }
  const double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  // about 1.5·√n cells along the longest side: a sampled surface then has about as
  // many cells as points, so that a radius of a few cells closes it
  const int cells = int(std::clamp(1.5 * std::sqrt(double(n_points)), 16.0, double(max_cells)));
  const double h = side / cells;
  // a margin of the largest radius tried around the box, so that balls stay inside
  const int max_radius = std::clamp(cells / 4, 2, 16);
  internal::Voxel_grid g;
  int n[3];
  for (std::size_t d = 0; d < 3; ++d) n[d] = int(std::floor((hi[d] - lo[d]) / h)) + 1;
  g.nx = n[0] + 2 * max_radius + 2;
  g.ny = n[1] + 2 * max_radius + 2;
  g.nz = n[2] + 2 * max_radius + 2;
  std::vector<float> dist2(std::size_t(g.nx) * std::size_t(g.ny) * std::size_t(g.nz), internal::edt_infinity);
  for (const auto& q : points) {
    const std::array<double, 3> a{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
    int c[3];
    for (std::size_t d = 0; d < 3; ++d) c[d] = std::min(n[d] - 1, int(std::floor((a[d] - lo[d]) / h))) + max_radius + 1;
    dist2[g.index(c[0], c[1], c[2])] = 0;
  }
  internal::squared_distance_transform(dist2, g.nx, g.ny, g.nz);

  Genus_estimate r;
  std::vector<std::uint32_t> label;
  // radii in cells: 1, √2, 2, 2√2, ... 16
  for (double radius = 1.0; radius <= max_radius + 1e-9; radius *= std::sqrt(2.0)) {
    const float limit = float(radius * radius) + 1e-3f;
    g.cell.resize(dist2.size());
    for (std::size_t s = 0; s < dist2.size(); ++s) g.cell[s] = dist2[s] <= limit ? 1 : 0;
    const internal::Voxel_topology t = internal::voxel_topology(g, label);
    if (t.b1_outside < 0) continue; // not closed yet
    // the first closed shell: its two sides must agree, or the reading is ambiguous
    // (a thick, noisy shell or parts fused on one side) and larger radii only fuse more
    if (t.b1_outside == t.b1_inside) {
      r.genus = int(t.b1_outside);
      r.voxel_size = h;
      r.radius = radius * h;
    }
    return r;
  }
  return r;
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
