# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.20)
project(Spherical_wavelet_consumer LANGUAGES CXX)
find_package(Spherical_wavelet REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Spherical_wavelet)
