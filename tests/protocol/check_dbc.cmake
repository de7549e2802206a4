# cmake -DTOOL=<auv-dbc> -DEXPECTED=<docs/auv.dbc> -DGENERATED=<scratch file> -P check_dbc.cmake
# Fails when the DBC generated from the message table differs from the checked-in one.
foreach(var TOOL EXPECTED GENERATED)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_dbc.cmake: -D${var}=... is required")
  endif()
endforeach()

execute_process(COMMAND ${TOOL} OUTPUT_FILE ${GENERATED} RESULT_VARIABLE tool_status)
if(NOT tool_status EQUAL 0)
  message(FATAL_ERROR "${TOOL} failed (${tool_status})")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${GENERATED} ${EXPECTED}
  RESULT_VARIABLE differs)
if(NOT differs EQUAL 0)
  message(FATAL_ERROR
    "docs/auv.dbc is not what the message table generates (see ${GENERATED}).\n"
    "Regenerate it: auv-dbc > docs/auv.dbc")
endif()
message(STATUS "docs/auv.dbc matches the message table")
