// SPDX-License-Identifier: GPL-3.0-or-later
// `spherical_wavelet fit`: point cloud → fitted geodesic dome → multiresolution
// model file (with the fit report stored in it), the main job of the tool.
#include "commands.h"
#include "output_checks.h"
#include "progress.h"

#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/estimate_genus.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/fit_report.h>
#include <CGAL/Spherical_wavelet/model_io.h>
#include <CGAL/Spherical_wavelet/read_point_cloud.h>
#include <CGAL/Spherical_wavelet/wrap_start.h>

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace sw_tool;
namespace SW = CGAL::Spherical_wavelet;
using K = CGAL::Simple_cartesian<double>;

const char* const usage =
    "usage: spherical_wavelet fit CLOUD -o MODEL [options]\n"
    "\n"
    "Fits the geodesic dome to a point cloud (.xyz, .pwn, .ply, .off; normals and\n"
    "colors kept when present), analyses the node positions (and the color and\n"
    "normal of each node's nearest point, as extra channels) with the bio-Haar\n"
    "transform, writes the model file atomically, and prints the fit report: per\n"
    "level, the distance from the points to that level's closed surface; then the\n"
    "distance from the finest surface back to the points, which a web spanned\n"
    "across a gap between two parts, or a surface over a region without samples,\n"
    "makes large.\n"
    "\n"
    "options:\n"
    "  -o, --output MODEL      model file to write, ending in .swm (e.g. kitten.swm); not\n"
    "                          CLOUD itself; its directory must exist and be writable\n"
    "  --level J               finest level, 0..13 (default: automatic: 20*4^J ~ points/2\n"
    "                          and at least 4 from 250 points on; points/4 with\n"
    "                          --method paper)\n"
    "  --method M              attraction (default: every point pulls the dome, every\n"
    "                          level kept free of self-intersections) or paper (the\n"
    "                          paper's deformable model, section 4)\n"
    "  --matching M            with --method paper: directional (default; eq. 11) or euclidean\n"
    "  --start S               with --method attraction: wrap (default: from the cloud's\n"
    "                          alpha wrap mapped onto the sphere, at level min(J, 4): no\n"
    "                          web across the gaps between parts; from the sphere instead\n"
    "                          when no wrap has genus 0 around the object's inside,\n"
    "                          when the start crosses itself\n"
    "                          beyond what smoothing undoes, or when the fit from it is\n"
    "                          left with crossings and the fit from the sphere has fewer;\n"
    "                          said in one line) or sphere (coarse to fine from the\n"
    "                          icosahedron; faster)\n"
    "  --weighting W           uniform, planar, spherical (default) or exact\n"
    "  --threads N             at most N threads (default: all cores; the result\n"
    "                          does not depend on N)\n"
    "  --no-report             do not compute the fit report (faster on big clouds)\n"
    "  --quiet                 no progress bar, no report: only errors\n"
    "  -h, --help              this help\n"
    "\n"
    "A progress bar is drawn on stderr when it is a terminal.\n"
    "exit status: 0 success, 1 bad input or I/O error (output directory missing or\n"
    "read-only, read-only MODEL), 2 usage error (MODEL not .swm or CLOUD itself)\n";

/// Progress of the fit from the fitting visitor: the work of a level grows
/// with its node count, so each level weighs F_j in the bar.
struct Progress_visitor {
  Progress_bar* bar;
  int coarse, finest, max_iterations;
  double total = 0, done = 0; // in nodes
  int level = 0;
  Progress_visitor(Progress_bar* b, int j0, int J, int max_it) : bar(b), coarse(j0), finest(J), max_iterations(max_it) {
    for (int j = j0; j <= J; ++j) total += double(SW::number_of_facets(j));
  }
  void on_level_started(int j, std::size_t) { level = j; }
  bool on_iteration(int j, int it, double err) {
    const double f = (done + double(SW::number_of_facets(j)) * std::min(1.0, double(it) / max_iterations)) / total;
    char s[160];
    std::snprintf(s, sizeof s, "fitting level %d of %d, iteration %d, mean error %.2e", j, finest, it, err);
    bar->update(0.9 * f, s);
    return true;
  }
  void on_level_finished(const SW::Fit_level_report& r) { done += double(SW::number_of_facets(r.level)); }
};

