// SPDX-License-Identifier: GPL-3.0-or-later
// Writes the seed corpora of the fuzz harnesses, corpus/<harness>/: a few small
// valid inputs per format, each exercising other features (normals, colors,
// binary byte orders, skipped elements, OFF prefixes; model channels, levels,
// fit report, sampled fit report, unknown section). Run by hand after a
// format change:
//   cmake --build build-fuzz --target make_seeds && build-fuzz/bin/make_seeds test/fuzz/corpus
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/bio_haar_transform.h>
#include <CGAL/Spherical_wavelet/model_io.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace {

namespace SW = CGAL::Spherical_wavelet;
namespace fs = std::filesystem;
using K = CGAL::Simple_cartesian<double>;
using Model = SW::Multiresolution_model<K>;

fs::path root;

void put(const std::string& harness, const std::string& name, const std::string& bytes) {
  fs::create_directories(root / harness);
  std::ofstream((root / harness / name).string(), std::ios::binary | std::ios::trunc) << bytes;
  std::printf("%s/%s: %zu bytes\n", harness.c_str(), name.c_str(), bytes.size());
}

/// Appends the bytes of `v`, in little- or big-endian order.
template <class T>
void append(std::string& s, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i) s.push_back(b[big ? sizeof(T) - 1 - i : i]);
}

const double tetra[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

void point_clouds() {
  put("xyz", "tetra.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  put("xyz", "count_comments_normals.xyz",
      "# x y z nx ny nz\n5\n0 0 0 0 0 -1\n1 0 0 1 0 0  # trailing comment\n\n0 1 0 0 1 0\n0 0 1 0 0 1\n"
      "0.25 0.25 0.25 0 0 0\n");
  put("xyz", "bom_crlf_exponents.xyz", "\xEF\xBB\xBF-1.5e-3\t0\t+0\r\n1E0 0 0\r\n0 .5 0\r\n0 0 2.\r\n");

  put("ply", "ascii_normals_colors_faces.ply",
      "ply\nformat ascii 1.0\ncomment four points\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0 0 0 -1 255 0 0\n1 0 0 1 0 0 0 255 0\n0 1 0 0 1 0 0 0 255\n0 0 1 0 0 1 128 128 128\n3 0 1 2\n");
  put("ply", "ascii_elements_before_vertex.ply",
      "ply\nformat ascii 1.0\nobj_info made by make_seeds\nelement camera 1\nproperty double f\n"
      "property list uint8 float k\nelement vertex 4\nproperty int x\nproperty short y\nproperty double z\n"
      "property ushort r\nproperty ushort g\nproperty ushort b\nend_header\n500 2 0.1 0.2\n"
      "0 0 0 65535 0 0\n1 0 0 0 65535 0\n0 1 0 0 0 65535\n0 0 -1 1 2 3\n");
  for (const bool big : {false, true}) {
    std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement face 1\nproperty list uchar uint vertex_indices\nelement vertex 4\n"
                    "property double x\nproperty float y\nproperty char z\nproperty float nx\nproperty float ny\n"
                    "property float nz\nproperty float diffuse_red\nproperty float diffuse_green\n"
                    "property float diffuse_blue\nend_header\n";
    append(s, std::uint8_t(3), big);
    for (std::uint32_t i : {0u, 1u, 2u}) append(s, i, big);
    for (const auto& p : tetra) {
      append(s, p[0], big);
      append(s, float(p[1]), big);
      append(s, std::int8_t(p[2]), big);
      for (float n : {0.f, 0.f, 1.f}) append(s, n, big);
      for (float c : {0.25f, 0.5f, 1.f}) append(s, c, big);
    }
    put("ply", big ? "binary_big_endian.ply" : "binary_little_endian.ply", s);
  }

  put("off", "tetra.off", "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n");
  put("off", "coff_integer_colors.off",
      "COFF\n# colors with alpha\n4 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
      "0 0 1 51 51 51 255\n3 0 1 2\n");
  put("off", "stncoff_decimal_colors.off",
      "STNCOFF\n4 0 0\n0 0 0 0 0 1 0.5 0.5 0.5 1 0 0\n1 0 0 0 0 1 1 1 1 1 0 0\n"
      "0 1 0 0 0 1 0 0 0 1 0 0\n0 0 1 0 0 1 0.25 0.5 1 0 0\n");
  put("off", "homogeneous_counts_on_header.off",
      "# made by hand\n4OFF 4 0 0\n0 0 0 1\n2 0 0 2\n0 3 0 3\n0 0 4 4 # last\n");
  std::string b = "NOFF BINARY\n";
  for (std::int32_t n : {4, 0, 0}) append(b, n, true);
  for (const auto& p : tetra) {
    for (double c : p) append(b, float(c), true);
    for (float n : {0.f, 1.f, 0.f}) append(b, n, true);
  }
  put("off", "noff_binary.off", b);
}

Model model(int J, const std::string& weighting, bool color) {
  const std::size_t n = SW::number_of_facets(J);
  std::vector<K::Point_3> nodes;
  std::map<std::string, std::vector<SW::Channel_value>> ch;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = double(i) / double(n);
    nodes.emplace_back(std::cos(6.3 * t), std::sin(6.3 * t), 2 * t - 1);
    if (color) ch["color"].push_back({t, 1 - t, 0.5});
  }
  Model m = SW::make_multiresolution_model(nodes, weighting, ch);
  m.center = {0, 0, 0};
  m.radius = 1.5;
  m.bbox = {-1, -1, -1, 1, 1, 1};
  m.input_points = 42;
  return m;
}

