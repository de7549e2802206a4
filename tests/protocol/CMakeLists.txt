# Tests of firmware/protocol: every test_*.cpp joins one CppUTest executable; plus the check
# that the checked-in docs/auv.dbc is what auv-dbc prints from the table.
file(GLOB protocol_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME protocol_tests SOURCES ${protocol_test_sources} LIBS auv_protocol auv_hal_loopback)

if(TARGET auv-dbc)
  add_test(NAME protocol_dbc_matches_docs
    COMMAND ${CMAKE_COMMAND}
      -DTOOL=$<TARGET_FILE:auv-dbc>
      -DEXPECTED=${PROJECT_SOURCE_DIR}/docs/auv.dbc
      -DGENERATED=${CMAKE_CURRENT_BINARY_DIR}/auv.generated.dbc
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_dbc.cmake)
endif()

# The codec's frames read through the DBC by an independent decoder (canmatrix) and an
# independent CRC (host_sim/tools/candump-decode). Skipped where canmatrix is not installed.
add_executable(protocol_dbc_samples dbc_samples.cpp)
target_link_libraries(protocol_dbc_samples PRIVATE auv_protocol)
target_include_directories(protocol_dbc_samples PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME protocol_dbc_decodes_frames
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/decode_with_dbc_test.sh
    $<TARGET_FILE:protocol_dbc_samples>
    ${PROJECT_SOURCE_DIR}/host_sim/tools/candump-decode
    ${PROJECT_SOURCE_DIR}/docs/auv.dbc
    ${CMAKE_CURRENT_SOURCE_DIR}/dbc_samples.expected)
set_tests_properties(protocol_dbc_decodes_frames PROPERTIES SKIP_RETURN_CODE 77)
