# Unit tests of firmware/core/guidance: every test_*.cpp here joins one executable.
file(GLOB guidance_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME guidance_tests SOURCES ${guidance_test_sources} LIBS auv_core_guidance)
