# SPDX-License-Identifier: GPL-3.0-or-later
find_package(Catch2 2.13 REQUIRED)
include(Catch)

# The Catch2 main is compiled once and shared by every test executable.
add_library(cit_catch_main STATIC catch_main.cpp)
target_link_libraries(cit_catch_main PUBLIC Catch2::Catch2)

function(cit_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE cit_catch_main CGAL::Compatible_intrinsic_triangulations
                                        cit_support cit_project_flags)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    CIT_SHARED_DATA_DIR="${CIT_SHARED_DATA_DIR}"
    CIT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  string(REPLACE "test_" "" area ${name})
  catch_discover_tests(${name} TEST_PREFIX "${area}:" PROPERTIES TIMEOUT 900)
endfunction()

cit_add_test(test_signpost)
cit_add_test(test_tracing)
cit_add_test(test_vertex_images)
cit_add_test(test_kernels)
cit_add_test(test_traits)
# a traits class missing a member of the concept must be refused by the package's static_assert
add_test(NAME traits:missing_member_refused
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/traits_missing_member.cpp
                 -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/test_traits_missing_member.cmake)
cit_add_test(test_generators)
cit_add_test(test_compatible)
cit_add_test(test_demo_pairs)
cit_add_test(test_overlay)
cit_add_test(test_genus)
# map_distortion.h: the distortion that cit_map draws (tools/cit_map/render/)
target_include_directories(test_overlay PRIVATE ${PROJECT_SOURCE_DIR}/tools/cit_map/render)

# Command-line tests of cit_map (tools/cit_map): exit codes, messages and report.json. The tools
# are built with the examples (CIT_BUILD_EXAMPLES), so that option is the guard.
if(CIT_BUILD_EXAMPLES)
  foreach(case help demo demo_genus missing_mesh malformed_map bad_meshes cit_failed data_dir out_is_input landmarks
               landmarks_fallback bad_landmarks overlay texture render optimize resume energy_flips
               interrupt terminate hangup second_signal)
    add_test(NAME cit_map:${case}
             COMMAND ${CMAKE_COMMAND} -DCIT_MAP=$<TARGET_FILE:cit_map>
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cit_map_tests -DCASE=${case}
                     -DDATA_DIR=${CIT_SHARED_DATA_DIR}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/test_cit_map.cmake)
    set_tests_properties(cit_map:${case} PROPERTIES TIMEOUT 300 SKIP_REGULAR_EXPRESSION "SKIPPED")
  endforeach()
endif()
cit_add_test(test_orbifold)
cit_add_test(test_energy)
cit_add_test(test_optimization)
cit_add_test(test_texture_io)
cit_add_test(test_stress)
# the stress test also runs cit_map on some of its damaged image sets, when it is built
if(CIT_BUILD_EXAMPLES)
  target_compile_definitions(test_stress PRIVATE CIT_MAP_EXECUTABLE="$<TARGET_FILE:cit_map>")
endif()

# The installed package: `cmake --install` of this build tree into a prefix, then a small project
# (install_consumer/) configured with find_package against that prefix, built and run.
add_test(NAME install:consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/test_install.cmake)
set_tests_properties(install:consumer PROPERTIES TIMEOUT 600)
