// SPDX-License-Identifier: GPL-3.0-or-later
// Sub-command registry of the `spherical_wavelet` tool. Each sub-command lives in
// its own translation unit (tools/cmd_<name>.cpp: CGAL TUs are expensive, so they
// compile in parallel) and registers itself with a static Register_command.
#ifndef SW_TOOLS_COMMANDS_H
#define SW_TOOLS_COMMANDS_H

#include <CGAL/Spherical_wavelet/name_tables.h>

#include <cctype>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sw_tool {

/// A user error: printed as one line "spherical_wavelet: <message>", exit code 2.
struct Usage_error : std::runtime_error {
  explicit Usage_error(const std::string& s) : std::runtime_error(s) {}
};

/// The value that `option`'s text `s` names in the library's table, or a usage
/// error listing the names.
template <class Value>
Value parse_choice(const CGAL::Spherical_wavelet::Name_table<Value>& table, const std::string& option,
                   const std::string& s) {
  if (const auto v = CGAL::Spherical_wavelet::value_of_name(table, s)) return *v;
  throw Usage_error(option + " expects " + CGAL::Spherical_wavelet::name_list(table) + ", got '" + s + "'");
}

/// Usage error unless `level` (given with `option`) is a level of `model`.
template <class Model>
void check_model_level(const std::string& option, int level, const Model& model) {
  if (level < model.coarsest_level() || level > model.finest_level())
    throw Usage_error(option + " " + std::to_string(level) + ": the model has levels " +
                      std::to_string(model.coarsest_level()) + ".." + std::to_string(model.finest_level()));
}

struct Command {
  std::string summary; ///< one line for `spherical_wavelet --help`
  std::string usage;   ///< full help of the sub-command (`spherical_wavelet CMD --help`)
  std::function<int(const std::vector<std::string>& args)> run; ///< args after the command name
  /// Library parameter names in error messages and the options that set them
  /// ({"min_points_per_slice", "--min-points"}, ...): see `cli_message`.
  std::vector<std::pair<std::string, std::string>> parameter_options = {};
};

inline std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> r;
  return r;
}

struct Register_command {
  Register_command(const std::string& name, Command c) { registry()[name] = std::move(c); }
};

/// Minimal option parser: `--name value`, `--flag`, positionals in order.
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options; ///< flags map to ""
  /// `with_value` lists the options that take a value; any other `--x` is a flag
  /// if listed in `flags`, else a usage error.
  Args(const std::vector<std::string>& a, const std::vector<std::string>& with_value,
       const std::vector<std::string>& flags) {
    auto in = [](const std::vector<std::string>& v, const std::string& s) {
      for (auto& x : v) if (x == s) return true;
      return false;
    };
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string& s = a[i];
      if (s.size() > 1 && s[0] == '-' && !(s.size() > 1 && (std::isdigit((unsigned char)s[1]) || s[1] == '.'))) {
        if (in(with_value, s)) {
          if (i + 1 >= a.size()) throw Usage_error("option " + s + " needs a value");
          options[s] = a[++i];
        } else if (in(flags, s)) {
          options[s] = "";
        } else {
          throw Usage_error("unknown option " + s + " (see --help)");
        }
      } else {
        positional.push_back(s);
      }
    }
  }
  bool has(const std::string& o) const { return options.count(o) != 0; }
  std::string get(const std::string& o, const std::string& def = "") const {
    auto it = options.find(o);
    return it == options.end() ? def : it->second;
  }
  int get_int(const std::string& o, int def) const {
    if (!has(o)) return def;
    try {
      std::size_t n = 0;
      int v = std::stoi(options.at(o), &n);
      if (n != options.at(o).size()) throw 0;
      return v;
    } catch (...) {
      throw Usage_error("option " + o + " expects an integer, got '" + options.at(o) + "'");
    }
  }
  double get_double(const std::string& o, double def) const {
    if (!has(o)) return def;
    try {
      std::size_t n = 0;
      double v = std::stod(options.at(o), &n);
      if (n != options.at(o).size()) throw 0;
      return v;
    } catch (...) {
      throw Usage_error("option " + o + " expects a number, got '" + options.at(o) + "'");
    }
  }
};

/// A library error message as the tool prints it. The library's messages start
/// with the function that threw ("label_shape: ...", "denoise: zero_levels: ...")
/// and name its parameters; the tool's speak of options: the parameter names in
/// `parameter_options` become their options, then the leading function names go.
inline std::string cli_message(std::string m, const std::vector<std::pair<std::string, std::string>>& parameter_options) {
  auto word = [](char c) { return std::isalnum((unsigned char)c) || c == '_'; };
  for (const auto& [name, option] : parameter_options)
    for (std::size_t at = m.find(name); at != std::string::npos; at = m.find(name, at)) {
      const std::size_t end = at + name.size();
      if ((at > 0 && word(m[at - 1])) || (end < m.size() && word(m[end]))) {
        at = end;
        continue;
      }
      m.replace(at, name.size(), option);
      at += option.size();
    }
  static const char* const functions[] = {
      "adaptive dome", "adaptive facets", "adaptive surface", "analyze", "compute_fit_report", "denoise",
      "dome_to_face_graph", "estimate_detail_noise", "Exact_spherical_area", "Face_area_map", "fit_geodesic_dome",
      "fusion_edge_collapse", "Icosahedral_hierarchy", "label_shape", "make_multiresolution_model",
      "Multiresolution_coefficients", "Multiresolution_model::set_weighting", "Multiresolution_model::set_weights",
      "node_attributes", "node_channels", "Offset_placement", "rugosity", "rugosity_levels", "selective_fusion",
      "surface_from_facet_values", "synthesize", "threshold_details", "Transform_weights", "write_model",
      "zero_detail_levels"};
  for (bool again = true; again;) {
    again = false;
    for (const char* f : functions) {
      const std::string name(f);
      if (m.compare(0, name.size(), name) != 0) continue;
      std::size_t end = name.size();
      // an argument list or a parenthesised detail may follow: "write_model('x'): "
      if (end < m.size() && (m[end] == '(' || (m[end] == ' ' && end + 1 < m.size() && m[end + 1] == '('))) {
        const std::size_t close = m.find(')', end);
        if (close == std::string::npos) continue;
        end = close + 1;
      }
      if (m.compare(end, 2, ": ") != 0) continue;
      m.erase(0, end + 2);
      again = true;
      break;
    }
  }
  return m;
}

/// True when the help of a sub-command was asked for.
inline bool wants_help(const std::vector<std::string>& a) {
  for (auto& s : a) if (s == "--help" || s == "-h") return true;
  return false;
}

} // namespace sw_tool

#endif
