# SPDX-License-Identifier: GPL-3.0-or-later
# Every examples/*.cpp is a teaching program, built and run by ctest with no
# argument. They look for CGAL's data set in $SW_DATA_DIR, then in the build
# tree's data/data (as the tests do), and otherwise use a generated shape.
file(GLOB SW_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${SW_EXAMPLES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sw_project_options)
  target_compile_definitions(${name} PRIVATE SW_EXAMPLE_DATA_DIR="${PROJECT_BINARY_DIR}/data/data")
  # each in its own directory: the files one writes do not meet another's under ctest -j
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/run/${name})
  add_test(NAME example.${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/run/${name})
endforeach()
