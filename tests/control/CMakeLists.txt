# Unit tests of firmware/core/control: every test_*.cpp here joins one executable.
file(GLOB control_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME control_tests SOURCES ${control_test_sources} LIBS auv_core_control)
