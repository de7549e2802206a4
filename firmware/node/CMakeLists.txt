# firmware/node: the runtime between the bus and the autopilot (modes, commands, watchdog,
# tick sources). Talks to hal interfaces only: no Linux headers, so it cross-compiles.
file(GLOB node_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(auv_node STATIC ${node_sources})
target_include_directories(auv_node PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_node PUBLIC auv_core auv_protocol auv_hal)
auv_firmware_target(auv_node)
