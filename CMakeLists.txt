# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(Compatible_intrinsic_triangulations VERSION 0.1 LANGUAGES CXX)

option(CIT_BUILD_TESTS "Build the Catch2 test suite" ON)
option(CIT_BUILD_EXAMPLES "Build the example programs" ON)
option(CIT_BUILD_BENCHMARKS "Build the benchmarks (use a Release build)" OFF)
option(CIT_BUILD_DOC "Add a 'doc' target running Doxygen" OFF)
option(CIT_USE_TBB "Use TBB for parallel loops when found" ON)
option(CIT_USE_CHOLMOD
       "Use SuiteSparse CHOLMOD (supernodal Cholesky) in the optimizer when found" ON)
option(CIT_WARNINGS_AS_ERRORS "Compile with -Wall -Wextra -Wpedantic -Werror" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
set(CGAL_DATA_DIR "${PROJECT_SOURCE_DIR}/examples/Compatible_intrinsic_triangulations/data")
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)

add_library(CGAL_CIT INTERFACE)
add_library(CGAL::Compatible_intrinsic_triangulations ALIAS CGAL_CIT)
include(GNUInstallDirs)
target_include_directories(CGAL_CIT INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(CGAL_CIT PROPERTIES EXPORT_NAME Compatible_intrinsic_triangulations)
target_link_libraries(CGAL_CIT INTERFACE CGAL::CGAL CGAL::Eigen3_support)
target_compile_features(CGAL_CIT INTERFACE cxx_std_17)

if(CIT_USE_TBB)
  find_package(TBB QUIET)
  if(TBB_FOUND)
    include(CGAL_TBB_support)
    target_link_libraries(CGAL_CIT INTERFACE CGAL::TBB_support)
    set(CIT_WITH_TBB ON)
    message(STATUS "CIT: TBB found, parallel loops enabled")
  else()
    message(STATUS "CIT: TBB not found, running serially")
  endif()
endif()

# Optional: CHOLMOD factorizes the optimizer's systems several times faster than Eigen's
# simplicial LDLT (12x on a 40k-variable system with a serial OpenBLAS); without it, Eigen's
# own factorization is used.
if(CIT_USE_CHOLMOD)
  find_path(CIT_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CIT_CHOLMOD_LIBRARY cholmod)
  find_library(CIT_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
  if(CIT_CHOLMOD_INCLUDE_DIR AND CIT_CHOLMOD_LIBRARY AND CIT_SUITESPARSECONFIG_LIBRARY)
    target_include_directories(CGAL_CIT SYSTEM INTERFACE ${CIT_CHOLMOD_INCLUDE_DIR})
    target_link_libraries(CGAL_CIT INTERFACE ${CIT_CHOLMOD_LIBRARY}
                                             ${CIT_SUITESPARSECONFIG_LIBRARY})
    target_compile_definitions(CGAL_CIT INTERFACE CGAL_CIT_USE_CHOLMOD)
    message(STATUS "CIT: CHOLMOD found (${CIT_CHOLMOD_LIBRARY}), used by the optimizer")
  else()
    message(STATUS "CIT: CHOLMOD not found, the optimizer uses Eigen's simplicial LDLT")
  endif()
endif()

# Flags shared by every executable of this project.
add_library(cit_project_flags INTERFACE)
if(CIT_WARNINGS_AS_ERRORS)
  target_compile_options(cit_project_flags INTERFACE -Wall -Wextra -Wpedantic -Werror)
else()
  target_compile_options(cit_project_flags INTERFACE -Wall -Wextra)
endif()

# Support code of the tests, benchmarks, examples and cit_map (support/README.md): demo pairs,
# mesh generators and UV atlases. Not part of the package: neither documented nor installed.
add_library(cit_support INTERFACE)
target_include_directories(cit_support INTERFACE ${PROJECT_SOURCE_DIR}/support)
target_link_libraries(cit_support INTERFACE CGAL_CIT)

# Where the tests find the shared data set (../shared/data from the project root).
set(CIT_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Directory holding the shared vase/ and shrec/ data sets")

if(CIT_BUILD_TESTS)
  enable_testing()
endif()
if(CIT_BUILD_EXAMPLES)
  # the command-line tools cit_map and cit_batch, built with the examples (the CLI tests in
  # test/ use the same guard). First, so that cit_map.cpp, the longest translation unit, starts
  # first in a parallel build instead of finishing alone.
  add_subdirectory(tools)
  add_subdirectory(examples/Compatible_intrinsic_triangulations)
endif()
if(CIT_BUILD_TESTS)
  add_subdirectory(test/Compatible_intrinsic_triangulations)
endif()
if(CIT_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Compatible_intrinsic_triangulations)
endif()
# Installation: the headers, the target CGAL::Compatible_intrinsic_triangulations with a CMake
# package configuration (find_package(CGAL_Compatible_intrinsic_triangulations)), and the tools.
include(CMakePackageConfigHelpers)
set(CIT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Compatible_intrinsic_triangulations)
if(NOT CIT_WITH_TBB)
  set(CIT_WITH_TBB OFF)
endif()
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_CIT EXPORT CIT_targets)
install(EXPORT CIT_targets NAMESPACE CGAL:: DESTINATION ${CIT_CMAKE_DIR}
        FILE CGAL_Compatible_intrinsic_triangulationsTargets.cmake)
configure_package_config_file(
  cmake/CGAL_Compatible_intrinsic_triangulationsConfig.cmake.in
  ${PROJECT_BINARY_DIR}/CGAL_Compatible_intrinsic_triangulationsConfig.cmake
  INSTALL_DESTINATION ${CIT_CMAKE_DIR})
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/CGAL_Compatible_intrinsic_triangulationsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/CGAL_Compatible_intrinsic_triangulationsConfig.cmake
              ${PROJECT_BINARY_DIR}/CGAL_Compatible_intrinsic_triangulationsConfigVersion.cmake
        DESTINATION ${CIT_CMAKE_DIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/CGAL_Compatible_intrinsic_triangulations)

if(CIT_BUILD_DOC)
  find_package(Doxygen REQUIRED)
  configure_file(${PROJECT_SOURCE_DIR}/doc/Compatible_intrinsic_triangulations/Doxyfile.in
                 ${PROJECT_BINARY_DIR}/doc/Doxyfile @ONLY)
  add_custom_target(doc COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/doc/Doxyfile
                    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/doc)
endif()
