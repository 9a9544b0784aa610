# SPDX-License-Identifier: GPL-3.0-or-later
#
# libFuzzer targets of the readers of untrusted input (vertex images, landmarks, OBJ with texture
# coordinates) and the seed corpus generator. A standalone project, so that the normal build is
# not affected at all; scripts/fuzz.sh configures it with clang++:
#   cmake -S test/Compatible_intrinsic_triangulations/fuzz -B /tmp/cit_fuzz/build \
#         -DCMAKE_CXX_COMPILER=clang++
# CIT_FUZZ_COVERAGE=ON builds the targets for a source-based coverage report instead of with the
# sanitizers (libFuzzer still drives them, to replay a corpus).
cmake_minimum_required(VERSION 3.16)
project(CIT_fuzzers LANGUAGES CXX)

option(CIT_FUZZ_COVERAGE "Instrument for llvm-cov instead of ASan and UBSan" OFF)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "The fuzz targets need clang++ (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

get_filename_component(CIT_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
# CGAL 5.5 is header-only; its number types need GMP and MPFR. Eigen is only used by the corpus
# generator (uv_atlas.h).
find_path(CIT_EIGEN3_INCLUDE_DIR Eigen/Core PATH_SUFFIXES eigen3 REQUIRED)
find_library(CIT_GMP_LIBRARY gmp REQUIRED)
find_library(CIT_MPFR_LIBRARY mpfr REQUIRED)

# Optimized enough to fuzz fast, with debug information for the reports and with the
# assertions of CGAL and of the standard library kept on: NDEBUG is not defined, so a CGAL
# precondition reached from a file is a finding, and _GLIBCXX_ASSERTIONS bounds-checks
# operator[] where ASan cannot see an overflow inside a vector's capacity.
add_library(cit_fuzz_flags INTERFACE)
target_include_directories(cit_fuzz_flags INTERFACE "${CIT_ROOT}/include" "${CIT_ROOT}/support")
target_include_directories(cit_fuzz_flags SYSTEM INTERFACE "${CIT_EIGEN3_INCLUDE_DIR}")
target_compile_options(cit_fuzz_flags INTERFACE -O1 -g -fno-omit-frame-pointer -Wall -Wextra
                                                -D_GLIBCXX_ASSERTIONS)
target_link_libraries(cit_fuzz_flags INTERFACE ${CIT_MPFR_LIBRARY} ${CIT_GMP_LIBRARY})

if(CIT_FUZZ_COVERAGE)
  set(CIT_FUZZ_INSTRUMENTATION -fsanitize=fuzzer -fprofile-instr-generate -fcoverage-mapping)
  set(CIT_TOOL_INSTRUMENTATION)
else()
  # -fno-sanitize-recover: undefined behaviour aborts, so libFuzzer saves the input
  set(CIT_FUZZ_INSTRUMENTATION
      -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
      "-fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/coverage_ignorelist.txt")
  set(CIT_TOOL_INSTRUMENTATION -fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

# vertex images, landmarks and OBJ are the package's readers; checkpoint is the optimizer's
# resume (Optimization_settings::resume_file), cit_map_options the command line of cit_map
foreach(reader vertex_images landmarks obj_texture_coordinates checkpoint cit_map_options)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  set_source_files_properties(fuzz_${reader}.cpp PROPERTIES OBJECT_DEPENDS
                              "${CMAKE_CURRENT_SOURCE_DIR}/coverage_ignorelist.txt")
  target_link_libraries(fuzz_${reader} PRIVATE cit_fuzz_flags)
  target_compile_options(fuzz_${reader} PRIVATE ${CIT_FUZZ_INSTRUMENTATION})
  target_link_options(fuzz_${reader} PRIVATE ${CIT_FUZZ_INSTRUMENTATION})
endforeach()

# the parser of cit_map (options.cpp, a translation unit without CGAL), compiled with the target
target_sources(fuzz_cit_map_options PRIVATE "${CIT_ROOT}/tools/cit_map/options.cpp")
target_include_directories(fuzz_cit_map_options PRIVATE "${CIT_ROOT}/tools/cit_map")

# The seed generators are ordinary programs (no libFuzzer main), with the same sanitizers.
foreach(generator make_corpus make_corpus_state)
  add_executable(${generator} ${generator}.cpp)
  target_link_libraries(${generator} PRIVATE cit_fuzz_flags)
  target_compile_options(${generator} PRIVATE ${CIT_TOOL_INSTRUMENTATION})
  target_link_options(${generator} PRIVATE ${CIT_TOOL_INSTRUMENTATION})
endforeach()
