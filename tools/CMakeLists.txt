# SPDX-License-Identifier: GPL-3.0-or-later
# The command-line tools: cit_map (tools/cit_map) and cit_batch, cit_map over a list of pairs
# (tools/cit_batch). Both need nlohmann-json (Debian: nlohmann-json3-dev, installed by
# scripts/install_deps.sh): cit_map writes report.json with it, cit_batch reads the reports.
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(cit_map)

add_executable(cit_batch cit_batch/cit_batch.cpp)
target_link_libraries(cit_batch PRIVATE nlohmann_json::nlohmann_json cit_project_flags)
target_compile_features(cit_batch PRIVATE cxx_std_17)
install(TARGETS cit_batch)
install(PROGRAMS cit_batch/cit_batch.sbatch
        DESTINATION ${CMAKE_INSTALL_DATADIR}/CGAL_Compatible_intrinsic_triangulations)
if(CIT_BUILD_TESTS)
  foreach(case local resume slurm parallel interrupt bad_input)
    add_test(NAME cit_batch:${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cit_batch/test_cit_batch.sh ${case}
                     $<TARGET_FILE:cit_batch> $<TARGET_FILE:cit_map>
                     ${CMAKE_CURRENT_BINARY_DIR}/cit_batch_tests)
    set_tests_properties(cit_batch:${case} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  endforeach()
endif()
