// SPDX-License-Identifier: GPL-3.0-or-later
// `spherical_wavelet simplify`: selective fusion (paper §6.2) of a model into an
// adaptive set of facets across levels, written as a closed crack-free surface or
// as the adaptive dome.
#include "commands.h"
#include "output_checks.h"

#include <CGAL/Spherical_wavelet/fusion_edge_collapse.h>
#include <CGAL/Spherical_wavelet/model_io.h>
#include <CGAL/Spherical_wavelet/selective_fusion.h>
#include <CGAL/Spherical_wavelet/write_surfaces.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace sw_tool;
namespace SW = CGAL::Spherical_wavelet;
namespace SWP = CGAL::Spherical_wavelet::parameters;

const char* const usage =
    "usage: spherical_wavelet simplify MODEL -o OUT.{off,ply,obj} (--threshold T | --target-faces N)\n"
    "                                  [--steps K] [--wireframe] [options]\n"
    "       spherical_wavelet simplify MODEL -o OUT --target-faces N --collapse [--prefusion P]\n"
    "                                  [--steps K] [options]\n"
    "\n"
    "Selective fusion (paper section 6.2): starting from the model's finest level J,\n"
    "a parent facet whose 4 children are all leaves and whose rugosity is below the\n"
    "threshold replaces them; step s fuses at level J-s. Flat areas end coarse,\n"
    "curved ones fine. Rugosity = mean distance of the 4 children's nodes to the\n"
    "parent's tangent plane divided by the parent's size (0 on a plane, scale-free;\n"
    "doc/simplification.md). With --target-faces, the parents whose fusion moves the\n"
    "surface least are fused first until the surface has at most N triangles.\n"
    "\n"
    "The output is closed and crack-free: neighboring facets are at most one level\n"
    "apart and a coarse facet next to finer ones is split at their edge midpoints.\n"
    "With --wireframe it is the adaptive dome instead (one vertex per active facet,\n"
    "at its node). The format follows OUT's extension; text formats keep 17 digits,\n"
    "PLY is binary; a model with colors gives colored vertices (OFF, PLY).\n"
    "The file is written atomically.\n"
    "\n"
    "With --collapse (beyond the paper), fusion stops at min(P*N, (N+F)/2) triangles\n"
    "(F: the finest level's facets, P = 16) and CGAL's Lindstrom-Turk edge collapse\n"
    "takes the surface down to N: anisotropic triangles, about edge collapse's error\n"
    "at a fraction of its time (doc/simplification.md). The output is closed but no\n"
    "longer made of hierarchy facets: no colors, no --wireframe, --measure or\n"
    "--placement.\n"
    "\n"
    "options:\n"
    "  -o, --output OUT     output file, .off, .ply or .obj (its directory must exist)\n"
    "  --threshold T        fuse parents with rugosity < T (>= 0; e.g. 0.01)\n"
    "  --target-faces N     fuse, smoothest first, down to at most N triangles\n"
    "  --steps K            at most K fusion steps: level J-K is the coarsest\n"
    "                       (default: down to the model's coarsest level)\n"
    "  --wireframe          write the adaptive dome instead of the surface\n"
    "  --measure M          rugosity: relative (children's deviation from the\n"
    "                       parent's plane / parent's size; default with\n"
    "                       --threshold), absolute (/ the model's bounding-box\n"
    "                       diagonal), magnitude (whole details, not only their\n"
    "                       normal parts, / parent's size), deviation (max\n"
    "                       distance of the finest surface inside the parent to\n"
    "                       the parent's triangle / the diagonal: the error of\n"
    "                       fusing it; default with --target-faces; with\n"
    "                       --threshold T it bounds that error)\n"
    "                       or area-error (what fusing adds to the area-integrated\n"
    "                       distance / diagonal^3: lower mean, higher max distance)\n"
    "  --placement P        surface vertices: least-squares (default), offset,\n"
    "                       finest or coarsest (doc/simplification.md)\n"
    "  --collapse           fusion, then Lindstrom-Turk edge collapse to N\n"
    "                       (needs --target-faces)\n"
    "  --prefusion P        with --collapse: fusion stops at P*N triangles\n"
    "                       (number >= 1, default 16)\n"
    "  --no-color           do not write vertex colors\n"
    "  --ascii              ASCII PLY instead of binary\n"
    "  --quiet              print nothing on success (no note either)\n"
    "  -h, --help           this help\n"
    "\n"
    "exit status: 0 success, 1 bad or unreadable model / output error, 2 usage error\n"
    "(also: an unknown OUT extension, OUT = MODEL)\n";

