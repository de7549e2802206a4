# firmware/node: the runtime between the bus and the autopilot (modes, commands, watchdog,
# tick sources). Talks to hal interfaces only: no Linux headers, so it cross-compiles.
file(GLOB node_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM node_sources ${CMAKE_CURRENT_SOURCE_DIR}/node_parameters.cpp)

# The node's configuration (node_parameters.hpp): the same plain floats and bytes for both
# builds of the node, compiled once.
add_library(auv_node_config STATIC node_parameters.cpp)
target_include_directories(auv_node_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_node_config PUBLIC auv_protocol PRIVATE auv_core)
auv_firmware_target(auv_node_config)

add_library(auv_node STATIC ${node_sources})
target_include_directories(auv_node PUBLIC ${PROJECT_SOURCE_DIR})
# auv_core_fixed: the integer square root of line lengths (q_math_kernels), in both builds.
target_link_libraries(auv_node PUBLIC auv_node_config auv_core auv_core_fixed auv_protocol auv_hal)
auv_firmware_target(auv_node)

# The node compiled a second time in the core's fixed-point build (AUV_CORE_FIXED, from
# auv_core_fx): node::fx::Node flies core::fx::Autopilot directly, and computes in the
# core's Q formats where it computes at all, so that an image without an FPU links no
# soft-float helper (docs/fixed-point.md "The node in the fixed build").
add_library(auv_node_fx STATIC ${node_sources})
target_include_directories(auv_node_fx PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_node_fx PUBLIC auv_node_config auv_core_fx auv_protocol auv_hal)
auv_firmware_target(auv_node_fx)
