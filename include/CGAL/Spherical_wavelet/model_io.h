// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file model_io.h
/// \ingroup PkgSphericalWaveletModel
/// \brief Reading and writing a `Multiresolution_model` as a versioned,
/// checksummed binary file (format: `doc/model_format.md`).
///
/// \code
///   write_model("kitten.swm", model);                  // atomic: temp file + rename
///   auto m = read_model("kitten.swm");                 // bit-identical coefficients
///   std::optional<Fit_report> r;
///   auto m2 = read_model("kitten.swm", &r);            // and the stored fit report, if any
/// \endcode
///
/// Light on purpose (no CGAL IO, no Surface_mesh): only `<fstream>`.
#ifndef CGAL_SPHERICAL_WAVELET_MODEL_IO_H
#define CGAL_SPHERICAL_WAVELET_MODEL_IO_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/fit_report_table.h>
#include <CGAL/Spherical_wavelet/internal/atomic_file.h>
#include <CGAL/Spherical_wavelet/internal/memory.h>

#include <CGAL/number_utils.h>

#include <boost/crc.hpp>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletModel
 *  @{ */

/// Version of the model file format written by `write_model` (the only one
/// `read_model` accepts).
constexpr std::uint32_t model_format_version = 1;

namespace internal {
namespace model_io {

// 0x89 (non-ASCII: not a text file) "SWM", then CR LF, ^Z, LF: a file mangled
// by a text-mode transfer fails the magic test instead of deeper down (the PNG trick).
constexpr unsigned char magic[8] = {0x89, 'S', 'W', 'M', '\r', '\n', 0x1a, '\n'};
constexpr std::uint32_t endianness_marker = 0x01020304u; // stored little-endian: bytes 04 03 02 01
constexpr std::uint32_t max_name_length = 255;
constexpr std::uint32_t max_channels = 64;
constexpr std::uint32_t max_sections = 1024;
constexpr std::uint32_t fit_report_tag = 0x52544946u; // bytes "FITR"
// The cloud's point count when the fit report measured a sample of it.
constexpr std::uint32_t fit_report_sample_tag = 0x53525246u; // bytes "FRRS"
constexpr std::size_t fit_report_row_bytes = 4 + 8 + 4 * 8;

/// CRC-32 (ISO-HDLC: zlib's, PNG's; reflected polynomial 0xEDB88320), Boost's.
using Crc32 = boost::crc_32_type;

/// CRC-32 of a buffer (used by the tests and by anyone checking a file by hand).
inline std::uint32_t crc32(const void* data, std::size_t n) {
  Crc32 c;
  c.process_bytes(data, n);
  return c.checksum();
}

inline bool host_is_little_endian() {
  const std::uint32_t one = 1;
  unsigned char c;
  std::memcpy(&c, &one, 1);
  return c == 1;
}

inline std::uint64_t f64_bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, 8);
  return u;
}
inline double bits_f64(std::uint64_t u) {
  double x;
  std::memcpy(&x, &u, 8);
  return x;
}

/// Little-endian, buffered, checksummed output, independent of the host's byte order.
class Writer {
public:
  explicit Writer(std::ostream& os) : os_(os), buf_(1 << 16) {}
  void u8(unsigned char v) {
    if (pos_ == buf_.size()) flush();
    buf_[pos_++] = v;
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8((unsigned char)(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    if (buf_.size() - pos_ < 8) flush(); // the hot path (coefficients) stays branch-light
    for (int i = 0; i < 8; ++i) buf_[pos_++] = (unsigned char)(v >> (8 * i));
  }
  void i32(std::int32_t v) { u32(std::uint32_t(v)); }
  void f64(double v) { u64(f64_bits(v)); }
  void bytes(const void* p, std::size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) u8(c[i]);
  }
  void str(const std::string& s) {
    u32(std::uint32_t(s.size()));
    bytes(s.data(), s.size());
  }
  /// Flushes, then appends the CRC-32 of everything written so far (not itself checksummed).
  void finish() {
    flush();
    const std::uint32_t c = crc_.checksum();
    unsigned char b[4] = {(unsigned char)c, (unsigned char)(c >> 8), (unsigned char)(c >> 16),
                          (unsigned char)(c >> 24)};
    os_.write(reinterpret_cast<const char*>(b), 4);
  }

private:
  void flush() {
    crc_.process_bytes(buf_.data(), pos_);
    os_.write(reinterpret_cast<const char*>(buf_.data()), std::streamsize(pos_));
    pos_ = 0;
  }
  std::ostream& os_;
  std::vector<unsigned char> buf_;
  std::size_t pos_ = 0;
  Crc32 crc_;
};

/// Reads the checksummed payload [0, size − 4) of a model file: every read is
/// bounds-checked against the file size (a truncated file fails here with the
/// field it stopped in), and the CRC is accumulated as bytes go by.
class Reader {
public:
  Reader(std::istream& is, std::uint64_t payload, const std::string& file)
      : is_(is), payload_(payload), file_(file), buf_(std::size_t(std::min<std::uint64_t>(payload, 1 << 20))) {}

  std::uint64_t offset() const { return offset_; }
  std::uint64_t remaining() const { return payload_ - offset_; }

  [[noreturn]] void truncated(const std::string& what, std::uint64_t need) const {
    throw Corrupt_file("model file '" + file_ + "' is truncated or corrupted: " + what + " needs " +
                       std::to_string(need) + " bytes at offset " + std::to_string(offset_) + " but only " +
                       std::to_string(remaining()) + " remain before the checksum");
  }
  void require(std::uint64_t n, const std::string& what) const {
    if (n > remaining()) truncated(what, n);
  }

  unsigned char u8(const char* what) {
    if (offset_ >= payload_) truncated(what, 1);
    if (pos_ == len_) refill();
    ++offset_;
    return buf_[pos_++];
  }
  std::uint32_t u32(const char* what) {
    require(4, what);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t(u8(what)) << (8 * i);
    return v;
  }
  std::uint64_t u64(const char* what) {
    require(8, what);
    std::uint64_t v = 0;
    if (len_ - pos_ >= 8) { // hot path: the coefficients
      for (int i = 0; i < 8; ++i) v |= std::uint64_t(buf_[pos_ + std::size_t(i)]) << (8 * i);
      pos_ += 8;
      offset_ += 8;
      return v;
    }
    for (int i = 0; i < 8; ++i) v |= std::uint64_t(u8(what)) << (8 * i);
    return v;
  }
  std::int32_t i32(const char* what) { return std::int32_t(u32(what)); }
  double f64(const char* what) { return bits_f64(u64(what)); }
  /// `count` doubles into `out`: the bulk path for the coefficients (a memcpy
  /// per buffer on little-endian hosts instead of a call per value).
  void f64s(double* out, std::size_t count, const char* what) {
    require(std::uint64_t(count) * 8, what);
    while (count > 0) {
      if (pos_ == len_) refill();
      const std::size_t k = std::min(count, (len_ - pos_) / 8);
      if (k == 0) { // a value straddles two buffers
        *out++ = f64(what);
        --count;
        continue;
      }
      if (host_is_little_endian()) {
        std::memcpy(out, buf_.data() + pos_, 8 * k);
      } else {
        for (std::size_t i = 0; i < k; ++i) {
          std::uint64_t v = 0;
          for (int b = 0; b < 8; ++b) v |= std::uint64_t(buf_[pos_ + 8 * i + std::size_t(b)]) << (8 * b);
          out[i] = bits_f64(v);
        }
      }
      pos_ += 8 * k;
      offset_ += 8 * k;
      out += k;
      count -= k;
    }
  }
  std::string str(const char* what, std::uint32_t max_length) {
    const std::uint32_t n = u32(what);
    if (n > max_length)
      throw Corrupt_file("model file '" + file_ + "' is corrupted: " + what + " has length " + std::to_string(n) +
                         " (at most " + std::to_string(max_length) + " allowed)");
    require(n, what);
    std::string s(n, '\0');
    for (std::uint32_t i = 0; i < n; ++i) s[i] = char(u8(what));
    return s;
  }
  void skip(std::uint64_t n, const char* what) {
    require(n, what);
    for (std::uint64_t i = 0; i < n; ++i) u8(what);
  }
  std::uint32_t crc() const { return crc_.checksum(); }

private:
  void refill() {
    const std::uint64_t left_in_file = payload_ - offset_; // > 0 here
    const std::size_t want = std::size_t(std::min<std::uint64_t>(buf_.size(), left_in_file));
    is_.read(reinterpret_cast<char*>(buf_.data()), std::streamsize(want));
    if (std::size_t(is_.gcount()) != want)
      throw File_error("cannot read model file '" + file_ + "': read error at offset " + std::to_string(offset_));
    crc_.process_bytes(buf_.data(), want);
    pos_ = 0;
    len_ = want;
  }
  std::istream& is_;
  std::uint64_t payload_;
  std::uint64_t offset_ = 0;
  std::string file_;
  std::vector<unsigned char> buf_;
  std::size_t pos_ = 0, len_ = 0;
  Crc32 crc_;
};

/// A string read from a file, fit for a one-line message: bytes outside
/// printable ASCII shown as '?'.
inline std::string printable(std::string s) {
  for (char& c : s)
    if (!(c >= ' ' && c < 127)) c = '?';
  return s;
}

inline bool valid_channel_name(const std::string& s) {
  if (s.empty() || s.size() > max_name_length) return false;
  for (char c : s)
    if (!(c > ' ' && c < 127)) return false; // printable ASCII, no blanks: the CLI prints them
  return true;
}

template <class P>
std::array<double, 3> xyz(const P& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

/// The first reason why `model` (with `report`, when given) cannot be stored, or
/// "": what `write_model` refuses and `read_model` reports as a corrupted file.
/// `check_coefficients` false skips the pass over every coefficient (`read_model`
/// checks them as they arrive).
template <class K>
std::string first_problem(const Multiresolution_model<K>& model, const Fit_report* report,
                          bool check_coefficients = true) {
  const int c = model.coarsest_level(), J = model.finest_level();
  const std::size_t n = number_of_facets(J);
  if (!model.has_built_in_weighting())
    return "the model's weights ('" + printable(model.weighting()) +
           "') come from a policy of the caller's, and a model file holds only the built-in weightings (" +
           internal::built_in_weighting_list() + " at 128 bits): such a model lives in memory only";
  if (model.geometry.size() != n) return "geometry has the wrong number of coefficients";
  if (model.channels.size() > max_channels) return "too many channels (" + std::to_string(model.channels.size()) + ")";
  for (const auto& [name, ch] : model.channels) {
    if (!valid_channel_name(name))
      return "channel name '" + printable(name) + "' is not 1-255 printable characters without blanks";
    if (ch.coarsest_level() != c || ch.finest_level() != J || ch.size() != n)
      return "channel '" + name + "' spans levels " + std::to_string(ch.coarsest_level()) + ".." +
             std::to_string(ch.finest_level()) + ", the geometry " + std::to_string(c) + ".." + std::to_string(J);
  }
  auto finite = [](double x) { return std::isfinite(x); };
  for (std::size_t i = 0; i < n && check_coefficients; ++i) {
    const auto p = xyz(model.geometry.data()[i]);
    if (!finite(p[0]) || !finite(p[1]) || !finite(p[2]))
      return "geometry coefficient " + std::to_string(i) + " is not finite";
  }
  for (const auto& [name, ch] : model.channels)
    for (std::size_t i = 0; i < n && check_coefficients; ++i)
      for (double x : ch.data()[i])
        if (!finite(x)) return "channel '" + name + "' coefficient " + std::to_string(i) + " is not finite";
  for (double x : model.center)
    if (!finite(x)) return "center is not finite";
  if (!finite(model.radius) || model.radius < 0) return "radius is negative or not finite";
  for (int i = 0; i < 3; ++i)
    if (!finite(model.bbox[i]) || !finite(model.bbox[i + 3]) || model.bbox[i] > model.bbox[i + 3])
      return "bounding box is not finite or has min > max";
  if (report) {
    if (!finite(report->bbox_diagonal)) return "fit report diagonal is not finite";
    for (const auto& l : report->levels)
      if (!finite(l.mean) || !finite(l.rms) || !finite(l.p99) || !finite(l.max))
        return "fit report of level " + std::to_string(l.level) + " is not finite";
  }
  return "";
}

} // namespace model_io
} // namespace internal

/// \brief Writes `model` (and optionally a fit report) to `file` in the model
/// format of `doc/model_format.md`, atomically: the data goes to a temporary
/// sibling that is renamed onto `file` only when complete, so `file` is either
/// untouched or the whole new model.
///
/// \param file  output path (any extension; `.swm` is the convention)
/// \param model the model; its channels must span the same levels as its geometry
/// \param report optional fit report stored as an extra section (`info` prints it)
/// \throws Invalid_input when the model cannot be represented (a weighting that is
///         not built in, such as a `Face_area_map`'s,
///         channel levels differing from the geometry's, bad channel name,
///         non-finite coefficient or bounding value): nothing is written
/// \throws File_error when the file cannot be created or written
template <class K>
void write_model(const std::string& file, const Multiresolution_model<K>& model, const Fit_report* report = nullptr) {
  namespace io = internal::model_io;
  const int c = model.coarsest_level(), J = model.finest_level();
  const std::size_t n = number_of_facets(J);
  const std::string who = "write_model('" + file + "'): ";
  // Refuse up front what read_model would reject: a file we write always reads back.
  const std::string problem = io::first_problem(model, report);
  if (!problem.empty()) throw Invalid_input(who + problem);

  internal::write_file_atomically(file, [&](std::ostream& os) {
    io::Writer w(os);
    w.bytes(io::magic, 8);
    w.u32(model_format_version);
    w.u32(io::endianness_marker);
    w.i32(c);
    w.i32(J);
    w.u64(n);
    w.u64(model.input_points);
    for (double x : model.center) w.f64(x);
    w.f64(model.radius);
    for (double x : model.bbox) w.f64(x);
    w.str(model.weighting());
    w.u32(std::uint32_t(model.channels.size()));
    for (const auto& [name, ch] : model.channels) {
      (void)ch;
      w.str(name);
      w.u32(3); // components per value
    }
    for (const auto& p : model.geometry.data())
      for (double x : io::xyz(p)) w.f64(x);
    for (const auto& [name, ch] : model.channels) {
      (void)name;
      for (const auto& v : ch.data())
        for (double x : v) w.f64(x);
    }
    const bool sampled = report && report->number_of_input_points > report->number_of_points;
    w.u32(report ? (sampled ? 2u : 1u) : 0u); // sections
    if (report) {
      w.u32(io::fit_report_tag);
      w.u64(8 + 8 + 4 + report->levels.size() * io::fit_report_row_bytes);
      w.u64(report->number_of_points);
      w.f64(report->bbox_diagonal);
      w.u32(std::uint32_t(report->levels.size()));
      for (const auto& l : report->levels) {
        w.i32(l.level);
        w.u64(l.faces);
        w.f64(l.mean);
        w.f64(l.rms);
        w.f64(l.p99);
        w.f64(l.max);
      }
    }
    if (sampled) {
      w.u32(io::fit_report_sample_tag);
      w.u64(8);
      w.u64(report->number_of_input_points);
    }
    w.finish();
  });
}

/// \brief Reads a model written by `write_model`, validating everything:
/// magic, format version, byte order, levels (≤ `maximum_supported_level`,
/// sizes consistent with them), known weighting, channel table, finite values,
/// bounding box, every section's bounds, and the CRC-32 of the whole file.
///
/// \tparam K kernel of the returned model; coefficients come back bit-identical
///         for kernels with `double` coordinates
/// \param file   path of the model file
/// \param report when non-null, receives the stored fit report, or `std::nullopt`
///               when the file has none
/// \returns the model
/// \throws File_error   the file is missing, a directory, or unreadable
/// \throws Corrupt_file (a File_error) the file is not a model file, has another
///         format version, is truncated, or fails a check; `what()` is one line
///         naming the file and the first problem found
/// \throws Memory_limit_exceeded the coefficients would not fit in memory
template <class K = CGAL::Simple_cartesian<double>>
Multiresolution_model<K> read_model(const std::string& file, std::optional<Fit_report>* report = nullptr) {
  namespace io = internal::model_io;
  auto corrupt = [&](const std::string& what) -> Corrupt_file {
    return Corrupt_file("model file '" + file + "' is corrupted: " + what);
  };
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(file, ec);
  if (ec) throw File_error("cannot open model file '" + file + "': " + ec.message());
  if (std::filesystem::is_directory(st))
    throw File_error("cannot read model file '" + file + "': it is a directory");
  std::ifstream is(file, std::ios::binary);
  if (!is) throw File_error("cannot open model file '" + file + "': " + std::strerror(errno));
  is.seekg(0, std::ios::end);
  const std::streamoff end = is.tellg();
  if (end < 0) throw File_error("cannot read model file '" + file + "'");
  const std::uint64_t size = std::uint64_t(end);
  is.seekg(0);

  // The first 16 bytes never change across versions: magic, version, byte order.
  unsigned char head[16] = {};
  is.read(reinterpret_cast<char*>(head), std::streamsize(std::min<std::uint64_t>(16, size)));
  if (size < 8 || std::memcmp(head, io::magic, 8) != 0)
    throw Corrupt_file("'" + file + "' is not a Spherical_wavelet model file (bad magic number)");
  if (size < 16 + 4)
    throw Corrupt_file("model file '" + file + "' is truncated: " + std::to_string(size) + " bytes");
  const std::uint32_t marker = std::uint32_t(head[12]) | std::uint32_t(head[13]) << 8 |
                               std::uint32_t(head[14]) << 16 | std::uint32_t(head[15]) << 24;
  if (marker == 0x04030201u)
    throw Corrupt_file("model file '" + file + "' was written big-endian, which this format does not allow");
  if (marker != io::endianness_marker) throw corrupt("bad byte-order marker");
  const std::uint32_t version =
      std::uint32_t(head[8]) | std::uint32_t(head[9]) << 8 | std::uint32_t(head[10]) << 16 | std::uint32_t(head[11]) << 24;
  if (version != model_format_version)
    throw Corrupt_file("model file '" + file + "' has format version " + std::to_string(version) +
                       ", this build reads version " + std::to_string(model_format_version));

  is.clear();
  is.seekg(0);
  io::Reader r(is, size - 4, file);
  r.skip(16, "header");
  const int c = r.i32("coarsest level");
  const int J = r.i32("finest level");
  if (c < 0 || J < c || J > maximum_supported_level)
    throw corrupt("levels " + std::to_string(c) + ".." + std::to_string(J) + " are not 0 <= coarsest <= finest <= " +
                  std::to_string(maximum_supported_level));
  const std::uint64_t n = r.u64("value count");
  if (n != number_of_facets(J))
    throw corrupt("value count " + std::to_string(n) + " is not 20*4^" + std::to_string(J) + " = " +
                  std::to_string(number_of_facets(J)));

  Multiresolution_model<K> m;
  m.input_points = std::size_t(r.u64("input point count"));
  for (double& x : m.center) x = r.f64("center");
  m.radius = r.f64("radius");
  for (double& x : m.bbox) x = r.f64("bounding box");
  const std::string weighting = r.str("weighting name", io::max_name_length);
  const std::uint32_t nch = r.u32("channel count");
  if (nch > io::max_channels)
    throw corrupt(std::to_string(nch) + " channels (at most " + std::to_string(io::max_channels) + ")");
  std::vector<std::string> names;
  for (std::uint32_t i = 0; i < nch; ++i) {
    names.push_back(r.str("channel name", io::max_name_length));
    const std::uint32_t comp = r.u32("channel components");
    if (comp != 3)
      throw corrupt("channel '" + io::printable(names.back()) + "' has " + std::to_string(comp) + " components (3 expected)");
  }
  // Before allocating anything big: does the file hold the announced coefficients?
  const std::uint64_t coeff_bytes = (1 + std::uint64_t(nch)) * n * 24;
  r.require(coeff_bytes + 4, "the coefficients (" + std::to_string(1 + nch) + " x " + std::to_string(n) + " values)");
  internal::check_memory((1 + std::uint64_t(nch)) * n * sizeof(typename K::Point_3), 0,
                         "reading model file '" + file + "'");

  // Semantic problems are reported after the checksum: a checksum failure is
  // the better diagnosis when both happen.
  std::string deferred;
  auto defer = [&](const std::string& what) { // the first problem found ("" is none)
    if (deferred.empty()) deferred = what;
  };
  // Coefficients are read in blocks of doubles, then turned into values.
  constexpr std::size_t block = 4096; // values per block
  std::vector<double> tmp(3 * block);
  // finiteness checked as the values arrive (first_problem below skips that pass)
  auto read_values = [&](const std::string& what, const auto& dst) {
    for (std::size_t i0 = 0; i0 < n; i0 += block) {
      const std::size_t k = std::min<std::size_t>(block, std::size_t(n) - i0);
      r.f64s(tmp.data(), 3 * k, "coefficients");
      for (std::size_t i = 0; i < k; ++i) {
        const double* v = tmp.data() + 3 * i;
        if (deferred.empty() && !(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
          defer(what + " coefficient " + std::to_string(i0 + i) + " is not finite");
        dst(i0 + i, v);
      }
    }
  };
  m.geometry = Multiresolution_coefficients<typename K::Point_3>(c, J);
  auto& g = m.geometry.data();
  read_values("geometry", [&](std::size_t i, const double* v) { g[i] = typename K::Point_3(v[0], v[1], v[2]); });
  for (const std::string& name : names) {
    if (m.channels.count(name)) defer("channel '" + io::printable(name) + "' appears twice");
    Multiresolution_coefficients<Channel_value> ch(c, J);
    auto& d = ch.data();
    read_values("channel '" + io::printable(name) + "'", [&](std::size_t i, const double* v) { d[i] = {v[0], v[1], v[2]}; });
    m.channels[name] = std::move(ch);
  }

  std::optional<Fit_report> rep;
  const std::uint32_t nsec = r.u32("section count");
  if (nsec > io::max_sections) throw corrupt(std::to_string(nsec) + " sections");
  for (std::uint32_t s = 0; s < nsec; ++s) {
    const std::uint32_t tag = r.u32("section tag");
    const std::uint64_t len = r.u64("section length");
    r.require(len, "section " + std::to_string(s));
    if (tag == io::fit_report_tag && !rep) {
      if (len < 20 || (len - 20) % io::fit_report_row_bytes != 0) throw corrupt("fit report section has a bad length");
      Fit_report fr;
      fr.number_of_points = std::size_t(r.u64("fit report"));
      fr.number_of_input_points = fr.number_of_points;
      fr.bbox_diagonal = r.f64("fit report");
      const std::uint32_t rows = r.u32("fit report");
      if (std::uint64_t(rows) * io::fit_report_row_bytes != len - 20)
        throw corrupt("fit report section length disagrees with its row count");
      for (std::uint32_t i = 0; i < rows; ++i) {
        Level_fit_error l;
        l.level = r.i32("fit report");
        l.faces = std::size_t(r.u64("fit report"));
        l.mean = r.f64("fit report");
        l.rms = r.f64("fit report");
        l.p99 = r.f64("fit report");
        l.max = r.f64("fit report");
        l.set_relative(fr.bbox_diagonal);
        fr.levels.push_back(l);
      }
      rep = std::move(fr);
    } else if (tag == io::fit_report_sample_tag && len == 8 && rep) {
      const std::uint64_t total = r.u64("fit report sample");
      if (total < rep->number_of_points) defer("fit report sample is larger than its cloud");
      rep->number_of_input_points = std::size_t(total);
    } else {
      r.skip(len, "section"); // unknown (newer) or repeated section: ignored, but checksummed
    }
  }
  if (r.remaining() != 0) throw corrupt(std::to_string(r.remaining()) + " unexpected bytes before the checksum");

  unsigned char cb[4];
  is.read(reinterpret_cast<char*>(cb), 4);
  if (is.gcount() != 4) throw File_error("cannot read model file '" + file + "': read error at the checksum");
  const std::uint32_t stored =
      std::uint32_t(cb[0]) | std::uint32_t(cb[1]) << 8 | std::uint32_t(cb[2]) << 16 | std::uint32_t(cb[3]) << 24;
  if (stored != r.crc()) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "checksum mismatch (stored %08x, computed %08x)", unsigned(stored), unsigned(r.crc()));
    throw corrupt(buf);
  }

  if (is_built_in_weighting(weighting))
    m.set_weighting(weighting);
  else
    defer("unknown weighting '" + io::printable(weighting) + "'");
  defer(io::first_problem(m, rep ? &*rep : nullptr, false)); // what write_model refuses
  if (!deferred.empty()) throw corrupt(deferred);
  if (report) *report = std::move(rep);
  return m;
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
