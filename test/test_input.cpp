// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// Tests of read_point_cloud.h, validate_point_cloud.h and synthetic_shapes.h.
#include <CGAL/Spherical_wavelet/internal/platform.h>
#include <CGAL/Spherical_wavelet/read_point_cloud.h>
#include <CGAL/Spherical_wavelet/synthetic_shapes.h>
#include <CGAL/Spherical_wavelet/validate_point_cloud.h>

#include <CGAL/bounding_box.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>


namespace fs = std::filesystem;
namespace SW = CGAL::Spherical_wavelet;
namespace SY = CGAL::Spherical_wavelet::synthetic;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Vector = K::Vector_3;

namespace {

// ---------------------------------------------------------------- helpers

// Runs f, expects exception E whose message contains every one of `parts`.
template <class E, class F>
void expect_error(F f, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const E& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << "message is not one line: " << what;
    for (const char* part : parts) EXPECT_NE(what.find(part), std::string::npos) << what << "  [missing: " << part << "]";
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

std::vector<Point> tetrahedron() { return {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)}; }

class Temp_dir {
public:
  Temp_dir() : m_path(fs::temp_directory_path() / ("sw_test_input_" + std::to_string(CGAL::Spherical_wavelet::internal::process_id()))) {
    fs::create_directories(m_path);
  }
  ~Temp_dir() {
    std::error_code ec;
    fs::remove_all(m_path, ec);
  }
  std::string file(const std::string& name, const std::string& content) const {
    const std::string p = (m_path / name).string();
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }
  std::string path(const std::string& name) const { return (m_path / name).string(); }

private:
  fs::path m_path;
};

const Temp_dir& tmp() {
  static Temp_dir dir;
  return dir;
}

template <class T> void put_le(std::string& out, T v) { // this machine is little-endian (x86-64)
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

// Binary PLY: double x y z, float nx ny nz, uchar red green blue.
std::string binary_ply(const std::vector<std::array<double, 3>>& p) {
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(p.size()) +
                  "\nproperty double x\nproperty double y\nproperty double z\n"
                  "property float nx\nproperty float ny\nproperty float nz\n"
                  "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (double c : p[i]) put_le(s, c);
    put_le(s, 0.f); put_le(s, 0.f); put_le(s, 1.f);
    put_le(s, std::uint8_t(10 * i)); put_le(s, std::uint8_t(255)); put_le(s, std::uint8_t(0));
  }
  return s;
}

const char* const tetra_xyz = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";

// ---------------------------------------------------------------- validation

TEST(Validate, AcceptsTetrahedronAndDuplicates) {
  EXPECT_NO_THROW(SW::validate_point_cloud(tetrahedron()));
  auto p = tetrahedron();
  p.insert(p.end(), {Point(1, 0, 0), Point(1, 0, 0), Point(0, 0, 0)});
  EXPECT_NO_THROW(SW::validate_point_cloud(p));
}

TEST(Validate, Empty) {
  expect_error<SW::Invalid_input>([] { SW::validate_point_cloud(std::vector<Point>()); }, {"empty"});
}

TEST(Validate, NonFiniteNamesThePoint) {
  auto p = tetrahedron();
  p.push_back(Point(0, std::numeric_limits<double>::quiet_NaN(), 0));
  expect_error<SW::Invalid_input>([&] { SW::validate_point_cloud(p); }, {"point 4", "non-finite"});
  p[4] = Point(0, 0, std::numeric_limits<double>::infinity());
  p[1] = Point(-std::numeric_limits<double>::infinity(), 0, 0);
  expect_error<SW::Invalid_input>([&] { SW::validate_point_cloud(p); }, {"point 1 ", "non-finite"});
}

TEST(Validate, FewerThanFourDistinct) {
  std::vector<Point> p = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 1, 0), Point(1, 0, 0)};
  expect_error<SW::Invalid_input>([&] { SW::validate_point_cloud(p); }, {"only 3 distinct", "at least 4"});
}

TEST(Validate, Coincident) {
  std::vector<Point> p(10, Point(1, 2, 3));
  expect_error<SW::Invalid_input>([&] { SW::validate_point_cloud(p); }, {"all 10 points coincide", "(1, 2, 3)"});
}

TEST(Validate, Collinear) {
  std::vector<Point> p;
  for (int i = 0; i < 50; ++i) p.push_back(Point(0.1 * i, 0.3 * i + 1, -0.7 * i));
  expect_error<SW::Invalid_input>([&] { SW::validate_point_cloud(p); }, {"collinear"});
}

TEST(Validate, CoplanarTiltedAndFarFromOrigin) {
  // Points of the plane x + 2y + 3z = 1000 (not axis-aligned), far from the origin.
  std::vector<Point> p;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const double x = 0.37 * i, y = 0.21 * j;
      p.push_back(Point(x, y, (1000 - x - 2 * y) / 3));
    }
  expect_error<SW::Invalid_input>([&] { SW::validate_point_cloud(p); }, {"coplanar"});
}

TEST(Validate, ThinButSolidIsAccepted) {
  // A box 1e-4 thick: well above the 1e-6 flatness tolerance.
  SY::Box<K> box(1, 1, 1e-4);
  EXPECT_NO_THROW(SW::validate_point_cloud(box.sample(2000, 1).points));
  // ... and rejected with a stricter tolerance.
  expect_error<SW::Invalid_input>([&] { SW::validate_point_cloud(box.sample(2000, 1).points, 1e-3); },
                                  {"coplanar"});
}

TEST(Validate, FarFromOriginIsNotMistakenForFlat) {
  std::vector<Point> p;
  for (const Point& q : tetrahedron()) p.push_back(Point(q.x() + 1e6, q.y() - 1e6, q.z() + 1e6));
  EXPECT_NO_THROW(SW::validate_point_cloud(p));
}

TEST(Validate, AbsurdScale) {
  auto big = tetrahedron();
  for (auto& q : big) q = Point(q.x() * 1e200, q.y(), q.z());
  expect_error<SW::Invalid_input>([&] { SW::validate_point_cloud(big); }, {"magnitude", "rescale"});
  auto tiny = tetrahedron();
  for (auto& q : tiny) q = Point(q.x() * 1e-160, q.y() * 1e-160, q.z() * 1e-160);
  expect_error<SW::Invalid_input>([&] { SW::validate_point_cloud(tiny); }, {"too small", "rescale"});
  // Just inside the limits: fine.
  auto ok = tetrahedron();
  for (auto& q : ok) q = Point(q.x() * 1e-140, q.y() * 1e-140, q.z() * 1e-140);
  EXPECT_NO_THROW(SW::validate_point_cloud(ok));
}

