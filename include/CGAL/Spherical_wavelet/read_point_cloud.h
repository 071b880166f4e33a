// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file read_point_cloud.h
/// \brief Reads a point cloud (`.xyz`, `.pwn`, `.ply`, `.off`) with CGAL's IO,
/// keeping normals and colours when the file has them, and validates it.
///
/// CGAL's IO headers make a translation unit cost ~35 s to compile: include
/// this header only where files are read (tools, tests), never from another
/// header of the package. Code that only uses clouds includes `Point_cloud.h`.
#ifndef CGAL_SPHERICAL_WAVELET_READ_POINT_CLOUD_H
#define CGAL_SPHERICAL_WAVELET_READ_POINT_CLOUD_H

#include <CGAL/Spherical_wavelet/Point_cloud.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/validate_point_cloud.h>

#include <CGAL/IO/Color.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/version.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {

namespace internal {

// CGAL's readers report the reason of a failure only on std::cerr. Capturing
// it turns "error + CGAL's own line" into one message. Not safe if another
// thread writes to std::cerr meanwhile.
class Cerr_capture {
public:
  Cerr_capture() : m_old(std::cerr.rdbuf(m_buffer.rdbuf())) {}
  ~Cerr_capture() { std::cerr.rdbuf(m_old); }
  Cerr_capture(const Cerr_capture&) = delete;
  Cerr_capture& operator=(const Cerr_capture&) = delete;
  /// The first non-empty captured line, as ": line" (empty if none).
  std::string detail() const {
    std::istringstream in(m_buffer.str());
    for (std::string line; std::getline(in, line);) {
      line.erase(0, line.find_first_not_of(" \t\r"));
      line.erase(line.find_last_not_of(" \t\r") + 1);
      if (!line.empty()) return ": " + line;
    }
    return "";
  }

private:
  std::ostringstream m_buffer;
  std::streambuf* m_old;
};

// Point_set_3::property_map() returns a pair in CGAL 5, an optional in CGAL 6.
template <class T, class PointSet>
bool find_property(const PointSet& ps, const std::string& name,
                   typename PointSet::template Property_map<T>& map) {
#if CGAL_VERSION_NR >= 1060000000
  auto found = ps.template property_map<T>(name);
  if (!found) return false;
  map = *found;
  return true;
#else
  auto found = ps.template property_map<T>(name);
  map = found.first;
  return found.second;
#endif
}

// One colour channel stored by the PLY reader under `name` with type T,
// divided by `scale` and clamped to [0,1].
template <class T, class PointSet>
bool read_color_channel_as(const PointSet& ps, const std::string& name, double scale,
                           std::vector<double>& out) {
  typename PointSet::template Property_map<T> map;
  if (!find_property<T>(ps, name, map)) return false;
  out.clear();
  out.reserve(ps.size());
  for (auto i : ps) out.push_back(std::clamp(double(get(map, i)) / scale, 0.0, 1.0));
  return true;
}

// Integer channels are divided by their type's maximum; floating-point ones
// are taken as already in [0,1].
template <class PointSet>
bool read_color_channel(const PointSet& ps, const std::string& name, std::vector<double>& out) {
  return read_color_channel_as<std::uint8_t>(ps, name, 255.0, out) ||
         read_color_channel_as<std::uint16_t>(ps, name, 65535.0, out) ||
         read_color_channel_as<float>(ps, name, 1.0, out) ||
         read_color_channel_as<double>(ps, name, 1.0, out);
}

// Colours of a PLY vertex element under the usual property names.
template <class PointSet>
std::vector<std::array<double, 3>> ply_colors(const PointSet& ps) {
  static const char* const names[][3] = {
      {"red", "green", "blue"}, {"r", "g", "b"}, {"diffuse_red", "diffuse_green", "diffuse_blue"}};
  for (const auto& rgb : names) {
    std::vector<double> c[3];
    if (read_color_channel(ps, rgb[0], c[0]) && read_color_channel(ps, rgb[1], c[1]) &&
        read_color_channel(ps, rgb[2], c[2])) {
      std::vector<std::array<double, 3>> colors(ps.size());
      for (std::size_t i = 0; i < colors.size(); ++i) colors[i] = {c[0][i], c[1][i], c[2][i]};
      return colors;
    }
  }
  return {};
}

inline std::string lower_extension(const std::string& filename) {
  std::string ext = std::filesystem::path(filename).extension().string();
  if (!ext.empty()) ext.erase(0, 1); // the dot
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

} // namespace internal

/// \brief Reads a point cloud file and validates it.
///
/// Formats, chosen by the (case-insensitive) extension:
/// - `.xyz`, `.pwn`: one point per line, `x y z` or `x y z nx ny nz`; normals are
///   kept if at least one line has a non-zero normal (CGAL's rule; lines without
///   one then get a zero normal);
/// - `.ply` (ASCII or binary): the `vertex` element; normals from `nx ny nz`;
///   colours from `red green blue` (or `r g b`, `diffuse_red …`): integer
///   channels are divided by their maximum (255 for `uchar`), float channels are
///   taken as [0,1] and clamped. Other elements (faces) are ignored;
/// - `.off` (OFF, NOFF, COFF, CNOFF, binary OFF): the vertices, with their normals
///   and colours when present; faces are ignored.
///
/// \tparam K a CGAL kernel.
/// \param filename path of the file.
/// \return the cloud, already checked by `validate_point_cloud()`; `normals` and
///         `colors` are empty when the file has none.
/// \throws File_error the file is missing, is not a regular file, cannot be
///         opened, or has an unknown extension (the message lists the accepted ones).
/// \throws Corrupt_file the file does not parse in its format (the message gives
///         CGAL's reason when it prints one).
/// \throws Invalid_input the cloud fails `validate_point_cloud()` (message
///         prefixed with the file name).
/// Not thread-safe with respect to other threads writing to `std::cerr`: CGAL's
/// diagnostics are captured from it during the read.
template <class K = CGAL::Simple_cartesian<double>>
Point_cloud<K> read_point_cloud(const std::string& filename) {
  namespace fs = std::filesystem;
  const std::string quoted = "'" + filename + "'";
  std::error_code ec;
  if (!fs::exists(filename, ec)) throw File_error("cannot read " + quoted + ": no such file");
  if (!fs::is_regular_file(filename, ec))
    throw File_error("cannot read " + quoted + ": not a regular file");
  if (!std::ifstream(filename, std::ios::binary))
    throw File_error("cannot open " + quoted + " for reading");

  const std::string ext = internal::lower_extension(filename);
  if (ext != "xyz" && ext != "pwn" && ext != "ply" && ext != "off")
    throw File_error("cannot read " + quoted + ": unknown point cloud format " +
                     (ext.empty() ? std::string("(no extension)") : "'." + ext + "'") +
                     "; accepted: .xyz, .pwn, .ply, .off");

  Point_cloud<K> cloud;
  bool ok = false;
  std::string detail;
  {
    internal::Cerr_capture capture;
    if (ext == "off") {
      // The polygon-soup reader checks counts and knows every OFF variant,
      // unlike the point-set one (which skips bad lines, rejects COFF). It
      // fails on a last vertex line without a newline: add one.
      std::ostringstream text;
      text << std::ifstream(filename, std::ios::binary).rdbuf() << '\n';
      std::istringstream in(text.str());
      std::vector<std::vector<std::size_t>> faces;
      std::vector<CGAL::IO::Color> colors;
      ok = CGAL::IO::read_OFF(in, cloud.points, faces,
                              CGAL::parameters::vertex_normal_output_iterator(
                                  std::back_inserter(cloud.normals))
                                  .vertex_color_output_iterator(std::back_inserter(colors)));
      for (const auto& c : colors)
        cloud.colors.push_back({c.r() / 255.0, c.g() / 255.0, c.b() / 255.0});
      ok = ok && (cloud.normals.empty() || cloud.normals.size() == cloud.points.size()) &&
           (cloud.colors.empty() || cloud.colors.size() == cloud.points.size());
    } else {
      CGAL::Point_set_3<typename K::Point_3, typename K::Vector_3> ps;
      ok = CGAL::IO::read_point_set(filename, ps);
      if (ok) {
        cloud.points.assign(ps.points().begin(), ps.points().end());
        if (ps.has_normal_map()) cloud.normals.assign(ps.normals().begin(), ps.normals().end());
        if (ext == "ply") cloud.colors = internal::ply_colors(ps);
      }
    }
    detail = capture.detail();
  }
  if (!ok) {
    const char* format = ext == "off" ? "OFF" : ext == "ply" ? "PLY" : "XYZ";
    throw Corrupt_file(quoted + " is not a valid " + format + " file" + detail);
  }
  try {
    validate_point_cloud(cloud.points);
  } catch (const Invalid_input& e) {
    throw Invalid_input(quoted + ": " + e.what());
  }
  return cloud;
}

} // namespace Spherical_wavelet
} // namespace CGAL

#endif
