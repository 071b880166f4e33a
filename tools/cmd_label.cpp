// SPDX-License-Identifier: GPL-3.0-or-later
// `spherical_wavelet label`: the global shape label of a point cloud or of one
// level of a model (label_shape.h; rules in doc/labelling.md), as text or JSON.
#include "commands.h"

#include <CGAL/Spherical_wavelet/label_shape.h>
#include <CGAL/Spherical_wavelet/model_io.h>
#include <CGAL/Spherical_wavelet/read_point_cloud.h>

#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;
using K = CGAL::Simple_cartesian<double>;

/// What an input file gives to `label`: the points and a phrase naming them.
struct Label_input {
  std::vector<K::Point_3> points;
  std::string what; ///< e.g. "12000 points of cloud.xyz", "level 4 of model.swm"
};

/// Loader of one kind of input; `level` is the --level option if given.
using Label_loader = std::function<Label_input(const std::string& file, const std::optional<int>& level)>;

/// Loaders by lower-case file extension: point clouds, and models (`.swm`, the
/// node positions of one level, default `SW::default_label_level`).
std::map<std::string, Label_loader>& label_loaders() {
  static std::map<std::string, Label_loader> loaders = [] {
    std::map<std::string, Label_loader> m;
    const Label_loader cloud = [](const std::string& file, const std::optional<int>& level) {
      if (level) throw sw_tool::Usage_error("--level applies to a model, and '" + file + "' is a point cloud");
      Label_input in;
      in.points = SW::read_point_cloud<K>(file).points;
      in.what = std::to_string(in.points.size()) + " points of " + file;
      return in;
    };
    for (const char* ext : {"xyz", "pwn", "ply", "off"}) m[ext] = cloud;
    m["swm"] = [](const std::string& file, const std::optional<int>& level) {
      const SW::Multiresolution_model<K> model = SW::read_model<K>(file);
      const int j = level ? *level : std::min(SW::default_label_level, model.finest_level());
      sw_tool::check_model_level("--level", j, model);
      Label_input in;
      in.points = model.level_points(j);
      in.what = "level " + std::to_string(j) + " (" + std::to_string(in.points.size()) + " nodes) of " + file;
      return in;
    };
    return m;
  }();
  return loaders;
}

std::array<double, 3> parse_vector(const std::string& option, const std::string& text) {
  std::array<double, 3> v{};
  std::istringstream in(text);
  char c1 = 0, c2 = 0;
  if (!(in >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != ',' || c2 != ',' || !(in >> std::ws).eof())
    throw sw_tool::Usage_error("option " + option + " expects x,y,z, got '" + text + "'");
  // A direction: finite, and not zero (which would orient nothing).
  if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) ||
      (v[0] == 0 && v[1] == 0 && v[2] == 0))
    throw sw_tool::Usage_error("option " + option + " expects a non-zero finite direction x,y,z, got '" + text + "'");
  return v;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += c;
  }
  return out + "\"";
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string triple(const std::array<double, 3>& v) {
  return "[" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "]";
}

std::string json_runs(const std::vector<SW::Shape_run>& runs) {
  std::string s = "[";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SW::Shape_run& r = runs[i];
    s += std::string(i ? ", " : "") + "{\"first_slice\": " + std::to_string(r.first_slice) +
         ", \"last_slice\": " + std::to_string(r.last_slice) + ", \"trend\": \"" + SW::to_string(r.trend) +
         "\", \"shape\": \"" + SW::to_string(r.shape) + "\", \"coverage\": " + num(r.coverage) +
         ", \"amplitude\": " + num(r.amplitude) + "}";
  }
  return s + "]";
}

/// The tags of the runs of the label's trend, each with the share of the axis
/// its runs cover, largest first (ties in enum order): what the summary names,
/// so that it agrees with the runs printed below it. (`Shape_label::shape`
/// counts the slices instead, and a tag frequent in every run without leading
/// any, "irregular" often, may win there.)
std::vector<std::pair<SW::Section_shape, double>> label_section_shapes(const SW::Shape_label& r) {
  std::array<double, 5> cover{};
  for (const SW::Shape_run& run : r.runs())
    if (run.trend == r.label) cover[std::size_t(run.shape)] += run.coverage;
  std::vector<std::pair<SW::Section_shape, double>> v;
  for (std::size_t k = 0; k < cover.size(); ++k)
    if (cover[k] > 0) v.emplace_back(SW::Section_shape(k), cover[k]);
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return v;
}

