# Campaign pieces without flying: spec parsing, draws, statistics, runs.csv round trip.
file(GLOB campaign_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME campaign_tests SOURCES ${campaign_test_sources} LIBS auv_campaign)
