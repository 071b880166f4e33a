// SPDX-License-Identifier: GPL-3.0-or-later
// `spherical_wavelet surface`: the closed surface (or wireframe dome) of a
// model at one level, or at every level, as OFF / PLY / OBJ.
#include "commands.h"
#include "output_checks.h"

#include <CGAL/Spherical_wavelet/model_io.h>
#include <CGAL/Spherical_wavelet/write_surfaces.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace sw_tool;
namespace SW = CGAL::Spherical_wavelet;

const char* const usage =
    "usage: spherical_wavelet surface MODEL [--level J] -o OUT.{off,ply,obj} [options]\n"
    "       spherical_wavelet surface MODEL --all-levels DIR [--format off|ply|obj] [options]\n"
    "\n"
    "Writes the geometry of a model (made by `spherical_wavelet fit`) at level J:\n"
    "the closed triangle surface (vertex = mean of the nodes of its 5 or 6 facets;\n"
    "20*4^J faces), or with --wireframe the geodesic dome (one vertex per node,\n"
    "pentagons and hexagons). The format follows OUT's extension. Text formats keep\n"
    "17 significant digits; PLY is binary. A model with a color channel gives\n"
    "colored vertices in OFF and PLY. Files are written atomically.\n"
    "\n"
    "options:\n"
    "  --level J          level to write (default: the model's finest)\n"
    "  -o, --output OUT   output file, .off, .ply or .obj (its directory must exist)\n"
    "  --all-levels DIR   write every level into DIR (created if missing) as\n"
    "                     DIR/level_J.EXT (DIR/dome_J.EXT with --wireframe)\n"
    "  --format EXT       extension for --all-levels: off (default), ply or obj\n"
    "  --wireframe        the dome instead of the closed surface\n"
    "  --no-color         do not write vertex colors\n"
    "  --ascii            ASCII PLY instead of binary\n"
    "  --quiet            print nothing on success\n"
    "  -h, --help         this help\n"
    "\n"
    "exit status: 0 success, 1 bad or unreadable model / output error, 2 usage error\n"
    "(also: a level the model does not have, an unknown OUT extension, OUT = MODEL)\n";

int run(const std::vector<std::string>& argv) {
  std::vector<std::string> a = argv;
  for (auto& s : a)
    if (s == "-o") s = "--output";
  const Args args(a, {"--level", "--output", "--all-levels", "--format"}, {"--wireframe", "--no-color", "--ascii", "--quiet"});
  if (args.positional.empty()) throw Usage_error("missing MODEL (see --help)");
  if (args.positional.size() > 1) throw Usage_error("unexpected argument '" + args.positional[1] + "'");
  const bool all = args.has("--all-levels"), one = args.has("--output");
  if (all == one) throw Usage_error(all ? "give either -o OUT or --all-levels DIR, not both"
                                        : "missing -o OUT.{off,ply,obj} or --all-levels DIR");
  if (all && args.has("--level")) throw Usage_error("--level and --all-levels exclude each other");
  if (one && args.has("--format")) throw Usage_error("--format goes with --all-levels (-o takes the format from OUT)");
  const std::string format = args.get("--format", "off");
  if (format != "off" && format != "ply" && format != "obj")
    throw Usage_error("--format expects off, ply or obj, got '" + format + "'");
  const int level_opt = args.get_int("--level", -1);
  if (args.has("--level") && level_opt < 0) throw Usage_error("--level expects a level >= 0");

  const SW::Level_mesh_kind kind = args.has("--wireframe") ? SW::Level_mesh_kind::dome : SW::Level_mesh_kind::surface;
  const auto opt = SW::parameters::mesh_kind(kind).use_colors(!args.has("--no-color")).use_binary_mode(!args.has("--ascii"));
  const bool quiet = args.has("--quiet");

  // The outputs are checked before the (possibly large) model is read.
  const std::string model_file = args.positional[0];
  if (one) {
    check_not_input("-o", args.get("--output"), model_file, "MODEL");
    check_mesh_extension("-o", args.get("--output"));
    check_output_file(args.get("--output"));
  } else {
    check_output_directory(args.get("--all-levels"));
  }

  const auto model = SW::read_model<>(model_file);
  if (one) {
    const int level = args.has("--level") ? level_opt : model.finest_level();
    check_model_level("--level", level, model);
    const std::string out = args.get("--output");
    SW::write_level_mesh(out, model, level, opt);
    if (!quiet)
      std::printf("wrote %s: level %d %s\n", out.c_str(), level,
                  kind == SW::Level_mesh_kind::dome ? "dome" : "surface");
  } else {
    // Every file of the set is checked before the first is written.
    const std::string dir = args.get("--all-levels");
    const std::string prefix = kind == SW::Level_mesh_kind::dome ? "/dome_" : "/level_";
    for (int j = model.coarsest_level(); j <= model.finest_level(); ++j) {
      const std::string f = dir + prefix + std::to_string(j) + "." + format;
      check_not_input("--all-levels", f, model_file, "MODEL");
      check_replaceable(f);
    }
    const auto files = SW::write_all_levels(dir, model, format, opt);
    if (!quiet)
      for (const auto& f : files) std::printf("wrote %s\n", f.c_str());
  }
  return 0;
}

const Register_command reg("surface", {"write a level's closed surface or dome as OFF/PLY/OBJ", usage, run});

} // namespace
