# Tests of firmware/node: modes and commands, the navigation watchdog and failsafe, receive
# errors, cycle-time statistics and the tick sources, parameters and paths. The node runs
# on a loopback bus with a manual clock; the test plays the simulator on the other end.
file(GLOB node_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auv_add_unit_test(NAME node_tests SOURCES ${node_test_sources} LIBS auv_node auv_hal_loopback)

# The same tests on the node's fixed-point build (auv_node_fx: AUV_CORE_FIXED): those whose
# sources are written for either build (tests/support/real_value.hpp).
set(node_fx_test_sources test_mission_check.cpp test_mission_window.cpp test_mission_monitor.cpp
  test_supervision.cpp test_node_modes.cpp test_watchdog.cpp test_parameters_and_paths.cpp
  test_rx_errors.cpp test_mission_link.cpp test_nav_frames.cpp test_tick_sources.cpp)
list(TRANSFORM node_fx_test_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
auv_add_unit_test(NAME node_fx_tests SOURCES ${node_fx_test_sources} LIBS auv_node_fx
  auv_hal_loopback)
