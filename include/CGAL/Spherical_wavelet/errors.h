// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 Spherical_wavelet developers.
/// \file errors.h
/// \ingroup PkgSphericalWaveletErrors
/// \brief Exception types thrown by every public entry point of the package.
///
/// All exceptions derive from `CGAL::Spherical_wavelet::Error`, itself a
/// `std::runtime_error`, so `catch (const std::exception&)` sees every one.
/// `what()` is a single line meant for a user: it names the input at fault.
#ifndef CGAL_SPHERICAL_WAVELET_ERRORS_H
#define CGAL_SPHERICAL_WAVELET_ERRORS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Spherical_wavelet {
/** \addtogroup PkgSphericalWaveletErrors
 *  @{ */

/// Base of all errors of the package.
class Error : public std::runtime_error {
public:
  /// \param what a one-line message naming the input at fault
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Input data is unusable: empty, non-finite, degenerate, out of range.
class Invalid_input : public Error {
public:
  /// \param what a one-line message naming the input at fault
  explicit Invalid_input(const std::string& what) : Error(what) {}
};

/// A requested level would need more memory than allowed (the message names
/// the number of bytes needed and the limit).
class Memory_limit_exceeded : public Error {
public:
  /// \param what a one-line message naming the input at fault
  explicit Memory_limit_exceeded(const std::string& what) : Error(what) {}
};

/// A file could not be opened, read or written.
class File_error : public Error {
public:
  /// \param what a one-line message naming the input at fault
  explicit File_error(const std::string& what) : Error(what) {}
};

/// A file was read but its content is malformed, truncated or fails its checksum.
class Corrupt_file : public File_error {
public:
  /// \param what a one-line message naming the input at fault
  explicit Corrupt_file(const std::string& what) : File_error(what) {}
};

/// The operation was cancelled by a visitor.
class Cancelled : public Error {
public:
  /// \param what a one-line message naming the input at fault
  explicit Cancelled(const std::string& what) : Error(what) {}
};

/** @} */
} // namespace Spherical_wavelet
} // namespace CGAL

#endif
