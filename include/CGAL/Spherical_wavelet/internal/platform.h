// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file internal/platform.h
/// \brief The package's only operating-system code, each function with a
/// portable fallback: the memory the machine can give (for the memory guards),
/// a huge-page hint for large result buffers and the process id that makes
/// temporary file names unique. POSIX (Linux, macOS) and Windows; elsewhere the
/// fallbacks apply (no memory guard, no hint, id 0).
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_PLATFORM_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_PLATFORM_H

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#if defined(_WIN32)
// windows.h without min/max macros and without the rarely used headers (whose
// `small` and friends clash with ordinary names); it still defines `near` and
// `far` as empty macros: the package uses neither name.
#ifndef NOMINMAX
#define NOMINMAX
#endif
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#include <process.h>
#include <windows.h>
#elif defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#if defined(__APPLE__)
#include <sys/sysctl.h>
#include <sys/types.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#endif
#endif

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// Bytes the machine can give now: on Linux `MemAvailable` of /proc/meminfo;
/// on Windows the available physical memory; else the physical memory size
/// (POSIX `sysconf`, macOS `hw.memsize`); 0 when none is known (then no memory
/// guard applies).
inline std::uint64_t available_memory_bytes() {
#if defined(_WIN32)
  MEMORYSTATUSEX s;
  s.dwLength = sizeof s;
  if (GlobalMemoryStatusEx(&s)) return std::uint64_t(s.ullAvailPhys);
  return 0;
#else
#if defined(__linux__)
  {
    std::ifstream in("/proc/meminfo");
    std::string key, unit;
    std::uint64_t kb = 0;
    while (in >> key >> kb >> unit)
      if (key == "MemAvailable:") return kb * 1024u;
  }
#endif
#if defined(__APPLE__)
  {
    std::uint64_t bytes = 0;
    std::size_t len = sizeof bytes;
    if (sysctlbyname("hw.memsize", &bytes, &len, nullptr, 0) == 0 && bytes > 0) return bytes;
  }
#endif
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) return std::uint64_t(pages) * std::uint64_t(page);
#endif
  return 0;
#endif
}

/// \brief Advises the kernel to back the 2 MiB-aligned interior of [p, p + bytes)
/// with transparent huge pages (Linux `madvise`). A hint: elsewhere, without THP,
/// or when `madvise` fails, nothing changes.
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

/// The id of this process (0 where the platform has none to give).
inline unsigned long process_id() {
#if defined(_WIN32)
  return static_cast<unsigned long>(_getpid());
#elif defined(__unix__) || defined(__APPLE__)
  return static_cast<unsigned long>(::getpid());
#else
  return 0;
#endif
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
