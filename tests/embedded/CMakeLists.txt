# Embedded-readiness tests on the host (the Cortex-M4 ones are in baremetal/, built by the
# cortex-m4f preset):
#   no_allocation_after_startup  counting operator new / malloc around 10,000 steps
#   auv-nav-record               writes data/paper_spiral_nav.bin (the replay's input)
#   auv-nav-replay               the host half of the Cortex-M4 replay comparison
set(AUV_NAV_LOG ${CMAKE_CURRENT_SOURCE_DIR}/data/paper_spiral_nav.bin)

add_executable(no_allocation_test no_allocation_test.cpp counting_allocator.cpp)
target_link_libraries(no_allocation_test PRIVATE auv_core auv_protocol)
target_include_directories(no_allocation_test PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME no_allocation_after_startup COMMAND no_allocation_test ${AUV_NAV_LOG})

add_executable(auv-nav-record nav_record_tool.cpp)
target_link_libraries(auv-nav-record PRIVATE auv_mission auv_core)
target_include_directories(auv-nav-record PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(auv-nav-replay host_replay/nav_replay_host.cpp)
target_link_libraries(auv-nav-replay PRIVATE auv_core)
target_include_directories(auv-nav-replay PRIVATE ${PROJECT_SOURCE_DIR})

# The same for 10,000 node ticks on the loopback bus (firmware/node, hal/loopback).
option(AUV_EMBEDDED_NODE_TESTS "TEMPORARY until the node lands" OFF)
if(AUV_EMBEDDED_NODE_TESTS AND TARGET auv_node AND TARGET auv_hal_loopback)
  add_executable(node_no_allocation_test node_no_allocation_test.cpp counting_allocator.cpp)
  target_link_libraries(node_no_allocation_test PRIVATE auv_node auv_hal_loopback)
  target_include_directories(node_no_allocation_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME node_no_allocation_after_startup COMMAND node_no_allocation_test ${AUV_NAV_LOG})
endif()
