// SPDX-License-Identifier: GPL-3.0-or-later
// `spherical_wavelet denoise`: acquisition-noise filtering of a model in the
// wavelet domain (paper §6.1; denoise.h, doc/denoising.md), model file → model file.
#include "commands.h"
#include "output_checks.h"

#include <CGAL/Spherical_wavelet/denoise.h>
#include <CGAL/Spherical_wavelet/model_io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace sw_tool;
namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;

const char* const usage =
    "usage: spherical_wavelet denoise MODEL -o MODEL2\n"
    "                         (--zero-levels 2,3 | --threshold auto|VALUE [--soft]) [options]\n"
    "\n"
    "Filters the detail coefficients of a model (geometry and every attribute\n"
    "channel) and writes the filtered model atomically; `surface` then writes any\n"
    "level as usual (the finest level J, or a coarser one: paper Figs 10-11).\n"
    "\n"
    "  --zero-levels LIST    set every detail of these levels to zero (the paper's\n"
    "                        \"filtered at level 3\" of a level-4 model is 3; \"levels\n"
    "                        2 and 3\" is 2,3). Detail levels are 0..J-1: level j holds\n"
    "                        what level j+1 adds. Removes the finest-scale noise and\n"
    "                        spikes, and the detail of those scales with them.\n"
    "  --threshold auto|V    keep the details larger than a threshold: `auto` is the\n"
    "                        universal threshold sigma*sqrt(2 ln n), sigma estimated\n"
    "                        per level from the median absolute detail (MAD); V is a\n"
    "                        length in the model's units. For the geometry only the\n"
    "                        component along the surface normal is thresholded.\n"
    "                        Both options together: zero first, then threshold the\n"
    "                        other levels.\n"
    "\n"
    "options:\n"
    "  -o, --output MODEL2     model file to write, ending in .swm, not MODEL itself\n"
    "  --soft                  soft thresholding: shrink the kept details by the\n"
    "                          threshold (default: hard, keep them as they are)\n"
    "  --factor F              multiply the automatic threshold by F > 0 (default 1)\n"
    "  --levels LIST           levels to threshold (default: automatic, the finest\n"
    "                          levels that look like noise; see doc/denoising.md)\n"
    "  --scaling S             noise per level: per-level (default: each level's own\n"
    "                          MAD), halving (white noise: the finest's, halved per\n"
    "                          coarser level) or none (the finest's everywhere)\n"
    "  --vector                threshold the norm of the geometry's whole detail\n"
    "                          vector instead of its normal component\n"
    "  --channel-threshold auto|V  threshold of the attribute channels (color in\n"
    "                          [0,1]); default: auto when --threshold is auto, none\n"
    "                          when it is a length\n"
    "  --geometry-only         leave the attribute channels unchanged\n"
    "  --quiet                 print nothing but errors\n"
    "  -h, --help              this help\n"
    "\n"
    "Without --levels, the levels to threshold are chosen automatically (the finest\n"
    "detail levels that look like noise, never below level 3). When that choice\n"
    "takes no level and nothing else is filtered, denoise says so on stderr, writes\n"
    "no file and exits with status 1 (on a model of levels 0..3, say).\n"
    "The fit report stored in MODEL is not copied: it describes the unfiltered\n"
    "surfaces (`info MODEL2 --cloud CLOUD` computes the new one).\n"
    "exit status: 0 success, 1 bad input, nothing to filter or I/O error, 2 usage error\n"
    "(also: a level the model does not have, MODEL2 not .swm or MODEL itself)\n";

/// "2,3" → {2, 3}; a usage error names the bad item.
std::vector<int> parse_levels(const std::string& option, const std::string& s) {
  std::vector<int> r;
  std::size_t b = 0;
  while (b <= s.size()) {
    const std::size_t e = std::min(s.find(',', b), s.size());
    const std::string item = s.substr(b, e - b);
    try {
      std::size_t n = 0;
      const int v = std::stoi(item, &n);
      if (n != item.size()) throw 0;
      r.push_back(v);
    } catch (...) {
      throw Usage_error(option + " expects comma-separated levels such as 2,3, got '" + s + "'");
    }
    b = e + 1;
  }
  return r;
}

/// `auto` or a number ≥ 0.
struct Threshold_arg {
  bool automatic = true;
  double value = 0;
};

