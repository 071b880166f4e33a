// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file internal/concurrency.h
/// \brief The package's one reading of CGAL's `ConcurrencyTag`.
#ifndef CGAL_SPHERICAL_WAVELET_INTERNAL_CONCURRENCY_H
#define CGAL_SPHERICAL_WAVELET_INTERNAL_CONCURRENCY_H

#include <CGAL/tags.h>

#include <cstddef>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

namespace CGAL {
namespace Spherical_wavelet {
namespace internal {

/// True when `ConcurrencyTag` asks for TBB: `CGAL::Parallel_tag`, or
/// `CGAL::Parallel_if_available_tag` in a build linked with TBB. Parallel runs
/// give the same result bitwise. `CGAL::Parallel_tag` without TBB does not compile,
/// as in CGAL.
template <class ConcurrencyTag>
constexpr bool is_parallel() {
  static_assert(std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value ||
                    std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "ConcurrencyTag: CGAL::Sequential_tag, CGAL::Parallel_tag or CGAL::Parallel_if_available_tag");
#ifdef CGAL_LINKED_WITH_TBB
  return std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value;
#else
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag requires TBB; use Parallel_if_available_tag");
  return false;
#endif
}

/// The threads a parallel section may run on now: the current arena's, capped by
/// a `tbb::global_control` the caller set (the arena alone does not see that cap,
/// and work computed ahead for a second thread would then run on the only one).
/// 1 without TBB.
inline int available_threads() {
#ifdef CGAL_LINKED_WITH_TBB
  const std::size_t cap = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  const int arena = tbb::this_task_arena::max_concurrency();
  return cap < std::size_t(arena) ? int(cap) : arena;
#else
  return 1;
#endif
}

} // namespace internal
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
