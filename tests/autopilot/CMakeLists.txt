# Tests of the autopilot step (firmware/core/autopilot).
file(GLOB autopilot_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME autopilot_tests SOURCES ${autopilot_test_sources} LIBS auv_core)
