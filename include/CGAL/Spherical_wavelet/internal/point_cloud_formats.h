// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// Parsers of the point cloud formats read by read_point_cloud.h (XYZ/PWN,
// PLY, OFF), over bytes held in memory. Written for untrusted input: every
// count is checked against the bytes that remain before anything is reserved
// or looped over, every read is bounds-checked, nothing recurses, and every
// failure is a Format_error naming the line (or byte offset) at fault.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_POINT_CLOUD_FORMATS_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_POINT_CLOUD_FORMATS_H

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// A malformed file; the message is the reason, without the file name.
class Format_error : public std::runtime_error {
public:
  explicit Format_error(const std::string& what) : std::runtime_error(what) {}
};

/// What a parser extracts: coordinates, and normals / RGB colors in [0,1]
/// when the file has them (empty otherwise, else one per point).
struct Raw_cloud {
  std::vector<std::array<double, 3>> points, normals, colors;
};

// ------------------------------------------------------------------ text

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

/// Reads a text buffer line by line, counting lines for messages.
class Line_reader {
public:
  Line_reader(const char* begin, const char* end) : m_p(begin), m_end(end) {
    if (m_end - m_p >= 3 && std::memcmp(m_p, "\xEF\xBB\xBF", 3) == 0) m_p += 3; // UTF-8 byte order mark
  }
  /// The next line without its end-of-line characters; false at the end.
  bool next(std::string_view& line) {
    if (m_p >= m_end) return false;
    const char* e = static_cast<const char*>(std::memchr(m_p, '\n', std::size_t(m_end - m_p)));
    if (!e) e = m_end;
    line = std::string_view(m_p, std::size_t(e - m_p));
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    m_p = e < m_end ? e + 1 : m_end;
    ++m_line;
    return true;
  }
  /// The next line that is neither blank nor a `#` comment, with any
  /// trailing `# comment` removed when `strip_comments`.
  bool next_data(std::string_view& line, bool strip_comments = true) {
    while (next(line)) {
      if (strip_comments) {
        const std::size_t h = line.find('#');
        if (h != std::string_view::npos) line = line.substr(0, h);
      }
      std::size_t i = 0;
      while (i < line.size() && is_space(line[i])) ++i;
      if (i < line.size()) return true;
    }
    return false;
  }
  std::size_t line_number() const { return m_line; }
  const char* position() const { return m_p; }
  std::size_t remaining() const { return std::size_t(m_end - m_p); }
  std::string at() const { return "line " + std::to_string(m_line) + ": "; }

private:
  const char* m_p;
  const char* m_end;
  std::size_t m_line = 0;
};

/// Splits on white space into `out` (cleared); stops after `max` tokens plus one,
/// so that a line of a million tokens costs nothing but the scan.
inline void split(std::string_view line, std::vector<std::string_view>& out, std::size_t max = 64) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size() && out.size() <= max) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t b = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
}

/// Whole token as a double (decimal or scientific, optional sign, `nan`, `inf`).
inline bool to_double(std::string_view t, double& v) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty() || t.front() == '+') return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  // Out of range: the value's magnitude is beyond a double; keep it as inf so
  // that validation names the point instead of the parser.
  if (r.ec == std::errc::result_out_of_range && r.ptr == t.data() + t.size()) {
    v = (t.front() == '-') ? -HUGE_VAL : HUGE_VAL;
    return true;
  }
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

/// Whole token as a non-negative integer that fits in 63 bits.
inline bool to_count(std::string_view t, std::uint64_t& v) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty() || !(t.front() >= '0' && t.front() <= '9')) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size() && v < (std::uint64_t(1) << 63);
}

