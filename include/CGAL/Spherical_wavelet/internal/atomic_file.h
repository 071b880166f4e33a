// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// Output files are never left half-written: write to a temporary file in the
// same directory (same extension, so extension-driven writers still work),
// then rename it over the target (std::filesystem::rename: rename(2) on POSIX,
// atomic there; a replacing move on Windows).
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_ATOMIC_FILE_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_ATOMIC_FILE_H

#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/platform.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// RAII: `path()` names a temporary sibling of `target`; `commit()` renames it
/// onto the target; destruction without commit removes it.
class Atomic_output {
public:
  explicit Atomic_output(const std::string& target) : target_(target) {
    const std::size_t slash = target.find_last_of('/');
    const std::size_t dot = target.find_last_of('.');
    const std::string ext = (dot != std::string::npos && (slash == std::string::npos || dot > slash))
                                ? target.substr(dot)
                                : std::string();
    const std::string stem = target.substr(0, target.size() - ext.size());
    tmp_ = stem + ".tmp" + std::to_string(process_id()) + "_" + std::to_string(counter()++) + ext;
  }
  ~Atomic_output() {
    if (!committed_) std::remove(tmp_.c_str());
  }
  Atomic_output(const Atomic_output&) = delete;
  Atomic_output& operator=(const Atomic_output&) = delete;

  const std::string& path() const { return tmp_; }

  void commit() {
    std::error_code ec;
    std::filesystem::rename(tmp_, target_, ec);
    if (ec) throw File_error("cannot write '" + target_ + "': " + ec.message());
    committed_ = true;
  }

private:
  static unsigned& counter() {
    static unsigned c = 0;
    return c;
  }
  std::string target_, tmp_;
  bool committed_ = false;
};

/// Writes `target` atomically through a binary stream filled by `fill`.
inline void write_file_atomically(const std::string& target, const std::function<void(std::ostream&)>& fill) {
  Atomic_output out(target);
  {
    std::ofstream os(out.path(), std::ios::binary | std::ios::trunc);
    if (!os) throw File_error("cannot create '" + target + "': " + std::strerror(errno));
    fill(os);
    os.flush();
    if (!os) throw File_error("error while writing '" + target + "'");
  }
  out.commit();
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
