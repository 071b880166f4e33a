// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file bench_genus.cpp
/// \brief `estimate_genus` on the vertex clouds of CGAL's closed, one-component
/// meshes (true genus from the mesh, 2 − 2g = V − E + F), clean and with Gaussian
/// noise σ = 0.5 % of the bounding-box diagonal (fixed seed), and on
/// `points_3/kitten.xyz` (genus 1). One markdown row a cloud, then a summary.
/// Not a timing benchmark: one run a row, wall-clock times indicative only.
///
/// `bench_genus [--data DIR] [--min-vertices N]`: DIR holds `meshes/` and `points_3/`
/// (or `data/meshes`, ...); default `$SW_DATA_DIR`, else `data/` in the build
/// directory. Exits 0 ("skipped") when no mesh is found.
#include <CGAL/Spherical_wavelet/estimate_genus.h>
#include <CGAL/Spherical_wavelet/read_point_cloud.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace fs = std::filesystem;
using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

/// The genus of a closed, one-component mesh, or −1 when it is not one.
int mesh_genus(Mesh& m) {
  if (m.is_empty() || !CGAL::is_closed(m)) return -1;
  auto fcc = m.add_property_map<Mesh::Face_index, std::size_t>("f:cc", 0).first;
  if (PMP::connected_components(m, fcc) != 1) return -1;
  const long long chi = (long long)m.number_of_vertices() - (long long)m.number_of_edges() + (long long)m.number_of_faces();
  return chi % 2 == 0 ? int((2 - chi) / 2) : -1;
}

std::string find_dir(const std::vector<std::string>& roots, const std::string& sub) {
  for (const auto& r : roots)
    for (const std::string& d : {r + "/" + sub, r + "/data/" + sub})
      if (fs::is_directory(d)) return d;
  return {};
}

struct Tally {
  int rows = 0, right = 0, too_many = 0, too_few = 0, unknown = 0;
};

/// Estimates the genus of `pts`, tallies it against `truth`, returns the table cell.
std::string cell(int truth, const std::vector<K::Point_3>& pts, Tally& tally, double& seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  const SW::Genus_estimate g = SW::estimate_genus(pts);
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++tally.rows;
  if (g.genus < 0) {
    ++tally.unknown;
    return "–";
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "%d (%.3g)%s", g.genus, g.radius,
                g.genus == truth ? "" : g.genus > truth ? ", too many" : ", too few");
  if (g.genus == truth) ++tally.right;
  else if (g.genus > truth) ++tally.too_many;
  else ++tally.too_few;
  return buf;
}

/// One row: the clean cloud and the same with noise σ = 0.5 % of the diagonal.
void row(const std::string& name, int truth, SW::Point_cloud<K> c, Tally& clean, Tally& noisy) {
  double seconds = 0;
  const std::string a = cell(truth, c.points, clean, seconds);
  SW::synthetic::add_gaussian_noise(c, 0.005, 1);
  const std::string b = cell(truth, c.points, noisy, seconds);
  std::printf("| %s | %zu | %d | %s | %s | %.2f |\n", name.c_str(), c.points.size(), truth, a.c_str(), b.c_str(),
              seconds / 2);
}

} // namespace

int main(int argc, char** argv) {
  std::string data;
  std::size_t min_vertices = 500;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--data" || a == "--min-vertices") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--data") data = v;
      else {
        char* end = nullptr;
        const long n = std::strtol(v.c_str(), &end, 10);
        if (!end || *end || n < 4) {
          std::fprintf(stderr, "bench_genus: --min-vertices expects an integer >= 4, not '%s'\n", v.c_str());
          return 2;
        }
        min_vertices = std::size_t(n);
      }
    } else {
      std::fprintf(stderr, "usage: bench_genus [--data DIR] [--min-vertices N]\n");
      return 2;
    }
  }
  std::vector<std::string> roots;
  if (!data.empty()) roots.push_back(data);
  else {
    if (const char* e = std::getenv("SW_DATA_DIR")) roots.push_back(e);
    roots.push_back(SW_BENCH_DEFAULT_DATA);
  }
  const std::string meshes = find_dir(roots, "meshes");
  if (meshes.empty()) {
    std::printf("bench_genus: skipped: no meshes/ under the data roots (CGAL's data set: --data DIR or SW_DATA_DIR)\n");
    return 0;
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(meshes))
    if (e.path().extension() == ".off") files.push_back(e.path());
  std::sort(files.begin(), files.end());

  std::printf("| cloud | points | true genus | clean: estimate (radius) | noisy: estimate (radius) | s |\n");
  std::printf("|---|---:|---:|---|---|---:|\n");
  Tally clean, noisy;
  for (const auto& f : files) {
    Mesh m;
    if (!CGAL::IO::read_OFF(f.string(), m) || m.number_of_vertices() < min_vertices) continue;
    const int truth = mesh_genus(m);
    if (truth < 0) continue;
    SW::Point_cloud<K> c;
    c.points.assign(m.points().begin(), m.points().end());
    try {
      row(f.stem().string(), truth, c, clean, noisy);
    } catch (const std::exception& e) {
      std::printf("| %s | %zu | %d | refused: %s | | |\n", f.stem().string().c_str(), c.points.size(), truth, e.what());
    }
  }
  const std::string points = find_dir(roots, "points_3");
  if (!points.empty() && fs::exists(points + "/kitten.xyz"))
    row("kitten (points_3)", 1, SW::read_point_cloud<K>(points + "/kitten.xyz"), clean, noisy);
  for (const auto& [name, t] : {std::make_pair("clean", clean), std::make_pair("noisy", noisy)})
    std::printf("\n%s: %d clouds: %d right, %d with handles they do not have, %d with too few, %d not read\n", name,
                t.rows, t.right, t.too_many, t.too_few, t.unknown);
  return 0;
}
