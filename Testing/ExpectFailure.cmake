# ctest -P script: COMMAND (a ;-list) must exit with a non-zero code (not a
# crash) and print something matching EXPECT.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit: ${result}\n${out}${err}")
if (NOT result MATCHES "^[0-9]+$" OR result EQUAL 0)
  message(FATAL_ERROR "expected a clean failure, got '${result}'")
endif ()
if (NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "the message does not say '${EXPECT}'")
endif ()