SW::Fit_report report(int J) {
  SW::Fit_report r;
  r.number_of_points = 42;
  r.bbox_diagonal = 3.4641016151377544;
  for (int j = 0; j <= J; ++j) {
    SW::Level_fit_error e;
    e.level = j;
    e.faces = SW::number_of_facets(j);
    e.mean = 0.1 / (j + 1);
    e.rms = 0.15 / (j + 1);
    e.p99 = 0.3 / (j + 1);
    e.max = 0.5 / (j + 1);
    r.levels.push_back(e);
  }
  return r;
}

std::string model_bytes(const Model& m, const SW::Fit_report* r) {
  const fs::path tmp = fs::temp_directory_path() / "sw_make_seeds.swm";
  SW::write_model(tmp.string(), m, r);
  std::ifstream is(tmp, std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  fs::remove(tmp);
  return s;
}

void models() {
  put("model", "level0_uniform.swm", model_bytes(model(0, "uniform", false), nullptr));
  const SW::Fit_report r0 = report(0), r1 = report(1);
  put("model", "level0_spherical_color_report.swm", model_bytes(model(0, "spherical", true), &r0));
  // A report measured on a sample of the cloud: the extra FRRS section.
  SW::Fit_report sampled = r0;
  sampled.number_of_input_points = 1000;
  put("model", "level0_uniform_sampled_report.swm", model_bytes(model(0, "uniform", false), &sampled));
  // Coarsest level 1: 80 scaling coefficients and no details.
  Model m = model(1, "planar", false);
  m.geometry = SW::analyze(m.level_points(1), m.weights(), 1);
  put("model", "level1_coarsest1_planar_report.swm", model_bytes(m, &r1));
  // An unknown section, which the reader skips (but checksums).
  std::string s = model_bytes(model(0, "exact", false), nullptr);
  s.resize(s.size() - 8); // the section count and the checksum
  append(s, std::uint32_t(1), false);
  s += "XTRA";
  append(s, std::uint64_t(3), false);
  s += "abc";
  append(s, SW::internal::model_io::crc32(s.data(), s.size()), false);
  put("model", "level0_exact_unknown_section.swm", s);
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds CORPUS_DIR\n");
    return 2;
  }
  root = argv[1];
  point_clouds();
  models();
  return 0;
}
