# Missions: scenarios (TOML), the mission loop over CAN (the node in this process over the
# loopback bus, or auv-fw over SocketCAN), the fixed-point core in the node's place
# (--core fixed), the paper's own conditions (--paper-conditions), metrics.
find_package(tomlplusplus REQUIRED)

# The node's fixed-point build for --core fixed (fixed_node_host.hpp): its own library, as
# AUV_CORE_FIXED comes with auv_node_fx and must stay away from the float sources.
add_library(auv_mission_fixed_node STATIC fixed_node_host.cpp)
target_include_directories(auv_mission_fixed_node PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_mission_fixed_node PRIVATE auv_node_fx PUBLIC auv_node_config auv_hal)
target_compile_options(auv_mission_fixed_node PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
find_package(nlohmann_json REQUIRED)
add_library(auv_mission STATIC scenario.cpp mission_runner.cpp metrics.cpp mission_output.cpp
  track_compare.cpp can_bridge.cpp in_process_firmware.cpp core_mission.cpp
  paper_conditions.cpp mission_upload.cpp credential_files.cpp
  truth_track.cpp simulated_world.cpp scenario_writer.cpp world_json.cpp)
target_include_directories(auv_mission PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_mission PUBLIC auv_plant auv_uncertainty auv_sim_io auv_core
  auv_core_fixed_autopilot auv_node auv_mission_fixed_node auv_hal_loopback auv_hal_linux
  nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(auv_mission PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
target_compile_definitions(auv_mission PUBLIC
  AUV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/host_sim/scenarios"
  AUV_PLOT_DIR="${PROJECT_SOURCE_DIR}/scripts/plots")
