# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(bench_signpost bench_signpost.cpp)
target_link_libraries(bench_signpost PRIVATE CGAL::Compatible_intrinsic_triangulations cit_support
                                             cit_project_flags)
target_compile_definitions(bench_signpost PRIVATE CIT_SHARED_DATA_DIR="${CIT_SHARED_DATA_DIR}")

add_executable(bench_initialize bench_initialize.cpp)
target_link_libraries(bench_initialize PRIVATE CGAL::Compatible_intrinsic_triangulations cit_support
                                               cit_project_flags)
target_compile_definitions(bench_initialize PRIVATE CIT_SHARED_DATA_DIR="${CIT_SHARED_DATA_DIR}")

add_executable(bench_overlay bench_overlay.cpp)
target_link_libraries(bench_overlay PRIVATE CGAL::Compatible_intrinsic_triangulations cit_support
                                            cit_project_flags)
target_compile_definitions(bench_overlay PRIVATE CIT_SHARED_DATA_DIR="${CIT_SHARED_DATA_DIR}")

add_executable(bench_optimize bench_optimize.cpp)
target_link_libraries(bench_optimize PRIVATE CGAL::Compatible_intrinsic_triangulations cit_support
                                             cit_project_flags)
target_compile_definitions(bench_optimize PRIVATE CIT_SHARED_DATA_DIR="${CIT_SHARED_DATA_DIR}")

add_executable(bench_landmark_maps bench_landmark_maps.cpp)
target_link_libraries(bench_landmark_maps PRIVATE CGAL::Compatible_intrinsic_triangulations cit_support
                                                  cit_project_flags)
target_compile_definitions(bench_landmark_maps PRIVATE CIT_SHARED_DATA_DIR="${CIT_SHARED_DATA_DIR}")

add_executable(bench_genus bench_genus.cpp)
target_link_libraries(bench_genus PRIVATE CGAL::Compatible_intrinsic_triangulations cit_support
                                          cit_project_flags)
target_compile_definitions(bench_genus PRIVATE CIT_SHARED_DATA_DIR="${CIT_SHARED_DATA_DIR}")
