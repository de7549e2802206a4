# auv-sim command-line tool.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(auv-sim main.cpp maneuver_command.cpp mission_command.cpp compare_command.cpp report_command.cpp campaign_command.cpp upload_command.cpp rotate_key_command.cpp)
target_include_directories(auv-sim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(auv-sim PRIVATE auv_maneuver auv_mission auv_campaign auv_sim_io CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(auv-sim PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
