# Tests of hal/: the loopback bus and manual clock, and the SocketCAN back end as far as a
# machine without CAN allows (frame conversion, error frames, kernel filters, open errors,
# the monotonic clock). The HIL test exercises SocketCAN on a real vcan0.
file(GLOB hal_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# hal/baremetal's memory flash page is plain C++: tested here on a host buffer.
auv_add_unit_test(NAME hal_tests
  SOURCES ${hal_test_sources} ${PROJECT_SOURCE_DIR}/hal/baremetal/memory_flash_page.cpp
  LIBS auv_hal_loopback auv_hal_linux auv_hal_flash)
# The HAL's interfaces keep one identity whatever build of the controller core a node runs
# (issue 12): no header or source under hal/ includes firmware/core.
add_test(NAME hal_includes_no_core_types
  COMMAND sh -c "! grep -rn --include=*.hpp --include=*.cpp '#include \"firmware/core' '${PROJECT_SOURCE_DIR}/hal'")
