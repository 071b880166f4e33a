// SPDX-License-Identifier: GPL-3.0-or-later
// Sub-command registry of the `spherical_wavelet` tool. Each sub-command lives in
// its own translation unit (tools/cmd_<name>.cpp: CGAL TUs are expensive, so they
// compile in parallel) and registers itself with a static Register_command.
#ifndef SW_TOOLS_COMMANDS_H
#define SW_TOOLS_COMMANDS_H

#include <cctype>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sw_tool {

/// A user error: printed as one line "spherical_wavelet: <message>", exit code 2.
struct Usage_error : std::runtime_error {
  explicit Usage_error(const std::string& s) : std::runtime_error(s) {}
};

struct Command {
  std::string summary; ///< one line for `spherical_wavelet --help`
  std::string usage;   ///< full help of the sub-command (`spherical_wavelet CMD --help`)
  std::function<int(const std::vector<std::string>& args)> run; ///< args after the command name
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

/// True when the help of a sub-command was asked for.
inline bool wants_help(const std::vector<std::string>& a) {
  for (auto& s : a) if (s == "--help" || s == "-h") return true;
  return false;
}

} // namespace sw_tool

#endif
