# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.20)
project(Spherical_wavelet VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(SPHERICAL_WAVELET_BUILD_TESTS "Build the tests" ON)
option(SPHERICAL_WAVELET_BUILD_EXAMPLES "Build the examples" ON)
option(SPHERICAL_WAVELET_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SPHERICAL_WAVELET_BUILD_TOOLS "Build the command-line tool" ON)
option(SPHERICAL_WAVELET_WITH_TBB "Use TBB when found" ON)
option(SPHERICAL_WAVELET_BUILD_DOC "Add the doc target (the Doxygen manual)" ON)

# Quiet CGAL's message about the build type.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
# GMP and MPFR reach the target through CGAL::CGAL (CGAL_SetupGMP, which fails
# itself when they are missing); the exact weighting calls MPFR directly, so a
# CGAL told not to use them cannot serve.
if(CGAL_DISABLE_GMP)
  message(FATAL_ERROR "Spherical_wavelet needs GMP and MPFR (Exact_spherical_area): "
                      "install libgmp-dev and libmpfr-dev, and do not set CGAL_DISABLE_GMP")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)

include(GNUInstallDirs)
add_library(Spherical_wavelet INTERFACE)
add_library(CGAL::Spherical_wavelet ALIAS Spherical_wavelet)
target_include_directories(Spherical_wavelet INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Spherical_wavelet INTERFACE cxx_std_17)
target_link_libraries(Spherical_wavelet INTERFACE CGAL::CGAL CGAL::Eigen3_support)
set(SW_HAVE_TBB OFF)
if(SPHERICAL_WAVELET_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(Spherical_wavelet INTERFACE CGAL::TBB_support)
    set(SW_HAVE_TBB ON)
  endif()
endif()
message(STATUS "Spherical_wavelet: TBB ${SW_HAVE_TBB}")

# ---- install + package config ----
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Spherical_wavelet EXPORT Spherical_waveletTargets)
install(EXPORT Spherical_waveletTargets NAMESPACE CGAL::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Spherical_wavelet)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/Spherical_waveletConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Spherical_waveletConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Spherical_wavelet)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Spherical_waveletConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Spherical_waveletConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Spherical_waveletConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Spherical_wavelet)

# Settings shared by the project's own programs.
add_library(sw_project_options INTERFACE)
target_link_libraries(sw_project_options INTERFACE CGAL::Spherical_wavelet)
target_compile_options(sw_project_options INTERFACE -Wall -Wextra)

enable_testing()
if(SPHERICAL_WAVELET_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(SPHERICAL_WAVELET_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SPHERICAL_WAVELET_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(SPHERICAL_WAVELET_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(SPHERICAL_WAVELET_BUILD_DOC)
  add_subdirectory(doc)
endif()
