# Monte Carlo campaigns over the uncertain bench: spec, draws, the runner (threads, shards,
# resume), runs.csv, statistics, report (docs/campaigns.md).
add_library(auv_campaign STATIC campaign_spec.cpp campaign_draw.cpp run_table.cpp
  campaign_summary.cpp campaign_report.cpp campaign_runner.cpp)
target_include_directories(auv_campaign PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
target_link_libraries(auv_campaign PUBLIC auv_mission auv_sim_io Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_options(auv_campaign PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
target_compile_definitions(auv_campaign PRIVATE AUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
