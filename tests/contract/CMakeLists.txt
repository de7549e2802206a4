# The contract hook (firmware/contract): handlers, counting, and a contract of the code.
file(GLOB contract_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME contract_tests SOURCES ${contract_test_sources} LIBS auv_protocol)
