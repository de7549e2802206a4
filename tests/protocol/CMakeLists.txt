# Tests of firmware/protocol: every test_*.cpp joins one CppUTest executable; plus the check
# that the checked-in docs/auv.dbc is what auv-dbc prints from the table.
file(GLOB protocol_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME protocol_tests SOURCES ${protocol_test_sources} LIBS auv_protocol)

if(TARGET auv-dbc)
  add_test(NAME protocol_dbc_matches_docs
    COMMAND ${CMAKE_COMMAND}
      -DTOOL=$<TARGET_FILE:auv-dbc>
      -DEXPECTED=${PROJECT_SOURCE_DIR}/docs/auv.dbc
      -DGENERATED=${CMAKE_CURRENT_BINARY_DIR}/auv.generated.dbc
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_dbc.cmake)
endif()
