// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// Memory guard shared by every builder that allocates per-level arrays.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_MEMORY_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_MEMORY_H

#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/platform.h>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

inline std::string human_bytes(std::uint64_t b) {
  std::ostringstream s;
  s.precision(3);
  if (b >= (1ull << 30)) s << double(b) / double(1ull << 30) << " GiB";
  else if (b >= (1ull << 20)) s << double(b) / double(1ull << 20) << " MiB";
  else s << b << " bytes";
  return s.str();
}

/// Throws Memory_limit_exceeded when `needed` exceeds `limit` (0 = the
/// machine's available memory).
inline void check_memory(std::uint64_t needed, std::uint64_t limit, const std::string& what) {
  if (limit == 0) limit = available_memory_bytes();
  if (limit != 0 && needed > limit) {
    throw Memory_limit_exceeded(what + " needs " + human_bytes(needed) + " (" + std::to_string(needed) +
                                " bytes) but only " + human_bytes(limit) + " are allowed");
  }
}

/// A buffer of at least this many bytes is advised to use transparent huge pages.
constexpr std::size_t huge_page_buffer_bytes = std::size_t(8) << 20;

/// \brief Gives `v` room for n values, *dropping its contents* when it must grow
/// (for result buffers about to be overwritten); a new buffer of at least
/// `huge_page_buffer_bytes` is first advised to use transparent huge pages, since
/// first-touch page faults in 4 KiB pages cost more than the transform that fills
/// it (benchmark/README.md §Core).
template <class T>
void reserve_with_huge_pages(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n && n * sizeof(T) >= huge_page_buffer_bytes) {
    std::vector<T>().swap(v);
    v.reserve(n);
    advise_huge_pages(v.data(), n * sizeof(T));
  }
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