inline std::string quote_token(std::string_view t) {
  std::string s(t.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return "'" + s + (t.size() > 40 ? "...'" : "'");
}

inline double clamp01(double v) { return v >= 0 ? (v <= 1 ? v : 1.0) : 0.0; } // NaN -> 0

// ------------------------------------------------------------------ XYZ / PWN

/// One point per line, `x y z` or `x y z nx ny nz`; blank lines and `#`
/// comments skipped; a single integer on the first data line is a point
/// count (ignored). Normals are kept if any line has a non-zero one.
inline Raw_cloud parse_xyz(const char* begin, const char* end) {
  Raw_cloud c;
  Line_reader in(begin, end);
  std::string_view line;
  std::vector<std::string_view> tok;
  bool first = true, any_normal = false, six = false;
  while (in.next_data(line)) {
    split(line, tok, 6);
    if (first && tok.size() == 1) {
      std::uint64_t n;
      first = false;
      if (to_count(tok[0], n)) continue;
    }
    first = false;
    if (tok.size() != 3 && tok.size() != 6)
      throw Format_error(in.at() + "expected 3 numbers (x y z) or 6 (x y z nx ny nz), found " +
                         (tok.size() > 6 ? std::string("more than 6") : std::to_string(tok.size())));
    std::array<double, 6> v{};
    for (std::size_t i = 0; i < tok.size(); ++i)
      if (!to_double(tok[i], v[i])) throw Format_error(in.at() + "not a number: " + quote_token(tok[i]));
    c.points.push_back({v[0], v[1], v[2]});
    if (tok.size() == 6) {
      six = true;
      any_normal = any_normal || v[3] != 0 || v[4] != 0 || v[5] != 0;
    }
    c.normals.push_back({v[3], v[4], v[5]});
  }
  if (!six || !any_normal) c.normals.clear();
  return c;
}

// ------------------------------------------------------------------ PLY

enum class Ply_type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

inline bool ply_type(std::string_view s, Ply_type& t) {
  static const struct { const char* name; Ply_type type; } names[] = {
      {"char", Ply_type::int8},     {"int8", Ply_type::int8},       {"uchar", Ply_type::uint8},
      {"uint8", Ply_type::uint8},   {"short", Ply_type::int16},     {"int16", Ply_type::int16},
      {"ushort", Ply_type::uint16}, {"uint16", Ply_type::uint16},   {"int", Ply_type::int32},
      {"int32", Ply_type::int32},   {"uint", Ply_type::uint32},     {"uint32", Ply_type::uint32},
      {"float", Ply_type::float32}, {"float32", Ply_type::float32}, {"double", Ply_type::float64},
      {"float64", Ply_type::float64}};
  for (const auto& n : names)
    if (s == n.name) {
      t = n.type;
      return true;
    }
  return false;
}

inline std::size_t ply_size(Ply_type t) {
  switch (t) {
  case Ply_type::int8: case Ply_type::uint8: return 1;
  case Ply_type::int16: case Ply_type::uint16: return 2;
  case Ply_type::int32: case Ply_type::uint32: case Ply_type::float32: return 4;
  default: return 8;
  }
}

/// Color scale of an integer channel: its type's maximum (8-bit 255, 16-bit
/// 65535; 32-bit integers are taken as 0..255, the common use); 1 for floats.
inline double ply_color_scale(Ply_type t) {
  switch (t) {
  case Ply_type::int16: case Ply_type::uint16: return 65535.0;
  case Ply_type::float32: case Ply_type::float64: return 1.0;
  default: return 255.0;
  }
}

struct Ply_property {
  std::string name;
  Ply_type type = Ply_type::float32;
  bool list = false;
  Ply_type count_type = Ply_type::uint8;
};

struct Ply_element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Ply_property> properties;
};

