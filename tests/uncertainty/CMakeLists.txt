# The uncertain bench against hand-computed cases: keyed random numbers, navigation errors,
# actuator faults, model error, the truth track.
file(GLOB uncertainty_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME uncertainty_tests SOURCES ${uncertainty_test_sources}
  LIBS auv_uncertainty auv_mission)
