# Run EXE with PRE, then one empty argument "", then POST (CMake lists drop empty elements, so
# hotbed_cli_test cannot pass ""); require exit code EXPECT and that the output matches REGEX.
execute_process(COMMAND ${EXE} ${PRE} "" ${POST} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT "${rc}" STREQUAL "${EXPECT}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT}")
endif()
if(NOT "${out}${err}" MATCHES "${REGEX}")
  message(FATAL_ERROR "output does not match '${REGEX}'")
endif()
