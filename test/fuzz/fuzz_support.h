// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the fuzz harnesses: a check that aborts (so that libFuzzer
// and the replay test report it, whatever NDEBUG says), scratch files in
// memory-backed storage, and the rule every documented error obeys.
#ifndef SW_TEST_FUZZ_SUPPORT_H
#define SW_TEST_FUZZ_SUPPORT_H

#include <CGAL/Spherical_wavelet/internal/platform.h>
#include <CGAL/Spherical_wavelet/errors.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

namespace sw_fuzz {

[[noreturn]] inline void fail(const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "%s:%d: fuzz check failed: %s\n", file, line, what.c_str());
  std::fflush(stderr);
  std::abort();
}

#define SW_FUZZ_CHECK(cond, what)                                                                        \
  do {                                                                                                   \
    if (!(cond)) ::sw_fuzz::fail(__FILE__, __LINE__, std::string(#cond " -- ") + std::string(what));    \
  } while (0)

/// A path for scratch file `name` of this process: /dev/shm when usable (no
/// disk traffic per input), else the system's temporary directory.
inline std::string scratch_path(const std::string& name) {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    const std::filesystem::path shm("/dev/shm");
    if (std::filesystem::is_directory(shm, ec) && ::access(shm.c_str(), W_OK) == 0) return shm;
    return std::filesystem::temp_directory_path();
  }();
  return (dir / ("sw_fuzz_" + std::to_string(CGAL::Spherical_wavelet::internal::process_id()) + "_" + name)).string();
}

inline void write_bytes(const std::string& path, const void* data, std::size_t size) {
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  os.write(static_cast<const char*>(data), std::streamsize(size));
  os.flush();
  SW_FUZZ_CHECK(bool(os), "cannot write scratch file " + path);
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  SW_FUZZ_CHECK(bool(is), "cannot read scratch file " + path);
  return std::string(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
}

/// Removes a scratch file when it goes out of scope, whatever happens in between.
struct Scratch_file {
  std::string path;
  explicit Scratch_file(const std::string& name) : path(scratch_path(name)) {}
  ~Scratch_file() { std::remove(path.c_str()); }
  Scratch_file(const Scratch_file&) = delete;
  Scratch_file& operator=(const Scratch_file&) = delete;
};

/// Every error of the package has a non-empty one-line message (errors.h).
inline void check_error_message(const CGAL::Spherical_wavelet::Error& e) {
  const std::string what = e.what();
  SW_FUZZ_CHECK(!what.empty(), "empty error message");
  SW_FUZZ_CHECK(what.find('\n') == std::string::npos, "error message is not one line: " + what);
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

} // namespace sw_fuzz

#endif