Threshold_arg parse_threshold(const std::string& option, const std::string& s) {
  if (s == "auto") return {};
  try {
    std::size_t n = 0;
    const double v = std::stod(s, &n);
    if (n != s.size() || !(v >= 0) || !std::isfinite(v)) throw 0;
    return {false, v};
  } catch (...) {
    throw Usage_error(option + " expects auto or a number >= 0, got '" + s + "'");
  }
}

/// Usage error unless every item of `levels` (given with `option`) is a detail
/// level of `m`: a level the model does not have is a bad option value.
void check_detail_levels(const std::string& option, const std::vector<int>& levels, const SW::Multiresolution_model<>& m) {
  const int c = m.coarsest_level(), J = m.finest_level();
  for (int j : levels)
    if (j < c || j >= J)
      throw Usage_error(option + " " + std::to_string(j) + ": " +
                        (J == c ? "the model has level " + std::to_string(c) + " only, no detail level"
                                : "the model has detail levels " + std::to_string(c) + ".." + std::to_string(J - 1) +
                                      " (detail level j holds what level j+1 adds)"));
}

/// The request filtered nothing: the work failed, exit status 1.
struct Nothing_done : std::runtime_error {
  explicit Nothing_done(const std::string& s) : std::runtime_error(s) {}
};

/// Why the automatic choice of levels (denoise.h) took no level of `m`.
std::string no_automatic_level(const SW::Multiresolution_model<>& m) {
  const int lowest = std::max(m.coarsest_level(), SW::lowest_automatic_threshold_level);
  const int finest_detail = m.finest_level() - 1;
  const std::string force = "; --levels LIST (or --zero-levels LIST) names levels to filter";
  if (finest_detail < lowest)
    return "the automatic choice of levels considers detail levels " + std::to_string(lowest) +
           " and finer, and the model's detail levels are " +
           (finest_detail < m.coarsest_level()
                ? std::string("none (it has level ") + std::to_string(m.coarsest_level()) + " only)"
                : std::to_string(m.coarsest_level()) + ".." + std::to_string(finest_detail)) +
           force;
  return "no detail level looks like noise (the finest, " + std::to_string(finest_detail) +
         ", already carries shape: doc/denoising.md)" + force;
}

/// The named parameters of the request are built from the options step by
/// step: each step adds one name to the chain (whose type changes each time).
template <class NP, class F>
SW::Denoise_report with_channel(SW::Multiresolution_model<>& m, const NP& np, const Threshold_arg* ct, double factor,
                                const F& finish) {
  if (!ct) return finish(m, np);
  if (ct->automatic) return finish(m, np.channel_threshold(SW::Universal_threshold(factor)));
  return finish(m, np.channel_threshold(ct->value));
}

template <class NP, class F>
SW::Denoise_report with_threshold(SW::Multiresolution_model<>& m, const NP& np, const Threshold_arg& t,
                                  const Threshold_arg* ct, double factor, const F& finish) {
  if (t.automatic) return with_channel(m, np.threshold(SW::Universal_threshold(factor)), ct, factor, finish);
  return with_channel(m, np.threshold(t.value), ct, factor, finish);
}