int run(const std::vector<std::string>& argv) {
  std::vector<std::string> a = argv;
  for (auto& s : a)
    if (s == "-o") s = "--output";
  const Args args(a, {"--output", "--level", "--method", "--matching", "--start", "--weighting", "--threads"},
                  {"--quiet", "--no-report"});
  // Every option is checked before the (possibly long) reading and fitting.
  if (args.positional.empty()) throw Usage_error("missing CLOUD (see --help)");
  if (args.positional.size() > 1) throw Usage_error("unexpected argument '" + args.positional[1] + "'");
  if (!args.has("--output")) throw Usage_error("missing -o MODEL");
  const std::string out = args.get("--output");
  if (out.empty()) throw Usage_error("-o needs a file name");
  const SW::Fitting_method method = parse_choice(SW::fitting_method_names(), "--method", args.get("--method", "attraction"));
  const SW::Matching matching = parse_choice(SW::matching_names(), "--matching", args.get("--matching", "directional"));
  if (args.has("--matching") && method != SW::Fitting_method::Deformable_model)
    throw Usage_error("--matching applies to --method paper only");
  const std::string start =
      args.get("--start", method == SW::Fitting_method::Surface_attraction ? "wrap" : "sphere");
  if (start != "sphere" && start != "wrap") throw Usage_error("--start expects sphere or wrap, got '" + start + "'");
  if (start == "wrap" && method != SW::Fitting_method::Surface_attraction)
    throw Usage_error("--start wrap applies to --method attraction only");
  const std::string weighting = args.get("--weighting", "spherical");
  if (!SW::is_built_in_weighting(weighting))
    throw Usage_error("--weighting expects uniform, planar, spherical or exact, got '" + weighting + "'");
  const int level_opt = args.get_int("--level", -1);
  if (args.has("--level") && (level_opt < 0 || level_opt > SW::maximum_supported_level))
    throw Usage_error("--level expects 0.." + std::to_string(SW::maximum_supported_level) + ", got " +
                      std::to_string(level_opt));
  const int threads = args.get_int("--threads", 0);
  if (args.has("--threads") && threads < 1) throw Usage_error("--threads expects a count >= 1");
  const bool quiet = args.has("--quiet");
  const bool with_report = !args.has("--no-report");
  const std::string cloud_file = args.positional[0];
  check_not_input("-o", out, cloud_file, "CLOUD");
  check_model_extension("-o", out);
  check_output_file(out); // before reading: a long fit must not end on an unwritable output

#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> cap;
  if (threads > 0) cap.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, std::size_t(threads)));
