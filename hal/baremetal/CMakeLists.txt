# hal/baremetal: the Cortex-M back ends of the hal interfaces (the cortex-m4f preset only):
# a CAN bus fed by the controller's receive interrupt, SysTick as the clock, and a flash page
# in the memory map for the freshness store. Register level stand-ins until a board support
# package exists (docs/embedded.md).
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic" OR NOT TARGET auv_hal)
  return()
endif()
add_library(auv_hal_baremetal STATIC irq_can_bus.cpp systick_clock.cpp memory_flash_page.cpp)
target_link_libraries(auv_hal_baremetal PUBLIC auv_hal)
auv_firmware_target(auv_hal_baremetal)
