// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: read_point_cloud (read_point_cloud.h) on arbitrary bytes in one
// format, SW_FUZZ_FORMAT: "xyz", "ply" or "off" (one executable each). The xyz
// target also reads every input as "pwn", which is the same format.
//
// Checked on every input:
// - the only exceptions are the package's (Error and its subclasses), each
//   with a one-line message; anything else (std::length_error, std::bad_alloc,
//   ...) escapes and is reported as a crash;
// - the stream overload and the file overload give the same cloud, or the same
//   error with the same message;
// - an accepted cloud has at least 4 points, all finite, one normal and one
//   color per point or none, colors in [0,1], and no colors from XYZ;
// - a text input (one without "binary" in any case) that ends with a line
//   break is read the same without it: accepted with the same cloud, or
//   rejected (the messages may differ, e.g. in byte counts).
#include "fuzz_support.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spherical_wavelet/read_point_cloud.h>

#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <typeinfo>

#ifndef SW_FUZZ_FORMAT
#error "SW_FUZZ_FORMAT must name the format: \"xyz\", \"ply\" or \"off\""
#endif

namespace {

namespace SW = CGAL::Spherical_wavelet;
using K = CGAL::Simple_cartesian<double>;
using Cloud = SW::Point_cloud<K>;

/// What a read gave: a cloud, or an error's dynamic type and message.
struct Outcome {
  std::optional<Cloud> cloud;
  std::string error_type, message;
};

template <class Read>
Outcome outcome_of(Read read) {
  Outcome o;
  try {
    o.cloud = read();
  } catch (const SW::Error& e) {
    sw_fuzz::check_error_message(e);
    o.error_type = typeid(e).name();
    o.message = e.what();
  }
  return o;
}

void check_cloud(const Cloud& c, const std::string& format) {
  const std::size_t n = c.size();
  SW_FUZZ_CHECK(n >= 4, "accepted cloud of " + std::to_string(n) + " points");
  for (const auto& p : c.points)
    SW_FUZZ_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()), "non-finite point accepted");
  SW_FUZZ_CHECK(c.normals.empty() || c.normals.size() == n, "normals do not match the points");
  SW_FUZZ_CHECK(c.colors.empty() || c.colors.size() == n, "colors do not match the points");
  for (const auto& rgb : c.colors)
    for (double v : rgb) SW_FUZZ_CHECK(v >= 0 && v <= 1, "color component outside [0,1]");
  if (format == "xyz" || format == "pwn") SW_FUZZ_CHECK(c.colors.empty(), "colors from an XYZ file");
}

void check_same(const Outcome& a, const Outcome& b, const std::string& what, bool same_message = true) {
  SW_FUZZ_CHECK(a.cloud.has_value() == b.cloud.has_value(),
                what + ": one read accepts, the other fails with: " + a.message + b.message);
  if (!a.cloud) {
    SW_FUZZ_CHECK(!same_message || (a.error_type == b.error_type && a.message == b.message),
                  what + ": different errors: '" + a.message + "' and '" + b.message + "'");
    return;
  }
  const Cloud &x = *a.cloud, &y = *b.cloud;
  SW_FUZZ_CHECK(x.size() == y.size() && x.normals.size() == y.normals.size() && x.colors.size() == y.colors.size(),
                what + ": different sizes");
  using sw_fuzz::same_bits;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int k = 0; k < 3; ++k) SW_FUZZ_CHECK(same_bits(x.points[i][k], y.points[i][k]), what + ": different points");
  for (std::size_t i = 0; i < x.normals.size(); ++i)
    for (int k = 0; k < 3; ++k) SW_FUZZ_CHECK(same_bits(x.normals[i][k], y.normals[i][k]), what + ": different normals");
  for (std::size_t i = 0; i < x.colors.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k)
      SW_FUZZ_CHECK(same_bits(x.colors[i][k], y.colors[i][k]), what + ": different colors");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string format = SW_FUZZ_FORMAT;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  sw_fuzz::Scratch_file file("input." + format);
  sw_fuzz::write_bytes(file.path, bytes.data(), bytes.size());
  // Named as the file overload names its file, so that the messages compare equal.
  const std::string name = "'" + file.path + "'";

  auto from_stream = [&](const std::string& f) {
    return outcome_of([&] {
      std::istringstream in(bytes, std::ios::binary);
      return SW::read_point_cloud<K>(in, f, name);
    });
  };
  const Outcome s = from_stream(format);
  const Outcome f = outcome_of([&] { return SW::read_point_cloud<K>(file.path); });
  check_same(s, f, "stream and file");
  if (s.cloud) check_cloud(*s.cloud, format);
  if (format == "xyz") check_same(s, from_stream("pwn"), "xyz and pwn");

  std::string lower = bytes;
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (!bytes.empty() && bytes.back() == '\n' && lower.find("binary") == std::string::npos) {
    const std::string cut = bytes.substr(0, bytes.size() - 1);
    const Outcome c = outcome_of([&] {
      std::istringstream in(cut, std::ios::binary);
      return SW::read_point_cloud<K>(in, format, name);
    });
    check_same(s, c, "with and without the final line break", false);
  }
  return 0;
}