int run(const std::vector<std::string>& argv) {
  std::vector<std::string> a = argv;
  for (auto& s : a)
    if (s == "-o") s = "--output";
  const Args args(a, {"--output", "--threshold", "--target-faces", "--steps", "--placement", "--measure", "--prefusion"},
                  {"--wireframe", "--no-color", "--ascii", "--quiet", "--collapse"});
  if (args.positional.empty()) throw Usage_error("missing MODEL (see --help)");
  if (args.positional.size() > 1) throw Usage_error("unexpected argument '" + args.positional[1] + "'");
  if (!args.has("--output")) throw Usage_error("missing -o OUT.{off,ply,obj}");
  const bool by_threshold = args.has("--threshold"), by_target = args.has("--target-faces");
  if (by_threshold == by_target)
    throw Usage_error(by_threshold ? "give either --threshold or --target-faces, not both"
                                   : "missing --threshold T or --target-faces N");
  const double T = args.get_double("--threshold", 0);
  if (by_threshold && !(T >= 0 && std::isfinite(T))) throw Usage_error("--threshold expects a number >= 0");
  const int N = args.get_int("--target-faces", 0);
  if (by_target && N < 1) throw Usage_error("--target-faces expects a positive number of triangles");
  const int steps = args.get_int("--steps", -1);
  if (args.has("--steps") && steps < 0) throw Usage_error("--steps expects a number >= 0");
  const SW::Vertex_placement placement =
      parse_choice(SW::vertex_placement_names(), "--placement", args.get("--placement", "least-squares"));
  const SW::Rugosity_measure measure = parse_choice(SW::rugosity_measure_names(), "--measure",
                                                    args.get("--measure", by_target ? "deviation" : "relative"));
  const bool wireframe = args.has("--wireframe"), quiet = args.has("--quiet"), collapse = args.has("--collapse");
  const std::string out = args.get("--output");
  if (!collapse && args.has("--prefusion")) throw Usage_error("--prefusion needs --collapse");
  if (collapse) {
    if (!by_target) throw Usage_error("--collapse needs --target-faces N");
    for (const char* o : {"--wireframe", "--measure", "--placement"})
      if (args.has(o)) throw Usage_error(std::string("--collapse does not take ") + o);
    if (N < 4) throw Usage_error("--target-faces with --collapse expects at least 4 triangles");
  }
  const double prefusion = args.get_double("--prefusion", 16);
  if (!(prefusion >= 1 && std::isfinite(prefusion))) throw Usage_error("--prefusion expects a number >= 1");

  // The output is checked before the (possibly large) model is read.
  check_not_input("-o", out, args.positional[0], "MODEL");
  check_mesh_extension("-o", out);
  check_output_file(out);
  const auto model = SW::read_model<>(args.positional[0]);
  const int J = model.finest_level();
  const int K = args.has("--steps") ? steps : J;
  const SW::Icosahedral_hierarchy h(J);
  if (collapse) {
    SW::Level_surface_mesh mesh;
    const SW::Fusion_collapse_result r =
        SW::fusion_edge_collapse(model, h, std::size_t(N), mesh, SWP::prefusion_factor(prefusion).fusion_steps(K));
    SW::write_mesh(out, mesh, CGAL::parameters::use_binary_mode(!args.has("--ascii")));
    if (!quiet)
      std::printf("wrote %s: surface, %zu triangles from %zu level-%d facets: fusion to %zu, edge collapse of %zu edges\n",
                  out.c_str(), r.faces, SW::number_of_facets(J), J, r.fused_faces, r.collapsed_edges);
    if (!r.target_reached && !quiet)
      std::fprintf(stderr, "spherical_wavelet simplify: note: %zu triangles, above the target %d (no collapse left)\n",
                   r.faces, N);
    return 0;
  }
  const auto rugosity = SW::rugosity_levels(model, h, measure, std::max(0, J - K));
  const SW::Adaptive_facets facets =
      by_target ? SW::selective_fusion(h, J, rugosity, SWP::target_faces(std::size_t(N)).fusion_steps(K))
                : SW::selective_fusion(h, J, rugosity, SWP::threshold(T).fusion_steps(K));

  SW::Level_surface_mesh mesh;
  const auto color = model.channels.find("color");
  const bool colors = !args.has("--no-color") && color != model.channels.end();
  // the colors, when wanted, in the property CGAL's writers pick up
  auto cmap = colors ? mesh.add_property_map<SW::Level_surface_mesh::Vertex_index, CGAL::IO::Color>("v:color").first
                     : SW::Level_surface_mesh::Property_map<SW::Level_surface_mesh::Vertex_index, CGAL::IO::Color>();
  if (wireframe) {
    if (colors) SW::adaptive_dome(model, h, facets, mesh, CGAL::parameters::vertex_color_map(cmap));
    else SW::adaptive_dome(model, h, facets, mesh);
  } else {
    const auto np = SW::parameters::vertex_placement(placement);
    if (colors) SW::adaptive_surface(model, h, facets, mesh, np.vertex_color_map(cmap));
    else SW::adaptive_surface(model, h, facets, mesh, np);
  }
  SW::write_mesh(out, mesh, CGAL::parameters::use_binary_mode(!args.has("--ascii")));

  if (!quiet) {
    std::printf("wrote %s: %s, %zu %s from %zu level-%d facets; active facets per level:", out.c_str(),
                wireframe ? "adaptive dome" : "surface", std::size_t(wireframe ? mesh.number_of_vertices()
                                                                                : mesh.number_of_faces()),
                wireframe ? "nodes" : "triangles", SW::number_of_facets(J), J);
    for (int j = 0; j <= J; ++j)
      if (facets.count(j)) std::printf(" %d:%zu", j, facets.count(j));
    std::printf("\n");
  }
  if (by_target && !facets.target_reached && !quiet)
    std::fprintf(stderr, "spherical_wavelet simplify: note: %zu triangles, above the target %d (fusion stops at level %d)\n",
                 facets.surface_faces, N, std::max(0, J - K));
  return 0;
}

const Register_command reg("simplify", {"selective fusion: an adaptive closed surface (or dome) of a model", usage, run});

} // namespace
