# AUV autopilot: firmware (controller core, CAN protocol, node runtime), hardware
# abstraction, host simulator and tests. See README.md and docs/.
cmake_minimum_required(VERSION 3.25)
project(auv_autopilot VERSION 0.1.0 LANGUAGES C CXX)

# C++20 everywhere (g++ 12 on host and for the cross targets); no compiler extensions.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# No fused multiply-add contraction: a run must give the same bits on x86-64, aarch64 and
# the Cortex-M4 (GCC contracts a*b+c by default where the target has FMA).
add_compile_options(-ffp-contract=off)

# The host parts (simulator, tests, benchmarks) need Eigen, CLI11 and the rest; a
# bare-metal cross build turns them off and builds only firmware/ and hal/.
option(AUV_BUILD_HOST "Build the host simulator, tests and benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(AuvFirmwareFlags)

# Testing is on in every build: the bare-metal build's image checks and QEMU replays are
# CTest tests too.
enable_testing()

add_subdirectory(firmware)
add_subdirectory(hal)

if(AUV_BUILD_HOST)
  add_subdirectory(host_sim)
  add_subdirectory(tests)
endif()
