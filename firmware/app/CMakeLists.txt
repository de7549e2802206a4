# firmware/app: entry points. Each part is built only for the system it runs on:
#   linux/      the Linux firmware executable (host, aarch64 vehicle computer)
#   baremetal/  the Cortex-M4F images (arm-none-eabi toolchain, CMAKE_SYSTEM_NAME Generic)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/linux/CMakeLists.txt)
  add_subdirectory(linux)
endif()
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/baremetal/CMakeLists.txt)
  add_subdirectory(baremetal)
endif()
