# SPDX-License-Identifier: GPL-3.0-or-later
# The reference and user manual: `cmake --build <build> --target doc` writes
# <build>/doc/html/index.html with Doxygen and Graphviz. Any Doxygen warning
# (undocumented public entity, broken reference, missing snippet or image)
# fails the target.
find_package(Doxygen COMPONENTS dot)

set(SW_SOURCE_DIR ${PROJECT_SOURCE_DIR})
set(SW_DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
set(SW_DOC_WARN_LOG ${CMAKE_CURRENT_BINARY_DIR}/doxygen_warnings.log)

if(NOT DOXYGEN_FOUND OR NOT TARGET Doxygen::dot)
  message(STATUS "Spherical_wavelet: doxygen or graphviz (dot) not found; "
                 "the doc target only says how to install them")
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E echo "doc: needs doxygen and graphviz: scripts/install_deps.sh --doc, then reconfigure"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
  return()
endif()

# The manual links to the repository's Markdown pages (doc/*.md,
# benchmark/README.md) by a path relative to the HTML pages.
file(RELATIVE_PATH SW_DOC_SOURCE_FROM_HTML ${CMAKE_CURRENT_BINARY_DIR}/html ${PROJECT_SOURCE_DIR})
# The input filter (brief_filter.py) needs Python 3; without it, briefs may end
# at an abbreviation's dot, nothing else changes.
find_package(Python3 COMPONENTS Interpreter)
set(SW_DOC_INPUT_FILTER "")
if(Python3_Interpreter_FOUND)
  set(SW_DOC_INPUT_FILTER "\"${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/doc/Spherical_wavelet/brief_filter.py\"")
endif()
get_filename_component(SW_DOT_DIR "${DOXYGEN_DOT_EXECUTABLE}" DIRECTORY)
set(SW_DOXYFILE ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile)
configure_file(${PROJECT_SOURCE_DIR}/doc/Spherical_wavelet/Doxyfile.in ${SW_DOXYFILE} @ONLY)

# Runs Doxygen, prints its warnings and fails when there is any: the exit
# status (WARN_AS_ERROR = FAIL_ON_WARNINGS), an empty log and an empty stderr
# (where the configuration's own warnings go) are all required.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/run_doxygen.cmake CONTENT [==[
file(REMOVE "@SW_DOC_WARN_LOG@")
execute_process(COMMAND "@DOXYGEN_EXECUTABLE@" "@SW_DOXYFILE@"
                WORKING_DIRECTORY "@CMAKE_CURRENT_BINARY_DIR@"
                RESULT_VARIABLE rc
                ERROR_VARIABLE err)
set(log "${err}")
if(EXISTS "@SW_DOC_WARN_LOG@")
  file(READ "@SW_DOC_WARN_LOG@" warnings)
  string(APPEND log "${warnings}")
endif()
if(NOT rc EQUAL 0 OR NOT log STREQUAL "")
  string(REGEX MATCHALL "\n" lines "${log}")
  list(LENGTH lines n)
  message("${log}")
  message(FATAL_ERROR "doc: doxygen failed (exit status ${rc}, ${n} warning lines in @SW_DOC_WARN_LOG@)")
endif()
message(STATUS "doc: @CMAKE_CURRENT_BINARY_DIR@/html/index.html, no warning")
]==] @ONLY)

add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_BINARY_DIR}/run_doxygen.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Building the manual with Doxygen"
  VERBATIM)
