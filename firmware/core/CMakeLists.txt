# firmware/core: maths, RBF network, guidance, the three controllers, the autopilot step.
# Depends on nothing but the C++ freestanding-style headers (<cstdint>, <cmath>, <array>).
# Sources are collected by glob so that each law can live in its own file.
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(auv_core STATIC ${core_sources})
target_include_directories(auv_core PUBLIC ${PROJECT_SOURCE_DIR})
auv_firmware_target(auv_core)
