# Embedded-readiness tests on the host (the Cortex-M4 ones are in baremetal/, built by the
# cortex-m4f preset):
#   no_allocation_after_startup  counting operator new / malloc around 10,000 steps
#   node_no_allocation_after_startup   ... and around 10,000 node ticks
#   auv_fw_runs_emulated         (cross builds) auv-fw itself under the emulator
#   auv-nav-record               writes data/paper_spiral_nav.bin (the replay's input)
#   auv-nav-replay               the host half of the Cortex-M4 replay comparison
set(AUV_NAV_LOG ${CMAKE_CURRENT_SOURCE_DIR}/data/paper_spiral_nav.bin)

add_executable(no_allocation_test no_allocation_test.cpp counting_allocator.cpp)
target_link_libraries(no_allocation_test PRIVATE auv_core auv_protocol auv_hal_loopback)
target_include_directories(no_allocation_test PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME no_allocation_after_startup COMMAND no_allocation_test ${AUV_NAV_LOG})

add_executable(auv-nav-record nav_record_tool.cpp)
target_link_libraries(auv-nav-record PRIVATE auv_mission auv_core)
target_include_directories(auv-nav-record PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(auv-nav-replay host_replay/nav_replay_host.cpp)
target_link_libraries(auv-nav-replay PRIVATE auv_core)
target_include_directories(auv-nav-replay PRIVATE ${PROJECT_SOURCE_DIR})

# The same for 10,000 node ticks on the loopback bus (firmware/node, hal/loopback).
if(TARGET auv_node AND TARGET auv_hal_loopback)
  add_executable(node_no_allocation_test node_no_allocation_test.cpp counting_allocator.cpp)
  target_link_libraries(node_no_allocation_test PRIVATE auv_node auv_hal_loopback)
  target_include_directories(node_no_allocation_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME node_no_allocation_after_startup COMMAND node_no_allocation_test ${AUV_NAV_LOG})
  # ... and the node's fixed-point build (the Cortex-M3 image's).
  add_executable(node_fx_no_allocation_test node_no_allocation_test.cpp counting_allocator.cpp)
  target_link_libraries(node_fx_no_allocation_test PRIVATE auv_node_fx auv_hal_loopback)
  target_include_directories(node_fx_no_allocation_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME node_fx_no_allocation_after_startup
    COMMAND node_fx_no_allocation_test ${AUV_NAV_LOG})
endif()

# In a cross build (aarch64), auv-fw run as a target command, so CTest puts the emulator
# in front of it (tests/cli drives it from a shell script, which the aarch64 preset leaves
# out): the loopback stand-in vehicle, lockstep, 100 ticks, exit 0.
if(CMAKE_CROSSCOMPILING AND TARGET auv-fw)
  add_test(NAME auv_fw_runs_emulated COMMAND auv-fw --bus loopback --tick sync --ticks 100)
endif()
