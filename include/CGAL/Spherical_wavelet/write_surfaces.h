// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file write_surfaces.h
/// \ingroup PkgSphericalWaveletLevels
/// \brief Writing the geometry of a model at any level j: the closed triangle
/// surface (DESIGN §5, paper Figs 5, 7) or the wireframe dome (Figs 6, 8), as
/// OFF, PLY or OBJ with CGAL's mesh writers (`CGAL::IO::write_OFF`, `write_PLY`, `write_OBJ`).
///
/// \code
///   namespace SWP = CGAL::Spherical_wavelet::parameters;
///   write_level_mesh("kitten_3.ply", model, 3);                                   // closed surface
///   write_level_mesh("dome_3.off", model, 3, SWP::mesh_kind(Level_mesh_kind::dome)); // wireframe dome
///   write_all_levels("out", model);                                               // out/level_0.off ...
///   write_mesh("adaptive.ply", mesh);                     // any Surface_mesh, e.g. an adaptive surface
/// \endcode
///
/// Named parameters of the level writers (`make_level_mesh`, `write_level_mesh`,
/// `write_all_levels`):
/// - `mesh_kind(Level_mesh_kind)`: the closed surface (default) or the dome;
/// - `use_colors(bool)`: vertex colors from the "color" channel when present (default true);
/// - `use_binary_mode(bool)` (CGAL's name): PLY in binary (default true) or ASCII.
///
/// Text formats are written with 17 significant digits (round-trip exact
/// doubles), PLY in binary unless `use_binary_mode(false)`. When the model has a "color" channel (RGB in
/// [0, 1]) and the format can hold it (OFF, PLY), vertices carry colors.
/// Every file is written atomically: a temporary sibling with the same
/// extension, renamed over the target once complete.
///
/// This header includes CGAL's mesh IO (slow to compile): keep it out of light headers.
#ifndef CGAL_SPHERICAL_WAVELET_WRITE_SURFACES_H
#define CGAL_SPHERICAL_WAVELET_WRITE_SURFACES_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/hierarchy_meshes.h>
#include <CGAL/Spherical_wavelet/internal/atomic_file.h>
#include <CGAL/Spherical_wavelet/internal/color.h>
#include <CGAL/Spherical_wavelet/internal/memory.h>
#include <CGAL/Spherical_wavelet/parameters.h>

#include <CGAL/IO/Color.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/io.h>
#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/PLY.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletLevels
 *  @{ */

/// What to build at a level.
enum class Level_mesh_kind {
  surface, ///< closed triangle surface: vertex = mean of its 5 or 6 facets' nodes (face k = facet k)
  dome     ///< wireframe dome: node k at λ_j,k, 12 pentagons and hexagons (vertex k = node k)
};

/// The mesh type the writers build (`Surface_mesh` of double points).
using Level_surface_mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;

/// The file extensions `write_level_mesh` accepts, lower case, without the dot.
inline const std::vector<std::string>& level_mesh_extensions() {
  static const std::vector<std::string> e{"off", "ply", "obj"};
  return e;
}

namespace internal {

inline std::string mesh_file_extension(const std::string& file) {
  const std::size_t slash = file.find_last_of('/');
  const std::size_t dot = file.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::string();
  std::string e = file.substr(dot + 1);
  for (char& c : e) c = char(std::tolower((unsigned char)c));
  return e;
}

/// Throws File_error unless `file` ends in an accepted extension.
inline void check_mesh_extension(const std::string& file) {
  const std::string e = mesh_file_extension(file);
  const auto& ok = level_mesh_extensions();
  if (std::find(ok.begin(), ok.end(), e) == ok.end())
    throw File_error("cannot write '" + file + "': unknown mesh format " + (e.empty() ? "(no extension)" : "'." + e + "'") +
                     " (accepted: .off, .ply, .obj)");
}

/// The level writers' named parameters.
struct Level_mesh_settings {
  Level_mesh_kind kind = Level_mesh_kind::surface;
  bool colors = true;
  bool binary = true;
};

template <class NamedParameters>
Level_mesh_settings level_mesh_settings(const NamedParameters& np) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Level_mesh_settings s;
  s.kind = choose_parameter(get_parameter(np, internal_np::mesh_kind), Level_mesh_kind::surface);
  s.colors = choose_parameter(get_parameter(np, internal_np::use_colors), true);
  s.binary = choose_parameter(get_parameter(np, CGAL::internal_np::use_binary_mode), true);
  return s;
}

} // namespace internal

