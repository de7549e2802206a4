# Tests of the 6-DOF plant and the open-loop manoeuvres.
file(GLOB plant_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME plant_tests SOURCES ${plant_test_sources} LIBS auv_plant auv_maneuver)
