# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz harnesses of the package's readers (README.md here), built two ways:
# - within the project's tests (test/CMakeLists.txt adds this directory): per
#   harness H, fuzz_replay_H (replay.cpp + the harness, the normal compiler) and
#   the ctest test fuzz.replay.H, which feeds it corpus/H and regressions/H;
# - as a project of its own (scripts/fuzz.sh: cmake -S test/fuzz with clang++):
#   per harness H, the libFuzzer executable fuzz_H, with ASan and UBSan.
cmake_minimum_required(VERSION 3.20)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(Spherical_wavelet_fuzz LANGUAGES CXX)
  set(SW_FUZZ_STANDALONE ON)
else()
  set(SW_FUZZ_STANDALONE OFF)
endif()

# Harness H: its source and compile definitions.
set(SW_FUZZ_HARNESSES xyz ply off model)
foreach(h xyz ply off)
  set(SW_FUZZ_${h}_SOURCE fuzz_point_cloud.cpp)
  set(SW_FUZZ_${h}_DEFINITIONS "SW_FUZZ_FORMAT=\"${h}\"")
endforeach()
set(SW_FUZZ_model_SOURCE fuzz_model.cpp)
set(SW_FUZZ_model_DEFINITIONS "")

if(NOT SW_FUZZ_STANDALONE)
  foreach(h ${SW_FUZZ_HARNESSES})
    add_executable(fuzz_replay_${h} replay.cpp ${SW_FUZZ_${h}_SOURCE})
    target_link_libraries(fuzz_replay_${h} PRIVATE sw_project_options)
    target_compile_definitions(fuzz_replay_${h} PRIVATE ${SW_FUZZ_${h}_DEFINITIONS})
    add_test(NAME fuzz.replay.${h}
             COMMAND fuzz_replay_${h} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
    set_tests_properties(fuzz.replay.${h} PROPERTIES TIMEOUT 300)
  endforeach()
  return()
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzzers need clang++ with libFuzzer (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)

# Optimised a little for speed, with assertions (no NDEBUG), whatever the build type.
set(SW_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)
foreach(h ${SW_FUZZ_HARNESSES})
  add_executable(fuzz_${h} ${SW_FUZZ_${h}_SOURCE})
  target_include_directories(fuzz_${h} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
  target_link_libraries(fuzz_${h} PRIVATE CGAL::CGAL CGAL::Eigen3_support)
  target_compile_definitions(fuzz_${h} PRIVATE ${SW_FUZZ_${h}_DEFINITIONS})
  target_compile_options(fuzz_${h} PRIVATE ${SW_FUZZ_FLAGS} -UNDEBUG -Wall -Wextra)
  target_link_options(fuzz_${h} PRIVATE ${SW_FUZZ_FLAGS})
endforeach()

# The seed corpora's generator (make_seeds.cpp); not built by default.
add_executable(make_seeds EXCLUDE_FROM_ALL make_seeds.cpp)
target_include_directories(make_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
target_link_libraries(make_seeds PRIVATE CGAL::CGAL CGAL::Eigen3_support)