// ---------------------------------------------------------------- file errors

TEST(Read, MissingFile) {
  const std::string f = tmp().path("does_not_exist.xyz");
  expect_error<SW::File_error>([&] { SW::read_point_cloud(f); }, {"does_not_exist.xyz", "no such file"});
}

TEST(Read, DirectoryIsNotAFile) {
  const std::string d = tmp().path("a_directory.xyz");
  fs::create_directories(d);
  expect_error<SW::File_error>([&] { SW::read_point_cloud(d); }, {"not a regular file"});
}

TEST(Read, UnknownExtensionListsAcceptedOnes) {
  const std::string f = tmp().file("cloud.stl", tetra_xyz);
  expect_error<SW::File_error>([&] { SW::read_point_cloud(f); }, {"'.stl'", ".xyz, .pwn, .ply, .off"});
  const std::string g = tmp().file("cloud", tetra_xyz);
  expect_error<SW::File_error>([&] { SW::read_point_cloud(g); }, {"no extension", ".xyz"});
  try {
    SW::read_point_cloud(f);
  } catch (const SW::Corrupt_file&) {
    ADD_FAILURE() << "an unknown extension is not a corrupt file";
  } catch (const SW::File_error&) {
  }
}

TEST(Read, GarbageIsCorrupt) {
  for (const char* name : {"garbage.xyz", "garbage.pwn", "garbage.off", "garbage.ply"})
    expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file(name, "hello world\nthis is not a cloud\n")); },
                                   {name, "not a valid"});
  // The reason is given, on the same line.
  expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file("bad_line.xyz", "0 0 0\n1 0 0\n0 1 x\n")); },
                                 {"XYZ", "line 3"});
}

TEST(Read, TruncatedFilesAreCorrupt) {
  expect_error<SW::Corrupt_file>(
      [&] { SW::read_point_cloud(tmp().file("short.off", "OFF\n5 0 0\n0 0 0\n1 0 0\n0 1 0\n")); }, {"OFF"});
  std::string ply = binary_ply({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  ply.resize(ply.size() - 10);
  expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file("short.ply", ply)); }, {"PLY"});
}

TEST(Read, EmptyFiles) {
  expect_error<SW::Invalid_input>([&] { SW::read_point_cloud(tmp().file("empty.xyz", "")); }, {"empty.xyz", "empty"});
  expect_error<SW::Invalid_input>([&] { SW::read_point_cloud(tmp().file("comments.xyz", "# nothing\n\n")); }, {"empty"});
  expect_error<SW::Invalid_input>(
      [&] { SW::read_point_cloud(tmp().file("empty_header.ply", binary_ply({}))); }, {"empty"});
  expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file("empty.off", "")); }, {"OFF"});
}

TEST(Read, NaNInBinaryPly) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string f = tmp().file("nan.ply", binary_ply({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {nan, 0, 0}}));
  expect_error<SW::Invalid_input>([&] { SW::read_point_cloud(f); }, {"nan.ply", "point 4", "non-finite"});
}

TEST(Read, DegenerateFiles) {
  expect_error<SW::Invalid_input>([&] { SW::read_point_cloud(tmp().file("three.xyz", "0 0 0\n1 0 0\n0 1 0\n")); },
                                  {"three.xyz", "only 3 distinct"});
  expect_error<SW::Invalid_input>([&] { SW::read_point_cloud(tmp().file("same.xyz", "1 1 1\n1 1 1\n1 1 1\n1 1 1\n1 1 1\n")); },
                                  {"coincide"});
  expect_error<SW::Invalid_input>([&] { SW::read_point_cloud(tmp().file("line.xyz", "0 0 0\n1 1 1\n2 2 2\n3 3 3\n-4 -4 -4\n")); },
                                  {"collinear"});
  expect_error<SW::Invalid_input>(
      [&] { SW::read_point_cloud(tmp().file("plane.off", "OFF\n5 0 0\n0 0 2\n1 0 2\n0 1 2\n1 1 2\n0.5 0.3 2\n")); },
      {"plane.off", "coplanar"});
  const auto c = SW::read_point_cloud(tmp().file("dups.xyz", std::string(tetra_xyz) + tetra_xyz + "0 0 0\n"));
  EXPECT_EQ(c.size(), 9u);
}

// ---------------------------------------------------------------- formats

TEST(Read, XyzWithAndWithoutNormals) {
  auto c = SW::read_point_cloud(tmp().file("plain.xyz", tetra_xyz));
  ASSERT_EQ(c.size(), 4u);
  EXPECT_FALSE(c.has_normals());
  EXPECT_FALSE(c.has_colors());
  EXPECT_EQ(c.points[3], Point(0, 0, 1));
  c = SW::read_point_cloud(tmp().file("normals.pwn", "0 0 0 -1 0 0\n1 0 0 1 0 0\n0 1 0 0 1 0\n0 0 1 0 0 1\n"));
  ASSERT_EQ(c.normals.size(), 4u);
  EXPECT_EQ(c.normals[0], Vector(-1, 0, 0));
  EXPECT_EQ(c.normals[2], Vector(0, 1, 0));
  // Upper-case extension, comment lines, a leading count line.
  c = SW::read_point_cloud(tmp().file("upper.XYZ", std::string("4\n# a comment\n") + tetra_xyz));
  EXPECT_EQ(c.size(), 4u);
}

