// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
// Memory guard shared by every builder that allocates per-level arrays.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_MEMORY_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_MEMORY_H

#include <CGAL/Spherical_wavelet/errors.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// Bytes the machine can give now: `MemAvailable` of /proc/meminfo, else the
/// physical memory size; 0 when neither is known (then no guard applies).
inline std::uint64_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit) {
    if (key == "MemAvailable:") return kb * 1024u;
  }
  long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) return std::uint64_t(pages) * std::uint64_t(page);
  return 0;
}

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

/// \brief Advises the kernel to back the 2 MiB-aligned interior of [p, p + bytes)
/// with transparent huge pages (Linux). A hint: without THP, or when `madvise`
/// fails, nothing changes.
inline void advise_huge_pages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t huge = std::size_t(2) << 20;
  const std::uintptr_t b = reinterpret_cast<std::uintptr_t>(p), e = b + bytes;
  const std::uintptr_t hb = (b + huge - 1) & ~(huge - 1), he = e & ~(huge - 1);
  if (he > hb) madvise(reinterpret_cast<void*>(hb), he - hb, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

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
