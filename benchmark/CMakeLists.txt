# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs: benchmark/bench_*.cpp. Not run by ctest (time is a benchmark's business).
find_package(benchmark REQUIRED)
file(GLOB SW_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${SW_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sw_project_options benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test)
endforeach()

# bench_fit_suite: CGAL's data set (default: data/ in the build directory;
# SW_DATA_DIR or --data override) and, when found, Open3D's screened Poisson in its
# own library, so that Open3D's headers never meet CGAL's in one translation unit.
# (SW_BINARY_DIR: test/cgal_data.h, whose uneven sampling the suite shares with the tests)
target_compile_definitions(bench_fit_suite PRIVATE SW_FIT_SUITE_DEFAULT_DATA="${CMAKE_BINARY_DIR}/data"
                                                  SW_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_compile_definitions(bench_genus PRIVATE SW_BENCH_DEFAULT_DATA="${CMAKE_BINARY_DIR}/data")
find_package(Open3D QUIET)
if(TARGET Open3D::Open3D)
  add_library(sw_fit_suite_open3d STATIC fit_suite_open3d.cpp)
  target_link_libraries(sw_fit_suite_open3d PRIVATE Open3D::Open3D)
  find_package(OpenMP QUIET)
  if(TARGET OpenMP::OpenMP_CXX)
    target_link_libraries(sw_fit_suite_open3d PRIVATE OpenMP::OpenMP_CXX)
  endif()
  target_compile_options(sw_fit_suite_open3d PRIVATE -Wall -Wextra)
  target_link_libraries(bench_fit_suite PRIVATE sw_fit_suite_open3d)
  target_compile_definitions(bench_fit_suite PRIVATE SW_WITH_OPEN3D)
  message(STATUS "bench_fit_suite: Open3D ${Open3D_VERSION}")
else()
  message(STATUS "bench_fit_suite: Open3D not found, its rows are skipped")
endif()

# The weighting study (doc/weighting_study.md; scripts/weighting_study.sh runs it):
# a program of its own, not a Google Benchmark.
add_executable(weighting_study weighting_study.cpp)
target_link_libraries(weighting_study PRIVATE sw_project_options)
target_compile_definitions(weighting_study PRIVATE SW_STUDY_DEFAULT_DATA="${CMAKE_BINARY_DIR}/data")
# its quick form (two synthetic shapes and the bull when the data set is there) is
# a test that the study still builds, runs and writes its tables; its figures
# come from scripts/weighting_study.sh
add_test(NAME study.weighting_quick
         COMMAND weighting_study --quick --out ${CMAKE_CURRENT_BINARY_DIR}/weighting_study_quick)
set_tests_properties(study.weighting_quick PROPERTIES PASS_REGULAR_EXPRESSION "done: ")