/// \brief Builds the level-`level` mesh of `model` into `mesh` (cleared first).
/// \param model model whose geometry (and "color" channel with `use_colors`) is used
/// \param level j, coarsest ≤ j ≤ finest level of the model
/// \param h     a hierarchy with `h.max_level() ≥ level` (reuse one for many levels)
/// \param mesh  output; with colors, a vertex property "v:color" (`CGAL::IO::Color`)
///              that CGAL's OFF and PLY writers pick up
/// \param np    an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{mesh_kind}
///     \cgalParamDescription{the closed surface or the wireframe dome}
///     \cgalParamType{`Level_mesh_kind`}
///     \cgalParamDefault{`Level_mesh_kind::surface`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_colors}
///     \cgalParamDescription{vertex colors from the "color" channel when the model has one}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws Invalid_input when `level` is out of range
/// \throws Memory_limit_exceeded when the mesh would not fit in the memory available
template <class K, class NamedParameters = parameters::Default_named_parameters>
void make_level_mesh(const Multiresolution_model<K>& model, int level, const Icosahedral_hierarchy& h,
                     Level_surface_mesh& mesh, const NamedParameters& np = parameters::default_values()) {
  const internal::Level_mesh_settings options = internal::level_mesh_settings(np);
  if (level < model.coarsest_level() || level > model.finest_level())
    throw Invalid_input("level " + std::to_string(level) + " is not in the model's levels " +
                        std::to_string(model.coarsest_level()) + ".." + std::to_string(model.finest_level()));
  // a Surface_mesh with its colors, the node positions and their vertex means:
  // about 240 bytes a face at the peak of `surface` (benchmark/README.md, "Scale")
  internal::check_memory(240 * std::uint64_t(number_of_facets(level)), 0,
                         "the level-" + std::to_string(level) + " surface");
  mesh.clear();
  const auto nodes = model.level_points(level);
  if (options.kind == Level_mesh_kind::surface) surface_from_facet_values(h, level, nodes, mesh);
  else dome_to_face_graph(h, level, nodes, mesh);

  const auto it = model.channels.find("color");
  if (!options.colors || it == model.channels.end()) return;
  const std::vector<Channel_value> col = model.level_channel("color", level);
  // The same rule as the geometry: a surface vertex takes the mean of its facets'
  // colors, a dome vertex is a node and takes the node's.
  std::vector<std::array<double, 3>> vcol;
  if (options.kind == Level_mesh_kind::surface) vcol = surface_vertices_from_facet_values(h, level, col);
  else vcol.assign(col.begin(), col.end());
  auto cmap = mesh.add_property_map<Level_surface_mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
  std::size_t i = 0;
  for (auto v : vertices(mesh)) cmap[v] = internal::to_color(vcol[i++]); // vertex index = creation order
}

/// \brief Writes `mesh` (a `Surface_mesh`, with its "v:color" property if any) to
/// `file` atomically, in the format of its extension: `.off`, `.ply` or `.obj` (any
/// case), text with 17 significant digits.
/// \param file the output path
/// \param mesh the mesh to write
/// \param np an optional sequence of named parameters; no other than the one listed
///           below is read (the writers get 17 digits and, for a `Surface_mesh`, its
///           "v:color" property)
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{use_binary_mode}
///     \cgalParamDescription{CGAL's: PLY in binary, else ASCII}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws File_error for an unknown extension (nothing is created), or when the file
/// cannot be created or written (the target is left untouched and no temporary file
/// remains)
template <class Mesh, class NamedParameters = parameters::Default_named_parameters>
void write_mesh(const std::string& file, const Mesh& mesh, const NamedParameters& np = parameters::default_values()) {
  internal::check_mesh_extension(file);
  const bool binary_ply = internal::level_mesh_settings(np).binary;
  internal::Atomic_output out(file); // same extension as the target
  const std::string ext = internal::mesh_file_extension(file);
  bool ok = false;
  {
    // Stream writers, called directly: for a Surface_mesh they are CGAL's
    // Surface_mesh overloads, which write the "v:color" property (the
    // file-name entry point `write_polygon_mesh` reaches only the generic BGL
    // writers here, without colors), and failures come back to us instead of
    // being printed by CGAL on std::cerr.
    std::ofstream os(out.path(), std::ios::binary | std::ios::trunc);
    if (!os) throw File_error("cannot create '" + file + "': " + std::strerror(errno));
    const auto writer_np = CGAL::parameters::stream_precision(17);
    errno = 0;
    if (ext == "ply") {
      CGAL::IO::set_mode(os, binary_ply ? CGAL::IO::BINARY : CGAL::IO::ASCII);
      ok = CGAL::IO::write_PLY(os, mesh, writer_np);
    } else if (ext == "obj") {
      ok = CGAL::IO::write_OBJ(os, mesh, writer_np);
    } else {
      ok = CGAL::IO::write_OFF(os, mesh, writer_np);
    }
    os.flush();
    ok = ok && bool(os);
  }
  if (!ok)
    throw File_error("error while writing '" + file + "'" + (errno ? std::string(": ") + std::strerror(errno) : ""));
  out.commit();
}

