// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file Multiresolution_coefficients.h
/// \ingroup PkgSphericalWaveletTransform
/// \brief The critically sampled bio-Haar representation of a function on the
/// facets of level J: the F_c scaling coefficients of a coarsest level c (20 for
/// c = 0) and 3 details per parent for every level c..J−1 (eqs 14–15).
///
/// Flat layout (F values for F = F_J facets, no overhead):
/// \code
///   [ λ_c,0 … λ_c,F_c−1 | γ_c | γ_c+1 | … | γ_J−1 ]
///   γ_j,k,l (l = 1..3) is at index F_j + 3k + (l − 1)
/// \endcode
/// so the prefix of length F_{j} holds everything needed for level j.
#ifndef CGAL_SPHERICAL_WAVELET_MULTIRESOLUTION_COEFFICIENTS_H
#define CGAL_SPHERICAL_WAVELET_MULTIRESOLUTION_COEFFICIENTS_H

#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Value_traits.h>
#include <CGAL/Spherical_wavelet/errors.h>
#include <CGAL/Spherical_wavelet/internal/memory.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletTransform
 *  @{ */

namespace internal {
/// \brief Gives `v` n values that the caller overwrites, every one, before reading
/// any: the old contents are dropped (no copy on growth), a new large buffer is
/// advised to use huge pages (`reserve_with_huge_pages`), then `resize(n)`.
///
/// `resize` value-initialises the new values. For a class whose user-provided
/// default constructor leaves its members uninitialised (CGAL's `Point_3` and
/// `Vector_3` on double kernels, fixed-size Eigen vectors) that writes nothing, so
/// every page is first touched by the transform's own write, in the thread that
/// writes it. For trivially default-constructible types (`double`, `std::array`)
/// it writes zeros: a `std::vector<T>` with the standard allocator, the type that
/// `data()` exposes, has no way to grow without writing such values, and another
/// allocator would change that type. Types without a default constructor get
/// `Value_traits<T>::zero()`.
template <class T>
void resize_for_overwrite(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) std::vector<T>().swap(v);
  reserve_with_huge_pages(v, n);
  if constexpr (std::is_default_constructible<T>::value) v.resize(n);
  else v.assign(n, Value_traits<T>::zero());
}

struct Coefficients_access;
} // namespace internal

/// \brief Coefficients of the bio-Haar transform of F_J values of type `T`, in the flat
/// layout above; produced by `analyze()`, consumed by `synthesize()`.
template <class T>
class Multiresolution_coefficients {
public:
  using Value = T; ///< the value type (a model of what `Value_traits<T>` needs)

  Multiresolution_coefficients() = default;
  /// Zero coefficients for levels `coarsest_level`..`finest_level`.
  Multiresolution_coefficients(int coarsest_level, int finest_level)
      : coarsest_(coarsest_level), finest_(finest_level) {
    check_levels();
    // huge pages: the first touch of 4 KiB pages would cost more than the analysis filling them
    internal::reserve_with_huge_pages(data_, number_of_facets(finest_level));
    data_.assign(number_of_facets(finest_level), Value_traits<T>::zero());
  }

  /// c, the level of the scaling coefficients.
  int coarsest_level() const { return coarsest_; }
  /// J, the level of the data.
  int finest_level() const { return finest_; }
  /// Number of coefficients: F_J (critically sampled).
  std::size_t size() const { return data_.size(); }

  /// Scaling coefficient λ_c,k of the coarsest level.
  T& scaling(std::size_t k) { return data_[k]; }
  /// \copydoc scaling(std::size_t)
  const T& scaling(std::size_t k) const { return data_[k]; }

  /// Detail γ_j,k,l, l in {1, 2, 3}, coarsest ≤ j < finest.
  T& detail(int j, std::size_t k, int l) { return data_[detail_index(j, k, l)]; }
  /// \copydoc detail(int, std::size_t, int)
  const T& detail(int j, std::size_t k, int l) const { return data_[detail_index(j, k, l)]; }