TEST(Read, AsciiPlyWithNormalsAndColors) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "property float nx\nproperty float ny\nproperty float nz\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty int label\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 0 0 -1 255 0 0 7\n1 0 0 1 0 0 0 255 0 7\n0 1 0 0 1 0 0 0 255 7\n0 0 1 0 0 1 51 102 153 7\n3 0 1 2\n";
  const auto c = SW::read_point_cloud(tmp().file("colors.ply", ply));
  ASSERT_EQ(c.size(), 4u);
  ASSERT_EQ(c.normals.size(), 4u);
  ASSERT_EQ(c.colors.size(), 4u);
  EXPECT_EQ(c.points[1], Point(1, 0, 0));
  EXPECT_EQ(c.normals[0], Vector(0, 0, -1));
  EXPECT_DOUBLE_EQ(c.colors[0][0], 1.0);
  EXPECT_DOUBLE_EQ(c.colors[1][1], 1.0);
  EXPECT_DOUBLE_EQ(c.colors[3][0], 0.2);
  EXPECT_DOUBLE_EQ(c.colors[3][1], 0.4);
  EXPECT_DOUBLE_EQ(c.colors[3][2], 0.6);
}

TEST(Read, BinaryPlyAndFloatColors) {
  auto c = SW::read_point_cloud(tmp().file("binary.ply", binary_ply({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.25, 0.5, 0.125}})));
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c.points[4], Point(0.25, 0.5, 0.125)); // doubles kept exactly
  ASSERT_EQ(c.normals.size(), 5u);
  EXPECT_EQ(c.normals[2], Vector(0, 0, 1));
  ASSERT_EQ(c.colors.size(), 5u);
  EXPECT_DOUBLE_EQ(c.colors[3][0], 30 / 255.0);
  EXPECT_DOUBLE_EQ(c.colors[3][1], 1.0);
  // Float color channels named r g b are taken as [0,1].
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
                          "property double z\nproperty float r\nproperty float g\nproperty float b\nend_header\n"
                          "0 0 0 0.5 0.25 1\n1 0 0 0 0 0\n0 1 0 1 1 1\n0 0 1 0.1 0.2 0.3\n";
  c = SW::read_point_cloud(tmp().file("float_colors.ply", ply));
  ASSERT_EQ(c.colors.size(), 4u);
  EXPECT_FLOAT_EQ(float(c.colors[0][0]), 0.5f);
  EXPECT_FLOAT_EQ(float(c.colors[0][1]), 0.25f);
  EXPECT_FALSE(c.has_normals());
}

TEST(Read, OffVariants) {
  // A triangle mesh: its vertices.
  auto c = SW::read_point_cloud(tmp().file("tetra.off", std::string("OFF\n4 4 6\n") + tetra_xyz +
                                                            "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
  EXPECT_EQ(c.size(), 4u);
  EXPECT_FALSE(c.has_normals());
  EXPECT_FALSE(c.has_colors());
  // Vertices only, no final newline.
  c = SW::read_point_cloud(tmp().file("points.off", "OFF\n4 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1"));
  EXPECT_EQ(c.size(), 4u);
  // NOFF: normals.
  c = SW::read_point_cloud(tmp().file("normals.off", "NOFF\n4 0 0\n0 0 0 -1 0 0\n1 0 0 1 0 0\n0 1 0 0 1 0\n0 0 1 0 0 1\n"));
  ASSERT_EQ(c.normals.size(), 4u);
  EXPECT_EQ(c.normals[0], Vector(-1, 0, 0));
  // COFF: colors (integers 0..255).
  c = SW::read_point_cloud(tmp().file("colors.off", "COFF\n4 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                                                     "0 1 0 0 0 255 255\n0 0 1 51 51 51 255\n3 0 1 2\n"));
  ASSERT_EQ(c.colors.size(), 4u);
  EXPECT_DOUBLE_EQ(c.colors[0][0], 1.0);
  EXPECT_DOUBLE_EQ(c.colors[2][2], 1.0);
  EXPECT_DOUBLE_EQ(c.colors[3][1], 0.2);
}

// ---------------------------------------------------------------- hostile input
// Each of these once crashed, hung or leaked an undocumented exception out of
// a reader; all must end in Corrupt_file (or be read correctly) at once.

TEST(Hostile, PlyPropertyBeforeElement) {
  expect_error<SW::Corrupt_file>(
      [&] { SW::read_point_cloud(tmp().file("prop_first.ply", "ply\nformat ascii 1.0\nproperty double x\nend_header\n")); },
      {"PLY", "line 3", "property before any element"});
}

TEST(Hostile, PlyMixedCoordinateTypesAreRead) {
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty double y\n"
                          "property int z\nend_header\n0.5 0.25 0\n1 0 0\n0 1 0\n0 0 -3\n";
  const auto c = SW::read_point_cloud(tmp().file("mixed.ply", ply));
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c.points[0], Point(0.5, 0.25, 0));
  EXPECT_EQ(c.points[3], Point(0, 0, -3));
  // Binary, every scalar type, both byte orders.
  for (const char* order : {"binary_little_endian", "binary_big_endian"}) {
    std::string b = std::string("ply\nformat ") + order +
                    " 1.0\ncomment mixed\nelement vertex 4\nproperty char x\nproperty ushort y\nproperty float64 z\n"
                    "property uint8 red\nproperty ushort green\nproperty float blue\nend_header\n";
    const bool big = std::string(order) == "binary_big_endian";
    auto put = [&](const void* v, std::size_t n) {
      const char* c = static_cast<const char*>(v);
      for (std::size_t i = 0; i < n; ++i) b.push_back(c[big ? n - 1 - i : i]);
    };
    const std::int8_t xs[] = {-1, 2, 0, 0};
    const std::uint16_t ys[] = {0, 0, 65535, 1};
    const double zs[] = {0, 0, 0, 0.125};
    for (int i = 0; i < 4; ++i) {
      put(&xs[i], 1); put(&ys[i], 2); put(&zs[i], 8);
      const std::uint8_t r = 255; const std::uint16_t g = 65535; const float bl = 2.f; // blue clamped to 1
      put(&r, 1); put(&g, 2); put(&bl, 4);
    }
    const auto d = SW::read_point_cloud(tmp().file(std::string(order) + ".ply", b));
    ASSERT_EQ(d.size(), 4u) << order;
    EXPECT_EQ(d.points[0], Point(-1, 0, 0)) << order;
    EXPECT_EQ(d.points[2], Point(0, 65535, 0)) << order;
    EXPECT_EQ(d.points[3], Point(0, 1, 0.125)) << order;
    ASSERT_EQ(d.colors.size(), 4u);
    EXPECT_EQ(d.colors[1], (std::array<double, 3>{1.0, 1.0, 1.0}));
  }
}

TEST(Hostile, CoffShortVertexLine) {
  expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file("short_line.off", "COFF\n2 0\n2")); },
                                 {"OFF", "claims 2 vertices"});
  expect_error<SW::Corrupt_file>(
      [&] { SW::read_point_cloud(tmp().file("short_line.off", "COFF\n2 0\n2\n0 0 0 1 1 1 1 0 0 0 0 0 0 0 0\n")); },
      {"OFF", "line 3", "vertex 0"});
  expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file("missing.off", "COFF\n2 0\n0 0 0 1 1 1\n")); },
                                 {"OFF", "ends after 1 of its 2 vertices"});
}