/// Reads the scalars of a binary PLY body with the file's byte order,
/// independently of the machine's.
class Ply_binary_reader {
public:
  Ply_binary_reader(const char* p, const char* end, bool big_endian) : m_begin(p), m_p(p), m_end(end), m_big(big_endian) {}
  std::size_t remaining() const { return std::size_t(m_end - m_p); }
  double read(Ply_type t) {
    const std::size_t n = ply_size(t);
    if (remaining() < n)
      throw Format_error("the binary data ends early (at byte " + std::to_string(m_p - m_begin) + " of the body)");
    std::uint64_t u = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t b = static_cast<unsigned char>(m_p[m_big ? i : n - 1 - i]);
      u = (u << 8) | b;
    }
    m_p += n;
    switch (t) {
    case Ply_type::int8: return double(std::int8_t(std::uint8_t(u)));
    case Ply_type::uint8: return double(u);
    case Ply_type::int16: return double(std::int16_t(std::uint16_t(u)));
    case Ply_type::uint16: return double(u);
    case Ply_type::int32: return double(std::int32_t(std::uint32_t(u)));
    case Ply_type::uint32: return double(u);
    case Ply_type::float32: {
      const std::uint32_t w = std::uint32_t(u);
      float f;
      std::memcpy(&f, &w, 4);
      return double(f);
    }
    default: {
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
    }
  }
  void skip(std::uint64_t bytes) {
    if (bytes > remaining()) throw Format_error("the binary data ends early");
    m_p += bytes;
  }

private:
  const char* m_begin;
  const char* m_p;
  const char* m_end;
  bool m_big;
};

/// Reads the values of an ASCII PLY body, one white-space separated token at a time.
class Ply_ascii_reader {
public:
  Ply_ascii_reader(const char* p, const char* end, std::size_t first_line) : m_p(p), m_end(end), m_line(first_line) {}
  std::size_t remaining() const { return std::size_t(m_end - m_p); }
  double read(Ply_type t) {
    while (m_p < m_end && is_space(*m_p)) {
      if (*m_p == '\n') ++m_line;
      ++m_p;
    }
    if (m_p >= m_end) throw Format_error("line " + std::to_string(m_line) + ": the data ends early");
    const char* b = m_p;
    while (m_p < m_end && !is_space(*m_p)) ++m_p;
    const std::string_view tok(b, std::size_t(m_p - b));
    double v;
    if (!to_double(tok, v)) throw Format_error("line " + std::to_string(m_line) + ": not a number: " + quote_token(tok));
    if (t != Ply_type::float32 && t != Ply_type::float64 && v != std::floor(v))
      throw Format_error("line " + std::to_string(m_line) + ": not an integer: " + quote_token(tok));
    // A `float` property holds a float, whatever digits the text carries.
    return t == Ply_type::float32 && std::abs(v) <= 3.4e38 ? double(float(v)) : v;
  }

private:
  const char* m_p;
  const char* m_end;
  std::size_t m_line;
};

/// Reads (and discards) one element's values, or keeps the vertex's fields.
template <class Reader>
std::uint64_t ply_list_count(Reader& r, const Ply_property& p, const std::string& where) {
  const double n = r.read(p.count_type);
  // Each list entry takes at least one byte of the file.
  if (!(n >= 0) || n > double(r.remaining()))
    throw Format_error(where + "list '" + p.name + "' claims " + std::to_string(n) + " entries, more than the file holds");
  return std::uint64_t(n);
}

template <class Reader>
void ply_skip_element(Reader& r, const Ply_element& e) {
  if (e.properties.empty()) return; // no bytes, whatever the count
  for (std::uint64_t i = 0; i < e.count; ++i)
    for (const auto& p : e.properties) {
      if (!p.list) {
        r.read(p.type);
        continue;
      }
      const std::uint64_t n = ply_list_count(r, p, "element '" + e.name + "': ");
      for (std::uint64_t k = 0; k < n; ++k) r.read(p.type);
    }
}

inline void ply_skip_element(Ply_binary_reader& r, const Ply_element& e) {
  bool has_list = false;
  std::uint64_t size = 0;
  for (const auto& p : e.properties) {
    has_list = has_list || p.list;
    size += ply_size(p.type);
  }
  if (has_list) return ply_skip_element<Ply_binary_reader>(r, e);
  if (size != 0 && e.count > r.remaining() / size)
    throw Format_error("element '" + e.name + "' claims " + std::to_string(e.count) + " entries, more than the file holds");
  r.skip(e.count * size);
}