/// "polygon", or "polygon (60%) and ellipse (40%)".
std::string section_shapes_text(const std::vector<std::pair<SW::Section_shape, double>>& v) {
  if (v.size() == 1) return SW::to_string(v[0].first);
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) {
    char pc[32];
    std::snprintf(pc, sizeof pc, " (%.0f%%)", 100 * v[k].second);
    s += std::string(k == 0 ? "" : k + 1 == v.size() ? " and " : ", ") + SW::to_string(v[k].first) + pc;
  }
  return s;
}

void print_json(const SW::Shape_label& r, const Label_input& in) {
  std::printf("{\n  \"input\": %s,\n  \"label\": \"%s\",\n  \"coverage\": %s,\n  \"shape\": \"%s\",\n",
              json_string(in.what).c_str(), SW::to_string(r.label), num(r.coverage).c_str(), SW::to_string(r.shape));
  std::printf("  \"section_shapes\": [");
  const auto shapes = label_section_shapes(r);
  for (std::size_t k = 0; k < shapes.size(); ++k)
    std::printf("%s{\"shape\": \"%s\", \"coverage\": %s}", k ? ", " : "", SW::to_string(shapes[k].first),
                num(shapes[k].second).c_str());
  std::printf("],\n");
  std::printf("  \"axis\": %s,\n  \"axis_point\": %s,\n  \"eigenvalues\": %s,\n", triple(r.axis).c_str(),
              triple(r.axis_point).c_str(), triple(r.eigenvalues).c_str());
  std::printf("  \"number_of_points\": %zu,\n  \"axis_start\": %s,\n  \"slice_thickness\": %s,\n",
              r.number_of_points, num(r.axis_start).c_str(), num(r.slice_thickness).c_str());
  std::printf("  \"runs\": %s,\n  \"levels\": [", json_runs(r.runs()).c_str());
  for (std::size_t l = 0; l < r.levels.size(); ++l)
    std::printf("%s\n    %s", l ? "," : "", json_runs(r.levels[l]).c_str());
  std::printf("\n  ],\n  \"slices\": [");
  for (std::size_t k = 0; k < r.slices.size(); ++k) {
    const SW::Slice_label& s = r.slices[k];
    std::printf("%s\n    {\"position\": %s, \"points\": %zu, \"shape\": \"%s\", \"radius\": %s, \"perimeter\": %s, "
                "\"area\": %s, \"axis_ratio\": %s, \"sides\": %d, \"fit_error\": %s, \"center\": %s}",
                k ? "," : "", num(s.position).c_str(), s.number_of_points, SW::to_string(s.shape),
                num(s.radius).c_str(), num(s.perimeter).c_str(), num(s.area).c_str(), num(s.axis_ratio).c_str(),
                s.sides, num(s.fit_error).c_str(), triple(s.center).c_str());
  }
  std::printf("\n  ]\n}\n");
}

void print_text(const SW::Shape_label& r, const Label_input& in) {
  std::printf("%s\n", in.what.c_str());
  std::printf("label: %s circumference over %.0f%% of the axis, cross-sections %s\n", SW::to_string(r.label),
              100 * r.coverage, section_shapes_text(label_section_shapes(r)).c_str());
  std::printf("axis (MEA): (%.4f, %.4f, %.4f) through (%.6g, %.6g, %.6g)\n", r.axis[0], r.axis[1], r.axis[2],
              r.axis_point[0], r.axis_point[1], r.axis_point[2]);
  std::printf("slices: %zu of thickness %.6g\n", r.slices.size(), r.slice_thickness);
  for (std::size_t l = 0; l < r.levels.size(); ++l) {
    const bool last = l + 1 == r.levels.size();
    std::printf("%s (description %zu of %zu):\n", last ? "runs" : "finer runs", l + 1, r.levels.size());
    for (const SW::Shape_run& run : r.levels[l])
      std::printf("  slices %4zu..%-4zu %-10s %-9s %5.1f%%\n", run.first_slice, run.last_slice,
                  SW::to_string(run.trend), SW::to_string(run.shape), 100 * run.coverage);
  }
}