TEST(Hostile, CoffColorIndexAndOutOfRangeColors) {
  expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file("index.off", "COFF\n1 0 0\n0 0 0 1e16\n")); },
                                 {"OFF", "color-map"});
  // Out of range: clamped to [0,1] (decimals when one channel is a decimal).
  const auto c = SW::read_point_cloud(tmp().file("range.off", "COFF\n4 0 0\n0 0 0 300 -1 0.5\n1 0 0 300 -1 128\n"
                                                              "0 1 0 1e300 nan 1\n0 0 1 0 0 0 0\n"));
  ASSERT_EQ(c.colors.size(), 4u);
  EXPECT_EQ(c.colors[0], (std::array<double, 3>{1.0, 0.0, 0.5}));
  EXPECT_EQ(c.colors[1], (std::array<double, 3>{1.0, 0.0, 128 / 255.0}));
  EXPECT_EQ(c.colors[2], (std::array<double, 3>{1.0, 0.0, 1.0}));
}

TEST(Hostile, PlyHugeCountsEndAtOnce) {
  // An element without properties takes no bytes: its count is never looped over.
  expect_error<SW::Corrupt_file>(
      [&] { SW::read_point_cloud(tmp().file("junk.ply", "ply\nformat ascii 1.0\nelement junk 1000000000000\nend_header\n")); },
      {"PLY", "no 'vertex' element"});
  const std::string v = "property float x\nproperty float y\nproperty float z\n";
  for (const char* f : {"ascii", "binary_little_endian"}) {
    expect_error<SW::Corrupt_file>(
        [&] {
          SW::read_point_cloud(tmp().file("huge.ply", std::string("ply\nformat ") + f +
                                                          " 1.0\nelement vertex 1000000000000000\n" + v + "end_header\n0 0 0\n"));
        },
        {"PLY", "claims 1000000000000000 vertices"});
    // A list before the vertices claiming more entries than the file holds.
    expect_error<SW::Corrupt_file>(
        [&] {
          SW::read_point_cloud(tmp().file("list.ply", std::string("ply\nformat ") + f +
                                                          " 1.0\nelement face 1\nproperty list uint int idx\nelement vertex 1\n" +
                                                          v + "end_header\n4000000000 1 2\n"));
        },
        {"PLY"});
  }
  expect_error<SW::Corrupt_file>(
      [&] { SW::read_point_cloud(tmp().file("huge.off", "OFF\n100000000000 0 0\n0 0 0\n")); },
      {"OFF", "claims 100000000000 vertices"});
}

TEST(Hostile, NegativeOrNonIntegerCounts) {
  const std::string v = "property float x\nproperty float y\nproperty float z\n";
  for (const char* count : {"-4", "4.5", "0x10", "", "99999999999999999999999"})
    expect_error<SW::Corrupt_file>(
        [&] { SW::read_point_cloud(tmp().file("neg.ply", std::string("ply\nformat ascii 1.0\nelement vertex ") + count + "\n" + v + "end_header\n")); },
        {"PLY", "line 3"});
  expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file("neg.off", "OFF\n-4 0 0\n")); }, {"OFF", "counts"});
}

TEST(Hostile, MalformedHeadersAndBodies) {
  const std::string v = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
  const std::pair<const char*, const char*> ply_cases[] = {
      {"plx\n", "'ply'"},
      {"ply\nformat ascii 1.0\n", "end_header"},
      {"ply\nelement vertex 0\nend_header\n", "format"},
      {"ply\nformat ascii 2.0\nend_header\n", "version"},
      {"ply\nformat text 1.0\nend_header\n", "format"},
      {"ply\nformat ascii 1.0\nelement vertex 4\nproperty float128 x\nend_header\n", "property"},
      {"ply\nformat ascii 1.0\nelement vertex 4\nproperty list float int x\nend_header\n", "property"},
      {"ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float x\nend_header\n", "twice"},
      {"ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nend_header\n", "x, y, z"},
      {"ply\nformat ascii 1.0\nbogus\nend_header\n", "keyword"},
  };
  for (const auto& c : ply_cases) // (a lambda may not capture a structured binding before C++20)
    expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file("bad.ply", c.first)); }, {"PLY", c.second});
  expect_error<SW::Corrupt_file>(
      [&] { SW::read_point_cloud(tmp().file("bad.ply", "ply\nformat ascii 1.0\n" + v + "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 q\n")); },
      {"PLY", "line 11", "'q'"});
  expect_error<SW::Corrupt_file>(
      [&] { SW::read_point_cloud(tmp().file("bad.ply", "ply\nformat ascii 1.0\n" + v + "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0      \n")); },
      {"PLY", "line 12", "ends early"});
  const std::pair<const char*, const char*> off_cases[] = {
      {"FOO\n", "OFF header"},
      {"nOFF\n3\n", "dimension"},
      {"CCOFF\n4 0 0\n", "unknown OFF header"},
      {"OFF\n", "vertex count"},
      {"OFF\n4 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1 5\n", "expected 3 numbers"},
      {"OFF BINARY\n\x01", "ends early"},
      {"COFF BINARY\n", "not supported"},
  };
  for (const auto& c : off_cases) // (a lambda may not capture a structured binding before C++20)
    expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file("bad.off", c.first)); }, {"OFF", c.second});
  expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file("bad.xyz", "0 0 0 1\n")); },
                                 {"XYZ", "line 1", "found 4"});
  // Bytes that are not text at all.
  std::string junk;
  for (int i = 0; i < 256; ++i) junk.push_back(char(i));
  for (const char* name : {"junk.xyz", "junk.ply", "junk.off"})
    expect_error<SW::Corrupt_file>([&] { SW::read_point_cloud(tmp().file(name, junk)); }, {name});
}

