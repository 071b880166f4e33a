// SPDX-License-Identifier: GPL-3.0-or-later
// `spherical_wavelet`: the command-line front end. Sub-commands are in tools/cmd_*.cpp.
// Exit codes: 0 success, 1 failure of the work (bad data, I/O), 2 usage error.
#include "commands.h"

#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/version.h>

#include <cstdio>
#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  using namespace sw_tool;
  std::vector<std::string> args(argv + 1, argv + argc);
  auto& reg = registry();
  auto general_help = [&](std::FILE* out) {
    std::fprintf(out, "usage: spherical_wavelet COMMAND [options]   (spherical_wavelet help COMMAND)\n"
                      "       spherical_wavelet --help | --version\n\n"
                      "Multiresolution (spherical bio-Haar wavelet) models of 3-D point clouds.\n\ncommands:\n");
    for (auto& [name, c] : reg) std::fprintf(out, "  %-10s %s\n", name.c_str(), c.summary.c_str());
    std::fprintf(out, "\nexit status: 0 success, 1 the work failed, 2 usage error\n");
  };
  auto unknown = [](const std::string& name) {
    std::fprintf(stderr, "spherical_wavelet: unknown command '%s' (try --help)\n", name.c_str());
    return 2;
  };
  if (args.empty()) {
    general_help(stderr);
    return 2;
  }
  if (args[0] == "--version") {
    if (args.size() > 1) {
      std::fprintf(stderr, "spherical_wavelet: --version takes no argument\n");
      return 2;
    }
    std::printf("Spherical_wavelet %s\n", CGAL_SPHERICAL_WAVELET_VERSION);
    return 0;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    if (args.size() > 2) {
      std::fprintf(stderr, "spherical_wavelet: help takes at most one command name\n");
      return 2;
    }
    if (args.size() == 2) { // `help COMMAND`: that command's usage
      const auto c = reg.find(args[1]);
      if (c == reg.end()) return unknown(args[1]);
      std::fputs(c->second.usage.c_str(), stdout);
      return 0;
    }
    general_help(stdout);
    return 0;
  }
  auto it = reg.find(args[0]);
  if (it == reg.end()) return unknown(args[0]);
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (wants_help(rest)) {
    std::fputs(it->second.usage.c_str(), stdout);
    return 0;
  }
  try {
    return it->second.run(rest);
  } catch (const Usage_error& e) {
    std::fprintf(stderr, "spherical_wavelet %s: %s\n", args[0].c_str(), e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "spherical_wavelet %s: out of memory\n", args[0].c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spherical_wavelet %s: %s\n", args[0].c_str(),
                 cli_message(e.what(), it->second.parameter_options).c_str());
    return 1;
  }
}
