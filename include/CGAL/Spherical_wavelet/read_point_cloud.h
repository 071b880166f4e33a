// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file read_point_cloud.h
/// \ingroup PkgSphericalWaveletInput
/// \brief Reads a point cloud (`.xyz`, `.pwn`, `.ply`, `.off`), keeping normals
/// and colors when the file has them, and validates it.
///
/// The package parses these formats itself (internal/point_cloud_formats.h)
/// rather than through CGAL's IO: the files come from scanners and other
/// programs and may be truncated or malformed, and every malformed file must
/// end in a clear `Corrupt_file`, never in a crash, a hang or an exhausted memory.
#ifndef CGAL_SPHERICAL_WAVELET_READ_POINT_CLOUD_H
#define CGAL_SPHERICAL_WAVELET_READ_POINT_CLOUD_H

#include <CGAL/Spherical_wavelet/Point_cloud.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/memory.h>
#include <CGAL/Spherical_wavelet/internal/point_cloud_formats.h>
#include <CGAL/Spherical_wavelet/validate_point_cloud.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletInput
 *  @{ */

/// The extension of `filename` in lower case, without the dot (`std::filesystem`'s
/// rule: "a/b.PLY" gives "ply"; "a/.ply" and "a/b" give ""): what the readers
/// dispatch on.
inline std::string lower_case_extension(const std::string& filename) {
  std::string ext = std::filesystem::path(filename).extension().string();
  if (!ext.empty()) ext.erase(0, 1); // the dot
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

namespace internal {

inline bool is_point_cloud_format(const std::string& f) { return f == "xyz" || f == "pwn" || f == "ply" || f == "off"; }

template <class K>
Point_cloud<K> parse_point_cloud(const char* begin, const char* end, const std::string& format,
                                 const std::string& name) {
  Raw_cloud raw;
  try {
    if (format == "off") raw = parse_off(begin, end);
    else if (format == "ply") raw = parse_ply(begin, end);
    else raw = parse_xyz(begin, end);
  } catch (const Format_error& e) {
    const char* f = format == "off" ? "OFF" : format == "ply" ? "PLY" : "XYZ";
    throw Corrupt_file(name + " is not a valid " + f + " file: " + e.what());
  }
  Point_cloud<K> cloud;
  using FT = typename K::FT;
  cloud.points.reserve(raw.points.size());
  for (const auto& p : raw.points) cloud.points.emplace_back(FT(p[0]), FT(p[1]), FT(p[2]));
  cloud.normals.reserve(raw.normals.size());
  for (const auto& n : raw.normals) cloud.normals.emplace_back(FT(n[0]), FT(n[1]), FT(n[2]));
  cloud.colors = std::move(raw.colors);
  try {
    validate_point_cloud(cloud.points);
  } catch (const Invalid_input& e) {
    throw Invalid_input(name + ": " + e.what());
  }
  return cloud;
}

} // namespace internal

/// \brief Reads a point cloud file and validates it.
///
/// Formats, chosen by the (case-insensitive) extension:
/// - `.xyz`, `.pwn`: one point per line, `x y z` or `x y z nx ny nz`; blank
///   lines and `#` comments are skipped, a single integer on the first line (a
///   point count) is ignored; normals are kept if at least one line has a
///   non-zero normal (lines without one then get a zero normal);
/// - `.ply` (ASCII, binary little- or big-endian): the `vertex` element, with
///   coordinates of any PLY scalar type; normals from `nx ny nz`; colors from
///   `red green blue` (or `r g b`, `diffuse_red …`): 8-bit and 32-bit integer
///   channels are divided by 255, 16-bit ones by 65535, float channels are
///   taken as [0,1]; all are clamped to [0,1]. Other elements are skipped;
/// - `.off` (`OFF` with the optional prefixes `ST`, `C`, `N`, `4`; ASCII, or
///   binary `OFF BINARY` without colors): the vertices, with their normals and
///   colors (3 or 4 numbers, integers 0..255 or decimals 0..1, clamped) when
///   present; faces are not read.
///
/// Malformed input of any kind (bad header, counts larger than the file can
/// hold, short or overlong lines, non-numbers, a truncated binary body) is
/// reported as `Corrupt_file`, with the line or the reason; the file is read
/// into memory once (guarded like every large allocation of the package).
///
/// \tparam K a CGAL kernel.
/// \param filename path of the file.
/// \return the cloud, already checked by `validate_point_cloud()`; `normals` and
///         `colors` are empty when the file has none.
/// \throws File_error the file is missing, is not a regular file, cannot be
///         opened or read, or has an unknown extension (the message lists the
///         accepted ones).
/// \throws Corrupt_file the file does not parse in its format (the message says why).
/// \throws Memory_limit_exceeded the file is larger than the memory available.
/// \throws Invalid_input the cloud fails `validate_point_cloud()` (non-finite
///         coordinates, fewer than 4 distinct points, coplanar...; message
///         prefixed with the file name).
template <class K = CGAL::Simple_cartesian<double>>
Point_cloud<K> read_point_cloud(const std::string& filename) {
  namespace fs = std::filesystem;
  const std::string quoted = "'" + filename + "'";
  std::error_code ec;
  if (!fs::exists(filename, ec)) throw File_error("cannot read " + quoted + ": no such file");
  if (!fs::is_regular_file(filename, ec))
    throw File_error("cannot read " + quoted + ": not a regular file");
  std::ifstream in(filename, std::ios::binary);
  if (!in) throw File_error("cannot open " + quoted + " for reading");

  const std::string ext = lower_case_extension(filename);
  if (!internal::is_point_cloud_format(ext))
    throw File_error("cannot read " + quoted + ": unknown point cloud format " +
                     (ext.empty() ? std::string("(no extension)") : "'." + ext + "'") +
                     "; accepted: .xyz, .pwn, .ply, .off");

  const std::uintmax_t size = fs::file_size(filename, ec);
  if (ec) throw File_error("cannot read " + quoted + ": " + ec.message());
  internal::check_memory(std::uint64_t(size), 0, "reading " + quoted);
  std::vector<char> bytes(static_cast<std::size_t>(size));
  if (size != 0 && !in.read(bytes.data(), std::streamsize(size)))
    throw File_error("cannot read " + quoted + ": read error");
  return internal::parse_point_cloud<K>(bytes.data(), bytes.data() + bytes.size(), ext, quoted);
}

/// \brief Reads a point cloud in the given format from a stream and validates
/// it; formats and errors as for `read_point_cloud(filename)`.
/// \param in the stream, read to its end (open it in binary mode for binary PLY or OFF).
/// \param format `"xyz"`, `"pwn"`, `"ply"` or `"off"` (case-insensitive).
/// \param name how messages name the input.
/// \throws File_error unknown format, or the stream fails.
template <class K = CGAL::Simple_cartesian<double>>
Point_cloud<K> read_point_cloud(std::istream& in, std::string format, const std::string& name = "input") {
  std::transform(format.begin(), format.end(), format.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (!internal::is_point_cloud_format(format))
    throw File_error("cannot read " + name + ": unknown point cloud format '" + format + "'; accepted: xyz, pwn, ply, off");
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw File_error("cannot read " + name + ": read error");
  return internal::parse_point_cloud<K>(bytes.data(), bytes.data() + bytes.size(), format, name);
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
