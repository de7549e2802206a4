# Benchmarks (Google Benchmark). Built with the tests, run by scripts/bench; never in CTest.
find_package(benchmark REQUIRED)
add_executable(bench_plant bench_plant.cpp)
target_link_libraries(bench_plant PRIVATE auv_plant auv_maneuver benchmark::benchmark_main)

# The autopilot step (issue 5): time per step, and the callgrind instruction count
# (callgrind_autopilot.sh); both fed the recorded paper mission.
set(AUV_BENCH_NAV_LOG ${PROJECT_SOURCE_DIR}/tests/embedded/data/paper_spiral_nav.bin)
add_executable(bench_autopilot bench_autopilot.cpp)
target_link_libraries(bench_autopilot PRIVATE auv_core benchmark::benchmark_main)
target_include_directories(bench_autopilot PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_autopilot PRIVATE AUV_NAV_LOG="${AUV_BENCH_NAV_LOG}")

add_executable(autopilot_instructions autopilot_instructions.cpp)
target_link_libraries(autopilot_instructions PRIVATE auv_core)
target_include_directories(autopilot_instructions PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(autopilot_instructions PRIVATE AUV_NAV_LOG="${AUV_BENCH_NAV_LOG}")

# The node tick (issue 5): a lockstep tick on the loopback bus.
if(TARGET auv_node AND TARGET auv_hal_loopback)
  add_executable(bench_node_tick bench_node_tick.cpp)
  target_link_libraries(bench_node_tick PRIVATE auv_node auv_hal_loopback benchmark::benchmark_main)
  target_include_directories(bench_node_tick PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(bench_node_tick PRIVATE AUV_NAV_LOG="${AUV_BENCH_NAV_LOG}")
endif()

# The survey range's node-side work (docs/protocol.md "Survey range"): callgrind_window.sh
# counts the instructions of the mission check, a window's move and its rounding.
if(TARGET auv_node)
  add_executable(window_instructions window_instructions.cpp)
  target_link_libraries(window_instructions PRIVATE auv_node)
  target_include_directories(window_instructions PRIVATE ${PROJECT_SOURCE_DIR})
endif()

# The receive side with seals (docs/protocol.md, "Cost"): callgrind_rx.sh counts the
# instructions per frame, per sealed group and per garbage frame.
if(TARGET auv_strangers)
  add_executable(rx_instructions rx_instructions.cpp)
  target_link_libraries(rx_instructions PRIVATE auv_protocol auv_strangers auv_hal_loopback)
  target_include_directories(rx_instructions PRIVATE ${PROJECT_SOURCE_DIR})
endif()

# firmware/crypto (issue 13 part 2): callgrind_crypto.sh counts the instructions per AES
# block, per CMAC of a frame and per key unwrap (docs/security.md, "Cost").
add_executable(crypto_instructions crypto_instructions.cpp)
target_link_libraries(crypto_instructions PRIVATE auv_crypto)
target_include_directories(crypto_instructions PRIVATE ${PROJECT_SOURCE_DIR})