TEST(Hostile, NanAndInfAreNamedAsNonFinite) {
  expect_error<SW::Invalid_input>(
      [&] { SW::read_point_cloud(tmp().file("nan.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\nnan 0 0\n")); },
      {"nan.xyz", "point 4", "non-finite"});
  expect_error<SW::Invalid_input>(
      [&] { SW::read_point_cloud(tmp().file("inf.off", "OFF\n5 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 -inf 0\n")); },
      {"inf.off", "point 4", "non-finite"});
  expect_error<SW::Invalid_input>(
      [&] { SW::read_point_cloud(tmp().file("big.xyz", "0 0 0\n1 0 0\n0 1 0\n1e999 0 1\n")); }, {"point 3", "non-finite"});
}

TEST(Read, OtherOffHeadersAndBinaryOff) {
  // Comments before the header, counts on the header line, homogeneous coordinates.
  auto c = SW::read_point_cloud(tmp().file("h.off", "# made by hand\n4OFF 4 0 0\n0 0 0 1\n2 0 0 2\n0 3 0 3\n0 0 4 4 # last\n"));
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c.points[1], Point(1, 0, 0));
  EXPECT_EQ(c.points[3], Point(0, 0, 1));
  // NCOFF and STOFF: normals, colors (decimals) and texture coordinates.
  c = SW::read_point_cloud(tmp().file("nc.off", "STNCOFF\n4 0 0\n0 0 0 0 0 1 0.5 0.5 0.5 1 0 0\n1 0 0 0 0 1 1 1 1 1 0 0\n"
                                                 "0 1 0 0 0 1 0 0 0 1 0 0\n0 0 1 0 0 1 0.25 0.5 1 0 0\n"));
  ASSERT_EQ(c.normals.size(), 4u);
  ASSERT_EQ(c.colors.size(), 4u);
  EXPECT_EQ(c.colors[0], (std::array<double, 3>{0.5, 0.5, 0.5}));
  EXPECT_EQ(c.colors[3], (std::array<double, 3>{0.25, 0.5, 1.0}));
  // Binary OFF: big-endian int32 counts and float32 coordinates.
  std::string b = "OFF BINARY\n";
  auto put_be = [&](const void* v) {
    const char* p = static_cast<const char*>(v);
    for (int i = 3; i >= 0; --i) b.push_back(p[i]);
  };
  const std::int32_t counts[] = {4, 0, 0};
  for (auto n : counts) put_be(&n);
  for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 0.5f}) put_be(&f);
  c = SW::read_point_cloud(tmp().file("binary.off", b));
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c.points[3], Point(0, 0, 0.5));
}

TEST(Read, FromStream) {
  std::istringstream in(tetra_xyz);
  const auto c = SW::read_point_cloud(in, "XYZ", "standard input");
  EXPECT_EQ(c.size(), 4u);
  std::istringstream bad("0 0 0\n");
  expect_error<SW::Invalid_input>([&] { SW::read_point_cloud(bad, "xyz", "standard input"); }, {"standard input"});
  std::istringstream any("");
  expect_error<SW::File_error>([&] { SW::read_point_cloud(any, "stl"); }, {"unknown point cloud format"});
}

// CGAL's data set (package libcgal-demo), extracted once into the temp dir.
class Cgal_data : public ::testing::Test {
protected:
  static std::string dir() {
    static const std::string d = [] {
      const char* archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
      if (!fs::exists(archive)) return std::string();
      const std::string out = tmp().path("cgal");
      fs::create_directories(out);
      const std::string cmd = std::string("tar xzf ") + archive + " -C " + out +
                              " data/points_3/kitten.xyz data/points_3/oni.pwn data/points_3/sphere926.pwn"
                              " data/points_3/cube.pwn data/points_3/point_set_2.xyz data/points_3/b9_training.ply"
                              " data/points_3/hippo1.ply data/meshes/elephant.off data/meshes/colored_tetra.ply"
                              " data/meshes/sphere.ply";
      return std::system(cmd.c_str()) == 0 ? out + "/data/" : std::string();
    }();
    return d;
  }
  void SetUp() override {
    if (dir().empty()) GTEST_SKIP() << "CGAL data set not installed (apt-get install libcgal-demo)";
  }
};

TEST_F(Cgal_data, PointFiles) {
  auto c = SW::read_point_cloud(dir() + "points_3/kitten.xyz");
  EXPECT_EQ(c.size(), 5210u);
  EXPECT_EQ(c.normals.size(), 5210u);
  for (const char* f : {"points_3/oni.pwn", "points_3/sphere926.pwn", "points_3/cube.pwn"}) {
    c = SW::read_point_cloud(dir() + f);
    EXPECT_GT(c.size(), 900u) << f;
    EXPECT_EQ(c.normals.size(), c.size()) << f;
  }
  c = SW::read_point_cloud(dir() + "points_3/hippo1.ply"); // binary, double, normals
  EXPECT_EQ(c.size(), 6104u);
  EXPECT_EQ(c.normals.size(), 6104u);
  // A planar scan is rejected.
  expect_error<SW::Invalid_input>([&] { SW::read_point_cloud(dir() + "points_3/point_set_2.xyz"); }, {"coplanar"});
}

TEST_F(Cgal_data, MeshesAndColors) {
  auto c = SW::read_point_cloud(dir() + "meshes/elephant.off");
  EXPECT_EQ(c.size(), 2775u);
  c = SW::read_point_cloud(dir() + "meshes/sphere.ply"); // a PLY mesh: its 162 vertices
  EXPECT_EQ(c.size(), 162u);
  c = SW::read_point_cloud(dir() + "meshes/colored_tetra.ply");
  ASSERT_EQ(c.colors.size(), 4u);
  EXPECT_EQ(c.normals.size(), 4u);
  EXPECT_DOUBLE_EQ(c.colors[0][0], 1.0);
  EXPECT_DOUBLE_EQ(c.colors[0][2], 0.0);
  EXPECT_DOUBLE_EQ(c.colors[2][0], 128 / 255.0);
  c = SW::read_point_cloud(dir() + "points_3/b9_training.ply"); // binary, float, uchar colors
  EXPECT_EQ(c.size(), 22300u);
  ASSERT_EQ(c.colors.size(), 22300u);
  double sum = 0;
  for (const auto& rgb : c.colors) sum += rgb[0] + rgb[1] + rgb[2];
  EXPECT_GT(sum, 0.0);
}

