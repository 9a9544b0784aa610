# SPDX-License-Identifier: GPL-3.0-or-later
# The examples: short programs, one idea each, shown in the manual with \cgalExample. Each reads
# its default input from data/ (CGAL::data_file_path(), through CGAL::Data and CGAL_DATA_DIR) and
# writes its outputs into the current directory.
function(cit_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Compatible_intrinsic_triangulations CGAL::Data
                                        cit_project_flags)
endfunction()

set(CIT_EXAMPLES build_cit optimize_map texture_transfer landmarks_to_map signpost_delaunay
                 cit_exact_kernel)
foreach(example ${CIT_EXAMPLES})
  cit_add_example(${example})
endforeach()

# One test per example: it runs on its default input (data/) in a directory of its own and must
# exit with EXIT_SUCCESS (every example checks its results).
if(CIT_BUILD_TESTS)
  foreach(example ${CIT_EXAMPLES})
    set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/example_runs/${example})
    file(MAKE_DIRECTORY ${work_dir})
    add_test(NAME example:${example} COMMAND ${example} WORKING_DIRECTORY ${work_dir})
    set_tests_properties(example:${example} PROPERTIES TIMEOUT 120)
  endforeach()
endif()

# The program that wrote data/ (see data/README.md); not built by default:
#   cmake --build build --target generate_example_data
# It uses the generators of support/cit_support/ and the checkerboard writer of tools/cit_map/render/
# (stb, Debian: libstb-dev).
find_path(CIT_STB_INCLUDE_DIR stb/stb_image_write.h)
if(CIT_STB_INCLUDE_DIR)
  add_executable(generate_example_data EXCLUDE_FROM_ALL
                 ${PROJECT_SOURCE_DIR}/scripts/generate_example_data.cpp)
  target_link_libraries(generate_example_data PRIVATE CGAL::Compatible_intrinsic_triangulations
                                                      cit_support cit_project_flags)
  target_include_directories(generate_example_data SYSTEM PRIVATE ${CIT_STB_INCLUDE_DIR})
  target_include_directories(generate_example_data
                             PRIVATE ${PROJECT_SOURCE_DIR}/tools/cit_map/render)
endif()