#endif

  const auto t0 = std::chrono::steady_clock::now();
  Progress_bar bar(!quiet);
  bar.update(0, "reading " + cloud_file, true);
  const SW::Point_cloud<K> cloud = SW::read_point_cloud<K>(cloud_file);

  // The fit counts a repeated position once; so does its automatic level.
  std::size_t distinct = 0;
  {
    std::vector<K::Point_3> sorted(cloud.points);
    std::sort(sorted.begin(), sorted.end());
    distinct = std::size_t(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
  }
  const int automatic = SW::automatic_fit_level(distinct, method);
  const int J = args.has("--level") ? level_opt : automatic;
  if (!quiet && double(SW::number_of_facets(J)) > 16.0 * double(distinct)) {
    bar.clear();
    std::fprintf(stderr,
                 "spherical_wavelet fit: warning: level %d has %zu nodes for %zu distinct points (%.0f a point): "
                 "nodes that far outnumber the points only interpolate between them (automatic level: %d)\n",
                 J, SW::number_of_facets(J), distinct, double(SW::number_of_facets(J)) / double(distinct), automatic);
  }
  constexpr int max_iterations = 150; // fit_geodesic_dome's default, for the bar only
  namespace SWP = SW::parameters;
  SW::Fitted_dome<K> dome;
  std::string start_line; // where the fit started, printed with the report
  if (start == "wrap") {
    const int j0 = SW::wrap_start_level(J);
    bar.update(0.02, "wrapping the cloud and mapping the wrap onto the sphere", true);
    Progress_visitor visitor(&bar, j0, J, max_iterations);
    SW::Wrap_fit<K> fit =
        SW::fit_geodesic_dome_from_wrap<CGAL::Parallel_if_available_tag>(cloud.points, SWP::level(J).visitor(std::ref(visitor)));
    char line[1024];
    const std::size_t apart = fit.wrap.components_left_out;
    const std::string left_out =
        apart == 0 ? std::string()
                   : "; " + std::to_string(apart) + (apart == 1 ? " wrap component" : " wrap components") +
                         " left out: stray points apart from the object, or shells inside it";
    // the smaller alphas tried, and why their wraps were not taken
    std::string refused;
    for (const auto& step : fit.wrap.ladder)
      if (step.verdict != SW::Wrap_verdict::Taken) {
        char a[96];
        std::snprintf(a, sizeof a, "%s%.4g (%s%s)", refused.empty() ? "; refused: alpha " : ", ", step.relative_alpha,
                      SW::wrap_verdict_name(step.verdict), step.gaps_filled ? ", gaps filled" : "");
        refused += a;
      }
    const std::string gaps = fit.wrap.gap_points == 0
                                 ? std::string()
                                 : "; with " + std::to_string(fit.wrap.gap_points) +
                                       " points on the gaps of an uneven sampling";
    if (fit.start == SW::Fit_start::Wrap)
      std::snprintf(line, sizeof line, "started at level %d from the alpha wrap (alpha %.4g of the diagonal, %zu vertices%s%s%s)",
                    fit.wrap.level, fit.wrap.relative_alpha, fit.wrap.wrap_vertices, gaps.c_str(), left_out.c_str(),
                    refused.c_str());
    else
      std::snprintf(line, sizeof line, "started from the sphere, not the alpha wrap: %s", fit.sphere_reason.c_str());
    start_line = line;
    dome = std::move(fit.dome);
  } else {
    Progress_visitor visitor(&bar, std::min(J, 3), J, max_iterations);
    dome = SW::fit_geodesic_dome<CGAL::Parallel_if_available_tag>(
        cloud.points, SWP::level(J).fitting_method(method).matching(matching).visitor(std::ref(visitor)));
  }

  bar.update(0.9, "analysing (" + weighting + " weighting)", true);
  const auto channels = SW::node_channels(dome, cloud);
  const auto model = SW::make_multiresolution_model<CGAL::Parallel_if_available_tag>(dome, weighting, channels);

  const double fit_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::optional<SW::Fit_report> report;
  if (with_report) {
    bar.update(0.93, "measuring the distance from the points to every level", true);
    report = SW::compute_fit_report(model, cloud.points);
  }
  // the other direction, which sees a web across a gap: printed, not stored
  std::optional<SW::Surface_to_cloud_distance> back;
  if (with_report && !quiet) {
    bar.update(0.95, "measuring the distance from the finest surface back to the points", true);
    back = SW::compute_surface_to_cloud_distance(model, cloud.points);
  }
  // a genus-0 dome spans every handle: said in one line (not with --quiet)
  SW::Genus_estimate genus;
  if (!quiet) {
    bar.update(0.96, "looking for handles in the cloud", true);
    genus = SW::estimate_genus(cloud.points);
  }
  bar.update(0.99, "writing " + out, true);
  SW::write_model(out, model, report ? &*report : nullptr);
  bar.clear();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (quiet) return 0;

  if (method == SW::Fitting_method::Surface_attraction)
    std::printf("fitted level %d (%zu nodes) to %zu points with surface attraction in %.2f s", J, dome.nodes.size(),
                cloud.size(), fit_seconds);
  else
    std::printf("fitted level %d (%zu nodes) to %zu points with the paper's model, %s matching, in %.2f s", J,
                dome.nodes.size(), cloud.size(), SW::name_of_value(SW::matching_names(), matching).c_str(),
                fit_seconds);
  std::printf(" (reading included; %.2f s in all)\n", seconds);
  if (!start_line.empty()) std::printf("%s\n", start_line.c_str());
  if (dome.repeated_points > 0)
    std::printf("%zu points repeat the position of an earlier one: each position is fitted once (%zu distinct)\n",
                dome.repeated_points, cloud.size() - dome.repeated_points);
  if (genus.genus > 0)
    std::printf("the cloud has %d handle%s at a scale of %.3g (genus %d, or parts closer than %.3g): the fitted "
                "surface has genus 0 and spans %s (doc/fitting.md, where the method loses)\n",
                genus.genus, genus.genus > 1 ? "s" : "", genus.radius, genus.genus, 2 * genus.radius,
                genus.genus > 1 ? "them" : "it");
  if (!args.has("--level")) {
    if (method == SW::Fitting_method::Surface_attraction)
      std::printf("level %d chosen automatically: %zu distinct points / %zu nodes = %.2f points per node (target %.0f, "
                  "and at least level %d from %zu points on; --level J overrides)\n",
                  J, distinct, dome.nodes.size(), double(distinct) / double(dome.nodes.size()),
                  SW::attraction_points_per_node, SW::attraction_minimum_level, SW::dense_cloud_points);
    else
      std::printf("level %d chosen automatically: %zu distinct points / %zu nodes = %.2f points per node (target %.0f; "
                  "--level J overrides)\n",
                  J, distinct, dome.nodes.size(), double(distinct) / double(dome.nodes.size()),
                  SW::default_points_per_node);
  }
  for (const auto& h : dome.history) {
    std::printf("  level %2d: %8zu nodes, %8zu points, %3d iterations, %-14s mean node-to-point error %.3e of the diagonal",
                h.level, h.nodes, h.points, h.iterations, SW::to_string(h.reason), h.mean_error);
    if (h.crossing_faces > 0) std::printf(", %ld faces crossing others", h.crossing_faces);
    std::printf("\n");
  }
  std::string ch;
  for (const auto& [name, v] : channels) {
    (void)v;
    ch += (ch.empty() ? "" : ", ") + name;
  }
  std::printf("model written to %s (%s weighting, channels: %s)\n", out.c_str(), weighting.c_str(),
              ch.empty() ? "none" : ch.c_str());
  if (report) {
    std::fflush(stdout);
    SW::print_fit_report(std::cout, *report);
    std::cout.flush();
  }
  if (back) {
    std::fflush(stdout);
    SW::print_surface_to_cloud_distance(std::cout, *back);
    std::cout.flush();
  }
  return 0;
}

const Register_command reg("fit", {"fit a point cloud and write its multiresolution model", usage, run});

} // namespace