/// Header, then the elements up to the vertex one. Elements after it are not
/// read; an element without properties takes no bytes whatever its count.
inline Raw_cloud parse_ply(const char* begin, const char* end) {
  Line_reader in(begin, end);
  std::string_view line;
  std::vector<std::string_view> tok;
  if (!in.next(line) || line != "ply") throw Format_error("the first line is not 'ply'");
  enum class Format { none, ascii, binary_le, binary_be } format = Format::none;
  std::vector<Ply_element> elements;
  bool ended = false;
  while (in.next(line)) {
    split(line, tok, 8);
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    if (key == "end_header") {
      ended = true;
      break;
    }
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (tok.size() != 3 || format != Format::none) throw Format_error(in.at() + "bad 'format' line");
      if (tok[1] == "ascii") format = Format::ascii;
      else if (tok[1] == "binary_little_endian") format = Format::binary_le;
      else if (tok[1] == "binary_big_endian") format = Format::binary_be;
      else throw Format_error(in.at() + "unknown format " + quote_token(tok[1]));
      if (tok[2] != "1.0" && tok[2] != "1") throw Format_error(in.at() + "unknown PLY version " + quote_token(tok[2]));
    } else if (key == "element") {
      std::uint64_t n;
      if (tok.size() != 3) throw Format_error(in.at() + "expected 'element NAME COUNT'");
      if (!to_count(tok[2], n))
        throw Format_error(in.at() + "element count " + quote_token(tok[2]) + " is not a non-negative integer");
      elements.push_back({std::string(tok[1]), n, {}});
    } else if (key == "property") {
      if (elements.empty()) throw Format_error(in.at() + "a property before any element");
      Ply_property p;
      bool ok;
      if (tok.size() == 5 && tok[1] == "list") {
        p.list = true;
        ok = ply_type(tok[2], p.count_type) && ply_type(tok[3], p.type);
        ok = ok && p.count_type != Ply_type::float32 && p.count_type != Ply_type::float64;
        p.name = std::string(tok[4]);
      } else {
        ok = tok.size() == 3 && ply_type(tok[1], p.type);
        p.name = tok.size() == 3 ? std::string(tok[2]) : std::string();
      }
      if (!ok) throw Format_error(in.at() + "bad property line " + quote_token(line));
      for (const auto& q : elements.back().properties)
        if (q.name == p.name) throw Format_error(in.at() + "property '" + p.name + "' given twice");
      elements.back().properties.push_back(p);
    } else {
      throw Format_error(in.at() + "unknown header keyword " + quote_token(key));
    }
  }
  if (!ended) throw Format_error("no 'end_header' line");
  if (format == Format::none) throw Format_error("no 'format' line");

  std::size_t vi = elements.size();
  for (std::size_t i = 0; i < elements.size(); ++i)
    if (elements[i].name == "vertex") {
      vi = i;
      break;
    }
  if (vi == elements.size()) throw Format_error("no 'vertex' element");
  const Ply_element& v = elements[vi];

  // Fields of the vertex: -1 when absent.
  auto find = [&](const char* name) -> int {
    for (std::size_t i = 0; i < v.properties.size(); ++i)
      if (v.properties[i].name == name) {
        if (v.properties[i].list) throw Format_error("vertex property '" + std::string(name) + "' is a list");
        return int(i);
      }
    return -1;
  };
  const int x = find("x"), y = find("y"), z = find("z");
  if (x < 0 || y < 0 || z < 0) throw Format_error("the vertex element lacks one of the properties x, y, z");
  int n[3] = {find("nx"), find("ny"), find("nz")};
  const bool normals = n[0] >= 0 && n[1] >= 0 && n[2] >= 0;
  int rgb[3] = {-1, -1, -1};
  static const char* const color_names[][3] = {
      {"red", "green", "blue"}, {"r", "g", "b"}, {"diffuse_red", "diffuse_green", "diffuse_blue"}};
  for (const auto& names : color_names) {
    const int a = find(names[0]), b = find(names[1]), c = find(names[2]);
    if (a >= 0 && b >= 0 && c >= 0) {
      rgb[0] = a, rgb[1] = b, rgb[2] = c;
      break;
    }
  }
  const bool colors = rgb[0] >= 0;
  double scale[3] = {1, 1, 1};
  if (colors)
    for (int k = 0; k < 3; ++k) scale[k] = ply_color_scale(v.properties[std::size_t(rgb[k])].type);

  Raw_cloud c;
  auto read_vertices = [&](auto& r) {
    // Each vertex takes at least one byte per property (binary) or two (text:
    // a value and a separator, which the file's last value may lack).
    const bool text = format == Format::ascii;
    const std::uint64_t min_bytes = (text ? 2 : 1) * v.properties.size();
    if (v.count > (r.remaining() + (text ? 1 : 0)) / std::max<std::uint64_t>(min_bytes, 1))
      throw Format_error("the header claims " + std::to_string(v.count) + " vertices, more than the file's " +
                         std::to_string(r.remaining()) + " bytes of data can hold");
    c.points.resize(v.count);
    if (normals) c.normals.resize(v.count);
    if (colors) c.colors.resize(v.count);
    std::vector<double> f(v.properties.size());
    for (std::uint64_t i = 0; i < v.count; ++i) {
      for (std::size_t k = 0; k < v.properties.size(); ++k) {
        const Ply_property& p = v.properties[k];
        if (!p.list) {
          f[k] = r.read(p.type);
          continue;
        }
        const std::uint64_t m = ply_list_count(r, p, "vertex " + std::to_string(i) + ": ");
        for (std::uint64_t e = 0; e < m; ++e) r.read(p.type);
      }
      c.points[i] = {f[std::size_t(x)], f[std::size_t(y)], f[std::size_t(z)]};
      if (normals) c.normals[i] = {f[std::size_t(n[0])], f[std::size_t(n[1])], f[std::size_t(n[2])]};
      if (colors)
        for (int k = 0; k < 3; ++k) c.colors[i][std::size_t(k)] = clamp01(f[std::size_t(rgb[k])] / scale[k]);
    }
  };
  if (format == Format::ascii) {
    Ply_ascii_reader r(in.position(), end, in.line_number() + 1);
    for (std::size_t i = 0; i < vi; ++i) ply_skip_element(r, elements[i]);
    read_vertices(r);
  } else {
    Ply_binary_reader r(in.position(), end, format == Format::binary_be);
    for (std::size_t i = 0; i < vi; ++i) ply_skip_element(r, elements[i]);
    read_vertices(r);
  }
  return c;
}

