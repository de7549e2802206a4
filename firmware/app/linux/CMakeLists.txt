# auv-fw: the firmware node as a Linux process (SocketCAN or loopback, sync or realtime).
# Firmware compile rules; argument parsing and reports use only the C library.
# fly_node.cpp twice: with the float core here, with the fixed-point build (AUV_CORE_FIXED,
# from auv_node_fx) in its own object library for --core fixed.
add_library(auv_fw_fly_fixed OBJECT fly_node.cpp)
target_include_directories(auv_fw_fly_fixed PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_fw_fly_fixed PRIVATE auv_node_fx auv_hal_linux auv_hal_loopback)
auv_firmware_target(auv_fw_fly_fixed)
add_executable(auv-fw main.cpp fly_node.cpp options.cpp realtime_setup.cpp loopback_stimulus.cpp
  $<TARGET_OBJECTS:auv_fw_fly_fixed>)
target_include_directories(auv-fw PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(auv-fw PRIVATE auv_node $<LINK_ONLY:auv_node_fx> auv_hal_linux auv_hal_loopback)
auv_firmware_target(auv-fw)