// ---------------------------------------------------------------- generators

TEST(Random, SameAcrossLibraries) {
  // First output of std::mt19937_64 with the default seed 5489 (fixed by the standard).
  SY::Random r(5489);
  EXPECT_EQ(r.uniform(), double(14514284786278117030ull >> 11) * 0x1.0p-53);
  SY::Random a(42), b(42);
  double mean = 0, var = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    mean += x;
    var += x * x;
  }
  mean /= n;
  var = var / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 4 / std::sqrt(double(n)));
  EXPECT_NEAR(var, 1.0, 0.02);
}

// Properties every shape has, checked on each.
template <class Shape> void check_shape(const Shape& shape, double brute_tolerance) {
  SCOPED_TRACE(shape.name());
  const double R = shape.bounding_radius();
  const auto c = shape.sample(4000, 11);
  ASSERT_EQ(c.size(), 4000u);
  ASSERT_EQ(c.normals.size(), 4000u);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Point& p = c.points[i];
    ASSERT_LT(shape.distance(p), 1e-12 * R) << i;
    ASSERT_LE(std::sqrt((p - CGAL::ORIGIN).squared_length()), R * (1 + 1e-12));
    ASSERT_NEAR(std::sqrt(c.normals[i].squared_length()), 1.0, 1e-12);
    // Outward normal: stepping out by ε gets to distance ε.
    const double eps = 1e-3 * R;
    ASSERT_NEAR(shape.distance(p + eps * c.normals[i]), eps, 1e-9 * R) << i;
  }
  EXPECT_NO_THROW(SW::validate_point_cloud(c.points));
  // Same seed, same points; another seed, other points.
  const auto again = shape.sample(4000, 11), other = shape.sample(4000, 12);
  EXPECT_EQ(again.points, c.points);
  EXPECT_NE(other.points, c.points);
  // Against brute force on a dense sample (an upper bound of the true distance):
  // the distance is never above it and below it by at most the sample spacing.
  const auto dense = shape.sample(200000, 5);
  SY::Random rng(3);
  for (int k = 0; k < 60; ++k) {
    const Point q(rng.uniform(-1.3, 1.3) * R, rng.uniform(-1.3, 1.3) * R, rng.uniform(-1.3, 1.3) * R);
    double brute = std::numeric_limits<double>::infinity();
    for (const Point& p : dense.points) brute = (std::min)(brute, CGAL::squared_distance(p, q));
    brute = std::sqrt(brute);
    const double d = shape.distance(q);
    EXPECT_LE(d, brute + 1e-12 * R) << q;
    EXPECT_GE(d, brute - brute_tolerance * R) << q;
  }
}

TEST(Shapes, Sphere) { check_shape(SY::Sphere<K>(1.7), 0.01); }
TEST(Shapes, Ellipsoid) { check_shape(SY::Ellipsoid<K>(1.0, 0.6, 0.3), 0.01); }
TEST(Shapes, SuperquadricBoxy) { check_shape(SY::Superquadric<K>(1.0, 0.8, 0.6, 0.3, 0.3), 0.01); }
TEST(Shapes, SuperquadricPinched) { check_shape(SY::Superquadric<K>(1.0, 0.8, 0.6, 1.6, 1.4), 0.01); }
TEST(Shapes, Vase) { check_shape(SY::Surface_of_revolution<K>::vase(), 0.01); }
TEST(Shapes, Amphora) { check_shape(SY::Surface_of_revolution<K>::amphora(), 0.01); }
TEST(Shapes, Torus) { check_shape(SY::Torus<K>(1.0, 0.3), 0.01); }
TEST(Shapes, ArrowTip) { check_shape(SY::Arrow_tip<K>(0.4, 2.0), 0.01); }
TEST(Shapes, Box) { check_shape(SY::Box<K>(1.0, 0.5, 0.2), 0.01); }

TEST(Shapes, BadParameters) {
  EXPECT_THROW(SY::Sphere<K>(0), SW::Invalid_input);
  EXPECT_THROW(SY::Ellipsoid<K>(1, -1, 1), SW::Invalid_input);
  EXPECT_THROW(SY::Superquadric<K>(1, 1, 1, 0.05, 1), SW::Invalid_input);
  EXPECT_THROW(SY::Torus<K>(0.3, 1.0), SW::Invalid_input);
  EXPECT_THROW(SY::Arrow_tip<K>(0.5, 0), SW::Invalid_input);
  EXPECT_THROW(SY::Box<K>(1, 1, 0), SW::Invalid_input);
  EXPECT_THROW(SY::Surface_of_revolution<K>([](double) { return -1.0; }, 1.0), SW::Invalid_input);
}

TEST(Shapes, TorusDistanceKnownValues) {
  const double R = 1.0, r = 0.3;
  SY::Torus<K> t(R, r);
  EXPECT_NEAR(t.distance(Point(0, 0, 0)), R - r, 1e-15);
  EXPECT_NEAR(t.distance(Point(R, 0, 0)), r, 1e-15);            // on the core circle
  EXPECT_NEAR(t.distance(Point(0, -R, 0.1)), r - 0.1, 1e-15);   // inside the tube
  EXPECT_NEAR(t.distance(Point(R + r + 1, 0, 0)), 1.0, 1e-15);
  EXPECT_NEAR(t.distance(Point(0, 0, 2)), std::hypot(R, 2.0) - r, 1e-15);
  EXPECT_NEAR(t.distance(Point(0.6, 0.8, 0.3)), 0.0, 1e-15);    // top of the tube
}

