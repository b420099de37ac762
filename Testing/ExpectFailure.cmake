# ctest -P script: COMMAND (a ;-list) must exit with a non-zero code (not a
# crash) and print something matching EXPECT. With ABSENT, that path must not
# exist afterwards (nothing half-written).
if (ABSENT)
  file(REMOVE_RECURSE "${ABSENT}")
endif ()
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit: ${result}\n${out}${err}")
if (NOT result MATCHES "^[0-9]+$" OR result EQUAL 0)
  message(FATAL_ERROR "expected a clean failure, got '${result}'")
endif ()
if (NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "the message does not say '${EXPECT}'")
endif ()
if (ABSENT AND EXISTS "${ABSENT}")
  file(GLOB_RECURSE left "${ABSENT}/*" "${ABSENT}/.*")
  message(FATAL_ERROR "'${ABSENT}' was written after all: ${left}")
endif ()
