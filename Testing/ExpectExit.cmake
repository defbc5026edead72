# cmake -DPROGRAM=... -DARGS="a;b" -DEXPECTED_EXIT=2 -DEXPECTED_OUTPUT=regex -P ExpectExit.cmake
# Runs PROGRAM with ARGS; fails unless it exits with EXPECTED_EXIT and its output (stdout and
# stderr) matches EXPECTED_OUTPUT.
execute_process(COMMAND "${PROGRAM}" ${ARGS}
  RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit ${exit_code}\n${out}${err}")
if (NOT "${exit_code}" STREQUAL "${EXPECTED_EXIT}")
  message(FATAL_ERROR "exit status ${exit_code}, expected ${EXPECTED_EXIT}")
endif ()
if (NOT "${out}${err}" MATCHES "${EXPECTED_OUTPUT}")
  message(FATAL_ERROR "the output does not match '${EXPECTED_OUTPUT}'")
endif ()
