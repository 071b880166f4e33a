# SPDX-License-Identifier: GPL-3.0-or-later
# Few executables, many GoogleTest cases each: one test_<family>.cpp per header family
# (CGAL translation units are expensive to compile).
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB SW_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${SW_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sw_project_options GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SW_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()

# A consumer project built against an install into a temporary prefix proves
# find_package(Spherical_wavelet) works.
add_test(NAME install.consumer
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
          -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(install.consumer PROPERTIES TIMEOUT 600)

# Replays of the fuzz harnesses' corpora and past reproducers (fuzz/README.md):
# fuzz.replay.xyz, .ply, .off, .model.
add_subdirectory(fuzz)
