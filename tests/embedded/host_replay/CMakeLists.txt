# The host halves of the Cortex-M4 replay comparisons as a project of its own: the
# cortex-m4f build (cross compiler throughout) builds it with the host compiler through
# ExternalProject, from the same firmware sources, so that its CTest can compare the
# target's outputs with the host's without a second build tree by hand:
#   auv-nav-replay    the core alone (m4_replay_matches_host)
#   auv-node-replay   the node in lockstep on a loopback bus (m4_node_replay_matches_host)
#   auv-node-replay-fx   ... the node and the core in their fixed-point build
#                        (m3_node_replay_matches_host)
cmake_minimum_required(VERSION 3.25)
project(auv_host_replay LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(AUV_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../..)
list(APPEND CMAKE_MODULE_PATH ${AUV_ROOT}/cmake)
include(AuvFirmwareFlags)
add_compile_options(-ffp-contract=off)  # as the main project (top-level CMakeLists.txt)
set(PROJECT_SOURCE_DIR ${AUV_ROOT})  # firmware/core's include root
add_subdirectory(${AUV_ROOT}/firmware/contract ${CMAKE_BINARY_DIR}/contract)  # the core's AUV_EXPECTS
add_subdirectory(${AUV_ROOT}/firmware/core ${CMAKE_BINARY_DIR}/core)
add_subdirectory(${AUV_ROOT}/firmware/crypto ${CMAKE_BINARY_DIR}/crypto)
add_subdirectory(${AUV_ROOT}/firmware/protocol ${CMAKE_BINARY_DIR}/protocol)
add_subdirectory(${AUV_ROOT}/hal ${CMAKE_BINARY_DIR}/hal)
add_subdirectory(${AUV_ROOT}/firmware/node ${CMAKE_BINARY_DIR}/node)

add_executable(auv-nav-replay nav_replay_host.cpp)
target_link_libraries(auv-nav-replay PRIVATE auv_core)

add_executable(auv-node-replay node_replay_host.cpp)
target_link_libraries(auv-node-replay PRIVATE auv_node auv_hal_loopback)

add_executable(auv-node-replay-fx node_replay_host.cpp)
target_link_libraries(auv-node-replay-fx PRIVATE auv_node_fx auv_hal_loopback)