TEST(Shapes, EllipsoidAndBoxKnownValues) {
  SY::Ellipsoid<K> e(1.0, 0.6, 0.3);
  EXPECT_NEAR(e.distance(Point(0, 0, 0)), 0.3, 1e-15);
  EXPECT_NEAR(e.distance(Point(2, 0, 0)), 1.0, 1e-15);
  EXPECT_NEAR(e.distance(Point(0, -1, 0)), 0.4, 1e-15);
  // Inside on the long axis: the nearest point is off the axis, in the xz plane
  // (the smallest semi-axis): compare with a fine scan of that ellipse.
  double scan = 1e9;
  for (int i = 0; i <= 2000000; ++i) {
    const double t = SY::Random::pi * i / 2000000;
    scan = (std::min)(scan, std::hypot(std::cos(t) - 0.5, 0.3 * std::sin(t)));
  }
  EXPECT_LT(e.distance(Point(0.5, 0, 0)), 0.3 - 0.01);
  EXPECT_NEAR(e.distance(Point(0.5, 0, 0)), scan, 1e-12);
  SY::Ellipsoid<K> s(2, 2, 2); // a sphere
  EXPECT_NEAR(s.distance(Point(1, 1, 1)), 2 - std::sqrt(3.0), 1e-15);
  SY::Box<K> b(1, 0.5, 0.2);
  EXPECT_DOUBLE_EQ(b.distance(Point(0, 0, 0)), 0.2);
  EXPECT_DOUBLE_EQ(b.distance(Point(0.9, 0, 0)), 0.1);
  EXPECT_DOUBLE_EQ(b.distance(Point(2, 0, 0)), 1.0);
  EXPECT_DOUBLE_EQ(b.distance(Point(2, 1.5, 0)), std::sqrt(2.0));
  SY::Arrow_tip<K> a(0.5, 2.0);
  EXPECT_NEAR(a.distance(a.apex()), 0.0, 1e-15);
  EXPECT_NEAR(a.distance(Point(0, 0, 1.5 + 1)), 1.0, 1e-15);
  EXPECT_NEAR(a.distance(Point(0, 0, -0.5 - 0.25)), 0.25, 1e-15);
}

TEST(Shapes, SuperquadricMatchesExactEllipsoid) {
  // e1 = e2 = 1 is the ellipsoid: compare with Eberly's exact distance, in and out.
  SY::Superquadric<K> q(1.0, 0.7, 0.4, 1, 1);
  SY::Ellipsoid<K> e(1.0, 0.7, 0.4);
  SY::Random rng(8);
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    const Point p(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
    worst = (std::max)(worst, std::abs(q.distance(p) - e.distance(p)));
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(Shapes, SuperquadricOutwardOffsetsAreExact) {
  // The superquadric is convex for exponents ≤ 2: p + d·n has distance exactly d.
  for (const auto& ex : {std::make_pair(0.2, 1.9), std::make_pair(0.5, 0.5), std::make_pair(1.0, 1.0),
                         std::make_pair(1.6, 0.3), std::make_pair(1.9, 1.9)}) {
    SY::Superquadric<K> q(1.0, 0.8, 0.6, ex.first, ex.second);
    const auto c = q.sample(1500, 2);
    double worst = 0;
    for (double d : {0.001, 0.05, 0.3, 1.0})
      for (std::size_t i = 0; i < c.size(); ++i)
        worst = (std::max)(worst, std::abs(q.distance(c.points[i] + d * c.normals[i]) - d) / d);
    EXPECT_LT(worst, 1e-9) << "exponents " << ex.first << ", " << ex.second;
  }
}

// Fraction of sample points satisfying `pred` is `expected` within 5 binomial sigmas.
template <class Pred> void expect_fraction(const SW::Point_cloud<K>& c, Pred pred, double expected) {
  std::size_t count = 0;
  for (const Point& p : c.points) count += pred(p) ? 1 : 0;
  const double n = double(c.size()), f = count / n;
  EXPECT_NEAR(f, expected, 5 * std::sqrt(expected * (1 - expected) / n));
}

TEST(Shapes, AreaUniformSampling) {
  const std::size_t n = 100000;
  // Sphere: a cap z > 1/2 holds a quarter of the area (Archimedes).
  expect_fraction(SY::Sphere<K>(2).sample(n, 1), [](const Point& p) { return p.z() > 1; }, 0.25);
  // Torus: the outer half (x²+y² > R²) holds (πR + 2r)/(2πR).
  const double R = 1, r = 0.4, pi = SY::Random::pi;
  expect_fraction(SY::Torus<K>(R, r).sample(n, 2), [&](const Point& p) { return std::hypot(p.x(), p.y()) > R; },
                  (pi * R + 2 * r) / (2 * pi * R));
  // Box: the faces x = ±a hold 2bc / (2(ab + bc + ca)).
  expect_fraction(SY::Box<K>(1, 0.5, 0.2).sample(n, 3), [](const Point& p) { return std::abs(p.x()) == 1; },
                  0.1 / (0.5 + 0.1 + 0.2));
  // Arrow tip: the base disk holds R²/(R² + R·L).
  const double L = std::hypot(0.4, 2.0);
  expect_fraction(SY::Arrow_tip<K>(0.4, 2.0).sample(n, 4), [](const Point& p) { return p.z() == -0.5; },
                  0.16 / (0.16 + 0.4 * L));
  // Ellipsoid vs superquadric (e = 1, other sampling method): same share above z = c/2.
  const auto ell = SY::Ellipsoid<K>(1, 0.6, 0.3).sample(n, 5);
  std::size_t above = 0;
  for (const Point& p : ell.points) above += p.z() > 0.15;
  expect_fraction(SY::Superquadric<K>(1, 0.6, 0.3, 1, 1).sample(n, 6), [](const Point& p) { return p.z() > 0.15; },
                  double(above) / n);
  // Vase: share of the area above z = 0, by quadrature of 2πρ|c'| ds.
  const auto vase = SY::Surface_of_revolution<K>::vase();
  double upper = 0, total = 0;
  const int m = 200000;
  for (int i = 0; i < m; ++i) {
    const double s0 = -1 + 2.0 * i / m, s1 = -1 + 2.0 * (i + 1) / m;
    const double a = (vase.rho(s0) + vase.rho(s1)) *
                     std::hypot(vase.rho(s1) - vase.rho(s0), vase.half_height() * (s1 - s0));
    total += a;
    if (s0 >= 0) upper += a;
  }
  expect_fraction(vase.sample(n, 7), [](const Point& p) { return p.z() > 0; }, upper / total);
}

// ---------------------------------------------------------------- modifiers

TEST(Modifiers, GaussianNoiseLevel) {
  SY::Sphere<K> s(1.0);
  auto c = s.sample(100000, 1);
  const double diagonal = 2 * std::sqrt(3.0);
  const double sigma = SY::add_gaussian_noise(c, 0.002, 9);
  EXPECT_NEAR(sigma, 0.002 * diagonal, 1e-4 * sigma);
  double sum = 0, sum2 = 0;
  for (const Point& p : c.points) {
    const double signed_d = std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1; // along the normal
    EXPECT_NEAR(std::abs(signed_d), s.distance(p), 1e-15);
    sum += signed_d;
    sum2 += signed_d * signed_d;
  }
  const double n = double(c.size());
  EXPECT_NEAR(sum / n, 0.0, 5 * sigma / std::sqrt(n) + sigma * sigma); // (+ curvature bias σ²/r)
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma, 0.01 * sigma); // statistical error ≈ 0.2 %
  // Determinism.
  auto c2 = s.sample(100000, 1);
  SY::add_gaussian_noise(c2, 0.002, 9);
  EXPECT_EQ(c.points, c2.points);
}

TEST(Modifiers, Spikes) {
  SY::Torus<K> t(1.0, 0.3);
  auto c = t.sample(10000, 1);
  K::Iso_cuboid_3 box = CGAL::bounding_box(c.points.begin(), c.points.end());
  const double diagonal = std::sqrt(CGAL::squared_distance(box.min(), box.max()));
  const auto spiked = SY::add_spikes(c, 0.01, 0.02, 4);
  ASSERT_EQ(spiked.size(), 100u);
  EXPECT_TRUE(std::is_sorted(spiked.begin(), spiked.end()));
  std::vector<bool> is_spike(c.size(), false);
  for (std::size_t i : spiked) is_spike[i] = true;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double d = t.distance(c.points[i]);
    if (is_spike[i]) {
      EXPECT_GE(d, 0.5 * 0.02 * diagonal * (1 - 1e-12));
      EXPECT_LE(d, 0.02 * diagonal * (1 + 1e-12));
    } else {
      EXPECT_LT(d, 1e-12);
    }
  }
  SW::Point_cloud<K> bare;
  bare.points = c.points;
  EXPECT_THROW(SY::add_spikes(bare, 0.1, 0.1, 1), SW::Invalid_input);
  EXPECT_THROW(SY::add_spikes(c, 1.5, 0.1, 1), SW::Invalid_input);
}

