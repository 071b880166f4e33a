// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file name_tables.h
/// \ingroup PkgSphericalWaveletModel
/// \brief Run-time names of the package's choices (what a command line or a
/// configuration file gives as text), one table per choice, next to the choice
/// itself (`fitting_method_names()` and `matching_names()` in Fitted_dome.h,
/// `level_scaling_names()` in Denoise_report.h, `vertex_placement_names()` and
/// `rugosity_measure_names()` in selective_fusion.h), and the two lookups every
/// reader of such text needs.
///
/// \code
///   namespace SW = CGAL::Spherical_wavelet;
///   if (auto p = SW::value_of_name(SW::vertex_placement_names(), "offset")) use(*p);
///   else std::cerr << "expected " << SW::name_list(SW::vertex_placement_names()) << "\n";
/// \endcode
#ifndef CGAL_SPHERICAL_WAVELET_NAME_TABLES_H
#define CGAL_SPHERICAL_WAVELET_NAME_TABLES_H

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletModel
 *  @{ */

/// The names of a choice's values, in the order a message lists them (the
/// default first).
template <class Value>
using Name_table = std::vector<std::pair<std::string, Value>>;

/// The value named `name` in `table`; none when `name` is not in it.
template <class Value>
std::optional<Value> value_of_name(const Name_table<Value>& table, const std::string& name) {
  for (const auto& [n, v] : table)
    if (n == name) return v;
  return std::nullopt;
}

/// The name of `value` in `table`; empty when it has none.
template <class Value>
std::string name_of_value(const Name_table<Value>& table, const Value& value) {
  for (const auto& [n, v] : table)
    if (v == value) return n;
  return std::string();
}

/// "a, b or c": the table's names, for a message.
template <class Value>
std::string name_list(const Name_table<Value>& table) {
  std::string s;
  for (std::size_t i = 0; i < table.size(); ++i)
    s += (i == 0 ? "" : i + 1 == table.size() ? " or " : ", ") + table[i].first;
  return s;
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
