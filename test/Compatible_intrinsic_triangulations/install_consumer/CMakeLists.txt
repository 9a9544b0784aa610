# SPDX-License-Identifier: GPL-3.0-or-later
# A project that uses the installed package (the test install:consumer configures and builds it
# against `cmake --install` of the build tree).
cmake_minimum_required(VERSION 3.16)
project(cit_install_consumer LANGUAGES CXX)
find_package(CGAL_Compatible_intrinsic_triangulations 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Compatible_intrinsic_triangulations)
