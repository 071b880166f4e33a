// SPDX-License-Identifier: GPL-3.0-or-later
// Checks of the tool's output paths, made before any input is read or any work
// starts, so that a long fit does not end on an output that cannot be written:
// the extension, not an input file, a directory that exists and takes a new
// file, no read-only file replaced. Writing itself stays atomic (the library's
// internal/atomic_file.h: temporary sibling, then rename), which also covers
// whatever changes between the check and the write.
#ifndef SW_TOOLS_OUTPUT_CHECKS_H
#define SW_TOOLS_OUTPUT_CHECKS_H

#include "commands.h"

#include <CGAL/Spherical_wavelet/read_point_cloud.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace sw_tool {

/// An output that cannot be written (missing or read-only directory, read-only
/// file): a failure of the environment, exit status 1.
struct Output_error : std::runtime_error {
  explicit Output_error(const std::string& s) : std::runtime_error(s) {}
};

/// Extension of the model files `fit` and `denoise` write.
inline const std::string model_extension = "swm";

using CGAL::Spherical_wavelet::lower_case_extension;

/// Usage error unless `out` (given with `option`) ends in .swm.
inline void check_model_extension(const std::string& option, const std::string& out) {
  const std::string e = lower_case_extension(out);
  if (e != model_extension)
    throw Usage_error(option + " " + out + ": a model file must end in ." + model_extension + " (got " +
                      (e.empty() ? std::string("no extension") : "'." + e + "'") +
                      "; `surface` and `simplify` write meshes)");
}

/// Usage error unless `out` ends in a mesh extension the tool writes.
inline void check_mesh_extension(const std::string& option, const std::string& out) {
  const std::string e = lower_case_extension(out);
  if (e != "off" && e != "ply" && e != "obj")
    throw Usage_error(option + " " + out + ": unknown mesh format " +
                      (e.empty() ? std::string("(no extension)") : "'." + e + "'") + " (accepted: .off, .ply, .obj)");
}

/// Usage error when `out` names the same file as the input `in` (same path,
/// a symbolic or hard link to it): writing it would replace the input.
inline void check_not_input(const std::string& option, const std::string& out, const std::string& in,
                            const std::string& input_name) {
  namespace fs = std::filesystem;
  std::error_code ec1, ec2, ec3;
  bool same = fs::equivalent(fs::path(in), fs::path(out), ec1);
  if (!same) {
    const fs::path a = fs::weakly_canonical(fs::path(in), ec2), b = fs::weakly_canonical(fs::path(out), ec3);
    same = !ec2 && !ec3 && a == b;
  }
  if (same)
    throw Usage_error(option + " " + out + " is the input " + input_name + " itself: give another output file");
}

/// Output_error unless `dir` is an existing directory in which a new file can
/// be created: its permission bits allow writing and a probe file can be made
/// (and is removed at once). `out` is the output named in the message.
inline void check_writable_directory(const std::string& dir, const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) {
    // a path through a file ('notes.txt/x.swm'): name the file, not a missing directory
    std::error_code e;
    fs::path up = fs::path(dir).parent_path();
    while (!up.empty() && !fs::exists(up, e)) up = up.parent_path();
    if (!up.empty() && !fs::is_directory(up, e))
      throw Output_error("cannot write '" + out + "': '" + up.string() + "' is not a directory");
    throw Output_error("cannot write '" + out + "': directory '" + dir + "' " +
                       (st.type() == fs::file_type::not_found ? std::string("does not exist") : ec.message()));
  }
  if (!fs::is_directory(st)) throw Output_error("cannot write '" + out + "': '" + dir + "' is not a directory");
#ifndef _WIN32
  // No write bit at all: read-only even for a user (root) whom the system would
  // let write. (Windows' read-only attribute on a folder does not stop writing.)
  const fs::perms w = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
  if ((st.permissions() & w) == fs::perms::none)
    throw Output_error("cannot write '" + out + "': directory '" + dir + "' is read-only");
#endif
  // a probe file created exclusively (another random name if one is there), removed at once
  std::random_device random;
  std::string probe;
  std::FILE* f = nullptr;
  for (int attempt = 0; attempt < 100 && !f; ++attempt) {
    probe = (fs::path(dir) / (".spherical_wavelet.tmpcheck_" + std::to_string(random()) + "_" +
                              std::to_string(attempt)))
                .string();
    errno = 0;
    f = std::fopen(probe.c_str(), "wbx");
    if (!f && errno != EEXIST) break;
  }
  if (!f)
    throw Output_error("cannot write '" + out + "': cannot create a file in directory '" + dir +
                       "': " + (errno ? std::strerror(errno) : "unknown error"));
  std::fclose(f);
  std::remove(probe.c_str());
}

/// Output_error when an existing `out` may not be replaced: a directory, not a
/// regular file, or read-only (no write bit, or not writable by this user).
inline void check_replaceable(const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(out, ec);
  if (st.type() == fs::file_type::not_found) return; // a new file
  if (ec) throw Output_error("cannot write '" + out + "': " + ec.message());
  if (fs::is_directory(st)) throw Output_error("cannot write '" + out + "': it is a directory");
  if (!fs::is_regular_file(st)) throw Output_error("cannot write '" + out + "': not a regular file");
  const fs::perms w = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
  // opened for appending, which changes nothing, to ask whether this user may write it
  bool writable = (st.permissions() & w) != fs::perms::none;
  if (writable) {
    std::FILE* f = std::fopen(out.c_str(), "ab");
    writable = f != nullptr;
    if (f) std::fclose(f);
  }
  if (!writable) throw Output_error("cannot write '" + out + "': the file is read-only (left as it is)");
}

/// Output file `out`: replaceable if it exists, in a writable directory.
inline void check_output_file(const std::string& out) {
  if (out.empty()) throw Usage_error("empty output file name");
  check_replaceable(out);
  const std::filesystem::path parent = std::filesystem::path(out).parent_path();
  check_writable_directory(parent.empty() ? std::string(".") : parent.string(), out);
}

/// Output directory `dir`, created with its missing parents when absent: it,
/// or its nearest existing ancestor, must be a writable directory.
inline void check_output_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw Usage_error("empty output directory name");
  fs::path p(dir);
  std::error_code ec;
  while (!p.empty() && !fs::exists(p, ec)) p = p.parent_path();
  const std::string existing = p.empty() ? std::string(".") : p.string();
  const fs::file_status st = fs::status(existing, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw Output_error("cannot write into '" + dir + "': '" + existing + "' is not a directory");
  check_writable_directory(existing, dir);
}

} // namespace sw_tool

#endif
