# SPDX-License-Identifier: GPL-3.0-or-later
# install:consumer: installs BUILD_DIR into WORK_DIR/prefix, checks the installed layout, then
# configures, builds and runs SOURCE_DIR (a find_package consumer) against it.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}\n${err}")
endif()
set(p "${WORK_DIR}/prefix")
file(GLOB_RECURSE config "${p}/*/CGAL_Compatible_intrinsic_triangulationsConfig.cmake")
foreach(f "${p}/include/CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h"
          "${p}/include/CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
if(NOT config)
  message(FATAL_ERROR "no CGAL_Compatible_intrinsic_triangulationsConfig.cmake under ${p}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/consumer" -G "${GENERATOR}"
                        -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${p}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/consumer"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND "${WORK_DIR}/consumer/consumer"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "vertices 13, valid 1")
  message(FATAL_ERROR "the consumer failed (${rc}): ${out}${err}")
endif()
message("install:consumer: ${out}")