/// \brief Writes the level-`level` surface or dome of `model` to `file`.
///
/// The format follows the extension: `.off`, `.ply` or `.obj` (any case).
/// \param file    output path
/// \param model   the model
/// \param level   j in the model's levels
/// \param h       a hierarchy with `h.max_level() ≥ level`
/// \param np      an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{mesh_kind}
///     \cgalParamDescription{the closed surface or the wireframe dome}
///     \cgalParamType{`Level_mesh_kind`}
///     \cgalParamDefault{`Level_mesh_kind::surface`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_colors}
///     \cgalParamDescription{vertex colors from the "color" channel when the model has one}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_binary_mode}
///     \cgalParamDescription{CGAL's: PLY in binary, else ASCII}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws File_error for an unknown extension (the message lists the accepted
///         ones; nothing is created), or when writing fails (the target is left
///         untouched and no temporary file remains)
/// \throws Invalid_input when `level` is out of range
template <class K, class NamedParameters = parameters::Default_named_parameters>
void write_level_mesh(const std::string& file, const Multiresolution_model<K>& model, int level,
                      const Icosahedral_hierarchy& h, const NamedParameters& np = parameters::default_values()) {
  internal::check_mesh_extension(file);
  Level_surface_mesh mesh;
  make_level_mesh(model, level, h, mesh, np);
  write_mesh(file, mesh, np);
}

/// \brief As above, building the hierarchy of the model's finest level.
/// \param file  output path
/// \param model the model
/// \param level j in the model's levels
/// \param np    an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{mesh_kind}
///     \cgalParamDescription{the closed surface or the wireframe dome}
///     \cgalParamType{`Level_mesh_kind`}
///     \cgalParamDefault{`Level_mesh_kind::surface`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_colors}
///     \cgalParamDescription{vertex colors from the "color" channel when the model has one}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_binary_mode}
///     \cgalParamDescription{CGAL's: PLY in binary, else ASCII}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws File_error for an unknown extension (checked before the hierarchy is
///         built), or when writing fails
/// \throws Invalid_input when `level` is out of range
template <class K, class NamedParameters = parameters::Default_named_parameters,
          std::enable_if_t<!std::is_same<NamedParameters, Icosahedral_hierarchy>::value, int> = 0>
void write_level_mesh(const std::string& file, const Multiresolution_model<K>& model, int level,
                      const NamedParameters& np = parameters::default_values()) {
  internal::check_mesh_extension(file); // before the (possibly large) hierarchy
  const Icosahedral_hierarchy h(std::clamp(level, 0, model.finest_level())); // out of range: make_level_mesh says so
  write_level_mesh(file, model, level, h, np);
}

/// \brief Writes every level of `model`, coarsest to finest, into `directory`
/// (created if missing) as `level_j.ext` (`dome_j.ext` for domes), j the level and
/// ext the `extension`.
/// \param directory  output directory
/// \param model      the model
/// \param extension  "off", "ply" or "obj"
/// \param np         an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{mesh_kind}
///     \cgalParamDescription{the closed surface or the wireframe dome}
///     \cgalParamType{`Level_mesh_kind`}
///     \cgalParamDefault{`Level_mesh_kind::surface`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_colors}
///     \cgalParamDescription{vertex colors from the "color" channel when the model has one}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_binary_mode}
///     \cgalParamDescription{CGAL's: PLY in binary, else ASCII}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the paths written, coarsest level first
/// \throws File_error for an unknown extension, a directory that cannot be
///         created, or a file that cannot be written (the files already
///         written stay; each file is complete or absent)
template <class K, class NamedParameters = parameters::Default_named_parameters>
std::vector<std::string> write_all_levels(const std::string& directory, const Multiresolution_model<K>& model,
                                          const std::string& extension = "off",
                                          const NamedParameters& np = parameters::default_values()) {
  const std::string prefix = internal::level_mesh_settings(np).kind == Level_mesh_kind::dome ? "dome_" : "level_";
  const std::string dir = directory.empty() ? std::string(".") : directory;
  internal::check_mesh_extension(dir + "/" + prefix + "0." + extension);
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) throw File_error("cannot write into '" + dir + "': not a directory");
  } else {
    // every missing component (mkdir -p); a component that is a file fails here
    fs::create_directories(dir, ec);
    if (ec) throw File_error("cannot create directory '" + dir + "': " + ec.message());
  }
  const Icosahedral_hierarchy h(model.finest_level());
  std::vector<std::string> written;
  for (int j = model.coarsest_level(); j <= model.finest_level(); ++j) {
    const std::string f = dir + "/" + prefix + std::to_string(j) + "." + extension;
    write_level_mesh(f, model, j, h, np);
    written.push_back(f);
  }
  return written;
}

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