TEST(Modifiers, SubsampleHalfTenfold) {
  auto c = SY::Sphere<K>(1.0).sample(20000, 3);
  std::size_t upper = 0;
  for (const Point& p : c.points) upper += p.z() > 0;
  const std::size_t lower = c.size() - upper;
  const std::size_t removed = SY::subsample_half(c, 10);
  std::size_t upper_after = 0;
  for (const Point& p : c.points) upper_after += p.z() > 0;
  EXPECT_EQ(upper_after, (upper + 9) / 10);
  EXPECT_EQ(c.size() - upper_after, lower);
  EXPECT_EQ(removed, upper - upper_after);
  EXPECT_EQ(c.normals.size(), c.size());
  for (std::size_t i = 0; i < c.size(); ++i) // normals still belong to their points
    EXPECT_NEAR(std::sqrt((c.points[i] + c.normals[i] - CGAL::ORIGIN).squared_length()), 2.0, 1e-12);
  // Along x this time.
  auto d = SY::Box<K>().sample(10000, 4);
  std::size_t right = 0;
  for (const Point& p : d.points) right += p.x() > 0;
  SY::subsample_half(d, 4, Vector(1, 0, 0));
  std::size_t right_after = 0;
  for (const Point& p : d.points) right_after += p.x() > 0;
  EXPECT_EQ(right_after, (right + 3) / 4);
}

TEST(Modifiers, Hole) {
  auto c = SY::Sphere<K>(1.0).sample(50000, 5);
  const double radius = SY::Random::pi / 6; // 30°
  const std::size_t removed = SY::cut_hole(c, Vector(1, 1, 0), radius);
  const double expected = (1 - std::cos(radius)) / 2 * 50000; // cap area / sphere area
  EXPECT_NEAR(double(removed), expected, 5 * std::sqrt(expected));
  const Vector u = Vector(1, 1, 0) / std::sqrt(2.0);
  for (const Point& p : c.points) EXPECT_LT((p - CGAL::ORIGIN) * u, std::cos(radius) + 1e-3); // bbox center ≈ 0
  EXPECT_EQ(c.normals.size(), c.size());
}

TEST(Modifiers, RandomSimilarity) {
  const auto shape = SY::Ellipsoid<K>(1.0, 0.6, 0.3);
  auto c = shape.sample(2000, 1);
  const auto original = c;
  const auto T = SY::apply_random_similarity(c, 77);
  // Rotation: orthonormal, determinant +1.
  const auto& M = T.rotation;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double d = 0;
      for (int k = 0; k < 3; ++k) d += M[i][k] * M[j][k];
      EXPECT_NEAR(d, i == j ? 1.0 : 0.0, 1e-14);
    }
  const double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                     M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                     M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  EXPECT_NEAR(det, 1.0, 1e-14);
  EXPECT_GE(T.scale, 0.1);
  EXPECT_LE(T.scale, 10.0);
  for (double t : T.translation) EXPECT_LE(std::abs(t), 10.0);
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_LT(T.scale * shape.distance(T.inverse(c.points[i])), 1e-12 * T.scale);
    EXPECT_LT(std::sqrt(CGAL::squared_distance(T.inverse(c.points[i]), original.points[i])), 1e-12);
    EXPECT_LT((T.transform(original.normals[i]) - c.normals[i]).squared_length(), 1e-28);
  }
  auto c2 = shape.sample(2000, 1);
  const auto T2 = SY::apply_random_similarity(c2, 77);
  EXPECT_EQ(c.points, c2.points);
  EXPECT_EQ(T.scale, T2.scale);
  auto c3 = shape.sample(2000, 1);
  EXPECT_NE(SY::apply_random_similarity(c3, 78).scale, T.scale);
}

} // namespace
