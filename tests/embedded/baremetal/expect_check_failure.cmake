# cmake -DEXPECT=<regex> -DCOMMAND=<command;args> -P expect_check_failure.cmake
# Passes when COMMAND fails (non-zero exit) AND its output matches EXPECT: the image check
# rejects a known-bad image for the stated reason, not for some other one.
if(NOT DEFINED EXPECT OR NOT DEFINED COMMAND)
  message(FATAL_ERROR "expect_check_failure.cmake: -DEXPECT=... and -DCOMMAND=... are required")
endif()
string(REPLACE "|" ";" command "${COMMAND}")
execute_process(COMMAND ${command} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
message("${out}${err}")
if(status EQUAL 0)
  message(FATAL_ERROR "expected the check to fail, it passed")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "the check failed, but not with '${EXPECT}'")
endif()
message(STATUS "rejected as expected: ${EXPECT}")