int run(const std::vector<std::string>& argv) {
  std::vector<std::string> a = argv;
  for (auto& s : a)
    if (s == "-o") s = "--output";
  const Args args(a,
                  {"--output", "--zero-levels", "--threshold", "--factor", "--levels", "--scaling",
                   "--channel-threshold"},
                  {"--soft", "--vector", "--geometry-only", "--quiet"});
  // Every option is checked before the model is read.
  if (args.positional.empty()) throw Usage_error("missing MODEL (see --help)");
  if (args.positional.size() > 1) throw Usage_error("unexpected argument '" + args.positional[1] + "'");
  if (!args.has("--output")) throw Usage_error("missing -o MODEL2");
  const std::string out = args.get("--output");
  if (out.empty()) throw Usage_error("-o needs a file name");
  const bool zeroing = args.has("--zero-levels"), thresholding = args.has("--threshold");
  if (!zeroing && !thresholding) throw Usage_error("give --zero-levels LIST and/or --threshold auto|VALUE");
  const std::vector<int> zero = zeroing ? parse_levels("--zero-levels", args.get("--zero-levels")) : std::vector<int>();
  for (const char* o : {"--soft", "--factor", "--levels", "--scaling", "--vector", "--channel-threshold"})
    if (args.has(o) && !thresholding) throw Usage_error(std::string(o) + " needs --threshold");
  Threshold_arg t, ct;
  if (thresholding) t = parse_threshold("--threshold", args.get("--threshold"));
  const bool has_ct = args.has("--channel-threshold");
  if (has_ct) ct = parse_threshold("--channel-threshold", args.get("--channel-threshold"));
  const double factor = args.get_double("--factor", 1.0);
  if (!(factor > 0) || !std::isfinite(factor)) throw Usage_error("--factor expects a number > 0");
  if (args.has("--factor") && !t.automatic) throw Usage_error("--factor applies to --threshold auto only");
  const bool levels_given = args.has("--levels");
  const std::vector<int> levels = levels_given ? parse_levels("--levels", args.get("--levels")) : std::vector<int>();
  const SW::Level_scaling scaling = parse_choice(SW::level_scaling_names(), "--scaling", args.get("--scaling", "per-level"));
  const bool quiet = args.has("--quiet");
  const std::string model_file = args.positional[0];
  check_not_input("-o", out, model_file, "MODEL");
  check_model_extension("-o", out);
  check_output_file(out);

  SW::Multiresolution_model<> model = SW::read_model<>(model_file);
  check_detail_levels("--zero-levels", zero, model);
  check_detail_levels("--levels", levels, model);
  const auto head = SWP::zero_levels(zero)
                        .filter_channels(!args.has("--geometry-only"))
                        .soft_threshold(args.has("--soft"))
                        .level_scaling(scaling)
                        .geometry_details(args.has("--vector") ? SW::Geometry_details::Vector
                                                               : SW::Geometry_details::Normal_component);
  SW::Denoise_report report;
  if (!thresholding) {
    report = SW::denoise(model, head);
  } else {
    auto finish = [&](SW::Multiresolution_model<>& m, const auto& np) {
      return levels_given ? SW::denoise(m, np.threshold_levels(levels)) : SW::denoise(m, np);
    };
    report = with_threshold(model, head, t, has_ct ? &ct : nullptr, factor, finish);
  }
  // The automatic choice of levels may pick none: then nothing was filtered
  // and no file is written that would pass for a denoised model.
  bool zeroed = false, thresholded = false, geometry_thresholded = false;
  for (const auto& ch : report)
    for (const auto& l : ch.levels) {
      if (l.zeroed_level) zeroed = true;
      else thresholded = true, geometry_thresholded = geometry_thresholded || ch.channel == "geometry";
    }
  if (!zeroed && !thresholded)
    throw Nothing_done("nothing done, no file written: " + no_automatic_level(model));
  if (thresholding && !levels_given && !geometry_thresholded && !quiet)
    std::fprintf(stderr, "spherical_wavelet denoise: note: the geometry was not thresholded: %s\n",
                 no_automatic_level(model).c_str());
  SW::write_model(out, model); // atomic: MODEL2 is the whole new model or untouched

  if (!quiet) {
    std::printf("wrote %s: levels %d..%d, weighting %s\n", out.c_str(), model.coarsest_level(), model.finest_level(),
                model.weighting().c_str());
    std::printf("%-10s %5s %-9s %10s %12s %12s %10s %10s\n", "channel", "level", "filter", "details", "sigma",
                "threshold", "zeroed", "shrunk");
    for (const auto& ch : report)
      for (const auto& l : ch.levels) {
        if (l.zeroed_level)
          std::printf("%-10s %5d %-9s %10zu %12s %12s %10zu %10s\n", ch.channel.c_str(), l.level, "zero",
                      l.coefficients, "-", "-", l.zeroed, "-");
        else
          std::printf("%-10s %5d %-9s %10zu %12.4e %12.4e %10zu %10zu\n", ch.channel.c_str(), l.level,
                      args.has("--soft") ? "soft" : "hard", l.coefficients, l.sigma, l.threshold, l.zeroed, l.shrunk);
      }
  }
  return 0;
}

const Register_command reg("denoise", {"filter a model's details: zero levels or threshold (paper 6.1)", usage, run,
                                       {{"zero_levels", "--zero-levels"},
                                        {"threshold_levels", "--levels"},
                                        {"channel_threshold", "--channel-threshold"},
                                        {"level_scaling", "--scaling"}}});

} // namespace