// ------------------------------------------------------------------ OFF

/// `[ST][C][N][4]OFF` (prefixes in any order), ASCII, or binary (`OFF BINARY`,
/// big-endian, without colors or texture coordinates). Comments (`#`) and
/// blank lines are skipped; the faces are not read. A vertex line is
/// `x y z [w] [nx ny nz] [color] [s t]`; a color is 3 or 4 numbers, integers
/// in 0..255 or decimals in 0..1 (clamped).
inline Raw_cloud parse_off(const char* begin, const char* end) {
  Line_reader in(begin, end);
  std::string_view line;
  std::vector<std::string_view> tok;
  if (!in.next_data(line)) throw Format_error("the file has no 'OFF' header");
  split(line, tok, 8);
  std::string_view key = tok[0];
  if (key.size() < 3 || key.substr(key.size() - 3) != "OFF")
    throw Format_error(in.at() + "expected an OFF header (OFF, NOFF, COFF, ...), found " + quote_token(key));
  bool st = false, color = false, normal = false, homogeneous = false;
  for (std::string_view pre = key.substr(0, key.size() - 3); !pre.empty();) {
    bool* flag = nullptr;
    std::size_t len = 1;
    if (pre.substr(0, 2) == "ST") flag = &st, len = 2;
    else if (pre[0] == 'C') flag = &color;
    else if (pre[0] == 'N') flag = &normal;
    else if (pre[0] == '4') flag = &homogeneous;
    else if (pre[0] == 'n') throw Format_error(in.at() + "'nOFF' (a dimension other than 3) is not supported");
    if (!flag || *flag) throw Format_error(in.at() + "unknown OFF header " + quote_token(key));
    *flag = true;
    pre.remove_prefix(len);
  }
  std::size_t t = 1;
  const bool binary = tok.size() > 1 && tok[1] == "BINARY";
  if (binary) {
    if (tok.size() != 2) throw Format_error(in.at() + "unexpected text after 'BINARY'");
    if (color || st) throw Format_error("binary OFF with colors or texture coordinates is not supported");
    Ply_binary_reader r(in.position(), end, true);
    const double nv = r.read(Ply_type::int32);
    r.read(Ply_type::int32);
    r.read(Ply_type::int32);
    const std::size_t per = std::size_t(3 + homogeneous + 3 * normal);
    if (!(nv >= 0) || std::uint64_t(nv) > r.remaining() / (4 * per))
      throw Format_error("the header claims " + std::to_string(nv) + " vertices, more than the file holds");
    Raw_cloud c;
    c.points.resize(std::size_t(nv));
    if (normal) c.normals.resize(std::size_t(nv));
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      double f[7];
      for (std::size_t k = 0; k < per; ++k) f[k] = r.read(Ply_type::float32);
      const double w = homogeneous ? f[3] : 1.0;
      c.points[i] = {f[0] / w, f[1] / w, f[2] / w};
      if (normal) c.normals[i] = {f[3 + homogeneous], f[4 + homogeneous], f[5 + homogeneous]};
    }
    return c;
  }
  if (tok.size() == 1) { // the counts on the next data line
    if (!in.next_data(line)) throw Format_error("the file ends before the vertex count");
    split(line, tok, 8);
    t = 0;
  }
  std::uint64_t nv = 0, nf = 0;
  if (tok.size() < t + 2 || tok.size() > t + 3 || !to_count(tok[t], nv) || !to_count(tok[t + 1], nf))
    throw Format_error(in.at() + "expected the counts 'vertices faces [edges]' as non-negative integers");
  // A vertex line takes at least 6 bytes ("0 0 0\n").
  if (nv > in.remaining() / 6 + 1)
    throw Format_error("the header claims " + std::to_string(nv) + " vertices, more than the file's " +
                       std::to_string(in.remaining()) + " bytes can hold");
  const std::size_t base = std::size_t(3 + homogeneous + 3 * normal), tail = st ? 2 : 0;
  Raw_cloud c;
  c.points.resize(nv);
  if (normal) c.normals.resize(nv);
  if (color) c.colors.resize(nv);
  for (std::uint64_t i = 0; i < nv; ++i) {
    if (!in.next_data(line))
      throw Format_error("the file ends after " + std::to_string(i) + " of its " + std::to_string(nv) + " vertices");
    split(line, tok, 16);
    const std::size_t ncolor = tok.size() >= base + tail ? tok.size() - base - tail : 0;
    const bool ok = tok.size() >= base + tail && (color ? (ncolor == 3 || ncolor == 4) : ncolor == 0);
    if (!ok) {
      if (color && ncolor == 1) throw Format_error(in.at() + "color-map indices are not supported");
      throw Format_error(in.at() + "expected " + std::to_string(base + tail) + (color ? " numbers and a color" : " numbers") +
                         " for vertex " + std::to_string(i) + ", found " +
                         (tok.size() > 16 ? std::string("more than 16") : std::to_string(tok.size())));
    }
    double f[16];
    bool integers = true;
    for (std::size_t k = 0; k < tok.size(); ++k) {
      if (!to_double(tok[k], f[k])) throw Format_error(in.at() + "not a number: " + quote_token(tok[k]));
      if (k >= base && k < base + ncolor) integers = integers && tok[k].find_first_of(".eEnNiI") == std::string_view::npos;
    }
    const double w = homogeneous ? f[3] : 1.0;
    c.points[i] = {f[0] / w, f[1] / w, f[2] / w};
    if (normal) c.normals[i] = {f[3 + homogeneous], f[4 + homogeneous], f[5 + homogeneous]};
    if (color)
      for (std::size_t k = 0; k < 3; ++k) c.colors[i][k] = clamp01(integers ? f[base + k] / 255.0 : f[base + k]);
  }
  return c;
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
