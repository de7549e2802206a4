# hal/linux: SocketCAN (CAN_RAW), CLOCK_MONOTONIC, the freshness file and the key file.
# Linux headers live here and in firmware/app/linux only, so firmware/node cross-compiles
# for a Cortex-M.
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Linux")
  return()
endif()
add_library(auv_hal_linux STATIC socketcan_bus.cpp socketcan_frames.cpp linux_clock.cpp
  file_replacer.cpp file_freshness_store.cpp key_file.cpp)
target_link_libraries(auv_hal_linux PUBLIC auv_hal)
auv_firmware_target(auv_hal_linux)