  /// Access by (level, facet, slot): slot 0 is the scaling coefficient (only
  /// at the coarsest level), slots 1..3 the details of parent `facet` of `level`.
  T& coefficient(int level, std::size_t facet, int slot) {
    return slot == 0 ? data_.at(check_scaling(level, facet)) : data_.at(detail_index(level, facet, slot));
  }
  /// \copydoc coefficient(int, std::size_t, int)
  const T& coefficient(int level, std::size_t facet, int slot) const {
    return slot == 0 ? data_.at(check_scaling(level, facet)) : data_.at(detail_index(level, facet, slot));
  }

  /// The details of level j as a contiguous range of 3·F_j values.
  T* details_begin(int j) { return data_.data() + number_of_facets(j); }
  /// Past the details of level j.
  T* details_end(int j) { return data_.data() + number_of_facets(j + 1); }
  /// \copydoc details_begin(int)
  const T* details_begin(int j) const { return data_.data() + number_of_facets(j); }
  /// \copydoc details_end(int)
  const T* details_end(int j) const { return data_.data() + number_of_facets(j + 1); }

  /// Sets every detail of level j to zero (used by denoising).
  void zero_details(int j) {
    check_detail_level(j);
    std::fill(details_begin(j), details_end(j), Value_traits<T>::zero());
  }

  /// All F_J coefficients in the flat layout (e.g. to store or stream them).
  std::vector<T>& data() { return data_; }
  /// \copydoc data()
  const std::vector<T>& data() const { return data_; }

  /// Index in `data()` of the first detail of level j: F_j.
  static std::size_t detail_offset(int j) { return number_of_facets(j); }

private:
  friend struct internal::Coefficients_access;
  struct For_overwrite {};
  /// Levels as above, F_J values left for the analysis to write, all of them:
  /// no zero fill, so each page is first touched where the analysis writes it.
  Multiresolution_coefficients(For_overwrite, int coarsest_level, int finest_level)
      : coarsest_(coarsest_level), finest_(finest_level) {
    check_levels();
    internal::resize_for_overwrite(data_, number_of_facets(finest_level));
  }

  void check_levels() const {
    if (coarsest_ < 0 || finest_ < coarsest_ || finest_ > maximum_supported_level)
      throw Invalid_input("Multiresolution_coefficients: levels " + std::to_string(coarsest_) + ".." +
                          std::to_string(finest_) + " are not 0 <= coarsest <= finest <= " +
                          std::to_string(maximum_supported_level));
  }
  void check_detail_level(int j) const {
    if (j < coarsest_ || j >= finest_)
      throw Invalid_input("Multiresolution_coefficients: no details at level " + std::to_string(j) +
                          " (details exist for levels " + std::to_string(coarsest_) + ".." +
                          std::to_string(finest_ - 1) + ")");
  }
  std::size_t check_scaling(int level, std::size_t k) const {
    if (level != coarsest_ || k >= number_of_facets(coarsest_))
      throw Invalid_input("Multiresolution_coefficients: slot 0 exists only at the coarsest level " +
                          std::to_string(coarsest_));
    return k;
  }
  std::size_t detail_index(int j, std::size_t k, int l) const {
    check_detail_level(j);
    if (l < 1 || l > 3 || k >= number_of_facets(j))
      throw Invalid_input("Multiresolution_coefficients: no detail (" + std::to_string(j) + ", " +
                          std::to_string(k) + ", " + std::to_string(l) + ")");
    return number_of_facets(j) + 3 * k + std::size_t(l - 1);
  }

  int coarsest_ = 0;
  int finest_ = 0;
  std::vector<T> data_;
};

namespace internal {
/// The transform's access to the storage-only constructor.
struct Coefficients_access {
  /// Coefficients of levels c..J whose F_J values the caller then writes, every one.
  template <class T>
  static Multiresolution_coefficients<T> for_overwrite(int coarsest_level, int finest_level) {
    return Multiresolution_coefficients<T>(typename Multiresolution_coefficients<T>::For_overwrite{}, coarsest_level,
                                           finest_level);
  }
};
} // namespace internal

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
