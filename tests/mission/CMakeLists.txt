# Scenario loading and closed-loop missions (the paper's mission against the issue's bounds).
file(GLOB mission_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME mission_tests SOURCES ${mission_test_sources} LIBS auv_mission
  auv_strangers)