int run_label(const std::vector<std::string>& argv) {
  const sw_tool::Args a(argv, {"--level", "--slices", "--tolerance", "--min-points", "--up"}, {"--json", "--quiet"});
  if (a.positional.size() != 1) throw sw_tool::Usage_error("expects one input file (see --help)");
  const std::string& file = a.positional[0];
  const std::string ext = SW::lower_case_extension(file);
  const auto loader = label_loaders().find(ext);
  if (loader == label_loaders().end()) {
    std::string known;
    for (const auto& [e, l] : label_loaders()) known += " ." + e;
    throw sw_tool::Usage_error("cannot label '" + file + "': unknown input type; accepted:" + known);
  }
  const std::optional<int> level = a.has("--level") ? std::optional<int>(a.get_int("--level", 0)) : std::nullopt;
  const int slices = a.get_int("--slices", 0);
  const int min_points = a.get_int("--min-points", int(SW::default_min_points_per_slice));
  const double tolerance = a.get_double("--tolerance", SW::default_trend_tolerance);
  if (a.has("--slices") && slices < 3) throw sw_tool::Usage_error("--slices must be at least 3");
  if (min_points < 3) throw sw_tool::Usage_error("--min-points must be at least 3");
  if (!(tolerance > 0) || !std::isfinite(tolerance)) throw sw_tool::Usage_error("--tolerance must be a positive number");
  const std::array<double, 3> up = a.has("--up") ? parse_vector("--up", a.get("--up")) : std::array<double, 3>{0, 0, 0};

  const Label_input in = loader->second(file, level);
  const SW::Shape_label r =
      SW::label_shape(in.points, SWP::number_of_slices(std::size_t(slices))
                                     .trend_tolerance(tolerance)
                                     .min_points_per_slice(std::size_t(min_points))
                                     .reference_direction(K::Vector_3(up[0], up[1], up[2])));
  if (a.has("--quiet")) return 0;
  if (a.has("--json")) print_json(r, in);
  else print_text(r, in);
  return 0;
}

const sw_tool::Register_command registered(
    "label",
    {"global shape label of a cloud (trend of its slices along the main axis)",
     "usage: spherical_wavelet label MODEL|CLOUD [options]\n"
     "\n"
     "Global shape label (paper 6.3): the cloud is aligned on its maximum elongation\n"
     "axis, cut into slices, each slice tagged in 2-D (circle, ellipse, polygon,\n"
     "irregular, sparse), and consecutive slices grouped into runs by the trend of their\n"
     "size. Prints the trend covering most of the axis, the tags of its runs (with the\n"
     "share of the axis of each) and the runs. Rules: doc/labelling.md.\n"
     "\n"
     "  MODEL            a .swm model (from `fit`): the nodes of one level are labelled\n"
     "  CLOUD            .xyz, .pwn, .ply or .off point cloud\n"
     "  --level j        level of a MODEL input to label (default min(4, finest level))\n"
     "  --slices N       number of slices, >= 3 (default: adaptive, about sqrt(n/2))\n"
     "  --tolerance t    slope that starts a trend, in largest size per axis length (0.25)\n"
     "  --min-points m   fewer points make a slice sparse, >= 3 (10); the input needs 6*m points\n"
     "  --up x,y,z       orient the axis along this non-zero direction (default +z, else +y, +x)\n"
     "  --json           JSON output: label, runs of every description level, slices\n"
     "                   (\"shape\": the most frequent tag of the label's slices;\n"
     "                   \"section_shapes\": the tags of the label's runs, as in the text)\n"
     "  --quiet          print nothing (the exit status tells whether the input could be labelled)\n"
     "  -h, --help       this help\n"
     "\n"
     "exit status: 0 labelled, 1 unreadable or unusable input, 2 usage error\n",
     run_label,
     {{"min_points_per_slice", "--min-points"},
      {"number_of_slices", "--slices"},
      {"trend_tolerance", "--tolerance"},
      {"reference_direction", "--up"}}});

} // namespace
