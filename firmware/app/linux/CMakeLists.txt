# auv-fw: the firmware node as a Linux process (SocketCAN or loopback, sync or realtime).
# Firmware compile rules; argument parsing and reports use only the C library.
add_executable(auv-fw main.cpp options.cpp realtime_setup.cpp loopback_stimulus.cpp)
target_include_directories(auv-fw PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(auv-fw PRIVATE auv_node auv_node_fixed_core auv_hal_linux auv_hal_loopback)
auv_firmware_target(auv-fw)
