# Unit tests of firmware/core: every test_*.cpp here joins one executable.
file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME core_tests SOURCES ${core_test_sources} LIBS auv_core_math)
