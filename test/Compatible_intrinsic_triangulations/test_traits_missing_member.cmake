# SPDX-License-Identifier: GPL-3.0-or-later
# Compiles compile_fail/traits_missing_member.cpp, which must fail, and checks that the first
# error is the package's static_assert naming the missing member rather than a template wall.
# Variables: CXX, SOURCE, INCLUDE_DIR.
execute_process(
  COMMAND ${CXX} -std=c++17 -fsyntax-only -I${INCLUDE_DIR} -isystem /usr/include/eigen3 ${SOURCE}
  RESULT_VARIABLE result
  ERROR_VARIABLE errors
  OUTPUT_VARIABLE output)
if(result EQUAL 0)
  message(FATAL_ERROR "a traits class without Collinear_3 compiled")
endif()
set(expected "CompatibleIntrinsicTriangulationTraits_3: missing type Collinear_3 or collinear_3_object()")
string(FIND "${errors}" "${expected}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the compiler refused the traits class without the message \"${expected}\":\n${errors}")
endif()
# the first error the compiler reports must be that message
string(REGEX MATCH "error: [^\n]*" first_error "${errors}")
string(FIND "${first_error}" "${expected}" in_first)
if(in_first EQUAL -1)
  message(FATAL_ERROR "the first compiler error is not the message \"${expected}\" but:\n${first_error}")
endif()
message(STATUS "refused with: ${expected}")
