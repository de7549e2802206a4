# The survey range's day at sea (issue 11 part 2): a 24 h lockstep mission in this process,
# 150 km flown and 105 km from the mission's origin, on both cores. Its own executable, so
# that ctest runs it beside the others.
auv_add_unit_test(NAME soak_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_survey_soak.cpp
  LIBS auv_mission)
