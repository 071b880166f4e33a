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
