// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: read_model (model_io.h) on arbitrary bytes. read_model reads a
// file, so each input goes through a scratch file (in /dev/shm when present).
//
// Each input is read twice: as given, and with its last 4 bytes replaced by
// the CRC-32 of the rest, so that mutations also reach the checks that come
// after the checksum.
//
// Checked on every read:
// - the only exceptions are the package's (Error and its subclasses), each
//   with a one-line message; anything else escapes and is reported as a crash;
// - a model that read_model accepts is accepted by write_model (which refuses
//   whatever the reader would reject), reads back identical (every field,
//   every coefficient bit, the fit report), and writing it again gives the
//   same bytes.
#include "fuzz_support.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spherical_wavelet/model_io.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <optional>
#include <string>

namespace {

namespace SW = CGAL::Spherical_wavelet;
using K = CGAL::Simple_cartesian<double>;
using Model = SW::Multiresolution_model<K>;
using sw_fuzz::same_bits;

void check_same_report(const std::optional<SW::Fit_report>& a, const std::optional<SW::Fit_report>& b) {
  SW_FUZZ_CHECK(a.has_value() == b.has_value(), "fit report lost or gained in the round trip");
  if (!a) return;
  SW_FUZZ_CHECK(a->number_of_points == b->number_of_points && a->number_of_input_points == b->number_of_input_points &&
                    same_bits(a->bbox_diagonal, b->bbox_diagonal) && a->levels.size() == b->levels.size(),
                "fit report header differs after the round trip");
  for (std::size_t i = 0; i < a->levels.size(); ++i) {
    const auto &x = a->levels[i], &y = b->levels[i];
    SW_FUZZ_CHECK(x.level == y.level && x.faces == y.faces && same_bits(x.mean, y.mean) && same_bits(x.rms, y.rms) &&
                      same_bits(x.p99, y.p99) && same_bits(x.max, y.max),
                  "fit report row " + std::to_string(i) + " differs after the round trip");
  }
}

void check_same_model(const Model& a, const Model& b) {
  SW_FUZZ_CHECK(a.coarsest_level() == b.coarsest_level() && a.finest_level() == b.finest_level(), "levels differ");
  SW_FUZZ_CHECK(a.weighting() == b.weighting(), "weighting differs");
  SW_FUZZ_CHECK(a.input_points == b.input_points, "input point count differs");
  for (int i = 0; i < 3; ++i) SW_FUZZ_CHECK(same_bits(a.center[i], b.center[i]), "center differs");
  SW_FUZZ_CHECK(same_bits(a.radius, b.radius), "radius differs");
  for (int i = 0; i < 6; ++i) SW_FUZZ_CHECK(same_bits(a.bbox[i], b.bbox[i]), "bounding box differs");
  const auto &ga = a.geometry.data(), &gb = b.geometry.data();
  SW_FUZZ_CHECK(ga.size() == gb.size(), "geometry size differs");
  for (std::size_t i = 0; i < ga.size(); ++i)
    for (int k = 0; k < 3; ++k)
      SW_FUZZ_CHECK(same_bits(ga[i][k], gb[i][k]), "geometry coefficient " + std::to_string(i) + " differs");
  SW_FUZZ_CHECK(a.channels.size() == b.channels.size(), "channel count differs");
  for (const auto& [name, ch] : a.channels) {
    const auto it = b.channels.find(name);
    SW_FUZZ_CHECK(it != b.channels.end(), "channel '" + name + "' lost");
    const auto &da = ch.data(), &db = it->second.data();
    SW_FUZZ_CHECK(ch.coarsest_level() == it->second.coarsest_level() && ch.finest_level() == it->second.finest_level() &&
                      da.size() == db.size(),
                  "channel '" + name + "' levels differ");
    for (std::size_t i = 0; i < da.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k)
        SW_FUZZ_CHECK(same_bits(da[i][k], db[i][k]), "channel '" + name + "' coefficient differs");
  }
}

void check_input(const std::string& bytes) {
  sw_fuzz::Scratch_file in("input.swm"), out("output.swm"), again("again.swm");
  sw_fuzz::write_bytes(in.path, bytes.data(), bytes.size());
  std::optional<SW::Fit_report> report;
  Model m;
  try {
    m = SW::read_model<K>(in.path, &report);
  } catch (const SW::Error& e) {
    sw_fuzz::check_error_message(e);
    return;
  }
  // Accepted: the round trip must hold. Any exception from here on is a finding.
  std::optional<SW::Fit_report> report2;
  Model m2;
  try {
    SW::write_model(out.path, m, report ? &*report : nullptr);
    m2 = SW::read_model<K>(out.path, &report2);
    SW::write_model(again.path, m2, report2 ? &*report2 : nullptr);
  } catch (const std::exception& e) {
    sw_fuzz::fail(__FILE__, __LINE__, std::string("round trip of an accepted model failed: ") + e.what());
  }
  check_same_model(m, m2);
  check_same_report(report, report2);
  SW_FUZZ_CHECK(sw_fuzz::read_bytes(out.path) == sw_fuzz::read_bytes(again.path), "writing is not deterministic");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  check_input(bytes);
  if (size >= 20) {
    const std::uint32_t crc = SW::internal::model_io::crc32(bytes.data(), size - 4);
    std::string fixed = bytes;
    for (int i = 0; i < 4; ++i) fixed[size - 4 + std::size_t(i)] = char((crc >> (8 * i)) & 0xff);
    if (fixed != bytes) check_input(fixed);
  }
  return 0;
}
