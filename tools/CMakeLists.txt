# SPDX-License-Identifier: GPL-3.0-or-later
# The command-line tool `spherical_wavelet` (sources: tools/*.cpp).
file(GLOB SW_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(SW_TOOL_SOURCES)
  add_executable(spherical_wavelet ${SW_TOOL_SOURCES})
  target_link_libraries(spherical_wavelet PRIVATE sw_project_options)
endif()
