// SPDX-License-Identifier: GPL-3.0-or-later
// `spherical_wavelet info`: what a model file holds, and its fit report (the
// one stored by `fit`, or recomputed against a cloud given with --cloud).
#include "commands.h"

#include <CGAL/Spherical_wavelet/fit_report.h>
#include <CGAL/Spherical_wavelet/model_io.h>
#include <CGAL/Spherical_wavelet/read_point_cloud.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace sw_tool;
namespace SW = CGAL::Spherical_wavelet;

const char* const usage =
    "usage: spherical_wavelet info MODEL [--cloud FILE] [--no-report] [--quiet]\n"
    "\n"
    "Prints what a model file holds: levels, facets, weighting, attribute channels,\n"
    "the number of input points, their bounding box, the initial sphere, and the\n"
    "fit report: per level, the distance from the input points to that level's\n"
    "closed surface (mean, RMS, 99th percentile, max; also divided by the cloud's\n"
    "bounding-box diagonal). `fit` stores the report in the model; --cloud FILE\n"
    "recomputes it against FILE (.xyz, .pwn, .ply, .off) instead.\n"
    "Reading the model checks it completely (checksum included).\n"
    "\n"
    "options:\n"
    "  --cloud FILE   recompute the fit report against this point cloud\n"
    "  --no-report    do not print the fit report\n"
    "  --quiet        print nothing: only check the model (and --cloud FILE)\n"
    "  -h, --help     this help\n"
    "\n"
    "exit status: 0 success, 1 bad or unreadable file, 2 usage error\n";

int run(const std::vector<std::string>& argv) {
  const Args args(argv, {"--cloud"}, {"--no-report", "--quiet"});
  if (args.positional.empty()) throw Usage_error("missing MODEL (see --help)");
  if (args.positional.size() > 1) throw Usage_error("unexpected argument '" + args.positional[1] + "'");
  if (args.has("--cloud") && args.has("--no-report")) throw Usage_error("--cloud and --no-report exclude each other");
  const std::string file = args.positional[0];

  std::optional<SW::Fit_report> report;
  const auto m = SW::read_model<>(file, &report);
  // Everything that can fail happens before the first line is printed: an
  // error is then the only output.
  const bool recomputed = args.has("--cloud");
  if (recomputed) {
    const auto cloud = SW::read_point_cloud<>(args.get("--cloud"));
    report = SW::compute_fit_report(m, cloud.points);
  }
  if (args.has("--quiet")) return 0;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  const long long bytes = ec ? -1 : (long long)size;

  std::printf("model         %s (format version %u, %lld bytes)\n", file.c_str(), unsigned(SW::model_format_version),
              bytes);
  std::printf("levels        %d..%d (finest: %zu facets, surface %zu vertices)\n", m.coarsest_level(),
              m.finest_level(), SW::number_of_facets(m.finest_level()), SW::number_of_vertices(m.finest_level()));
  std::printf("weighting     %s\n", m.weighting().c_str());
  std::string ch;
  for (const auto& [name, c] : m.channels) {
    (void)c;
    ch += (ch.empty() ? "" : ", ") + name;
  }
  std::printf("channels      %s\n", ch.empty() ? "none (geometry only)" : ch.c_str());
  std::printf("input points  %zu\n", m.input_points);
  std::printf("bounding box  [%.9g, %.9g] x [%.9g, %.9g] x [%.9g, %.9g] (diagonal %.9g)\n", m.bbox[0], m.bbox[3],
              m.bbox[1], m.bbox[4], m.bbox[2], m.bbox[5], m.bbox_diagonal());
  std::printf("initial dome  center (%.9g, %.9g, %.9g), radius %.9g\n", m.center[0], m.center[1], m.center[2],
              m.radius);
  if (args.has("--no-report")) return 0;

  if (recomputed) {
    std::printf("fit report    recomputed against %s\n", args.get("--cloud").c_str());
  } else if (report) {
    std::printf("fit report    stored in the model\n");
  } else {
    std::printf("fit report    none stored (give the cloud with --cloud FILE to compute it)\n");
    return 0;
  }
  std::fflush(stdout);
  SW::print_fit_report(std::cout, *report);
  std::cout.flush();
  return 0;
}

const Register_command reg("info", {"print a model's levels, weighting, channels and fit report", usage, run});

} // namespace
