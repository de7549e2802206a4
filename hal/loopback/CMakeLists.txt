# hal/loopback: the in-memory bus and the manual clock (tests, the in-process bench,
# auv-fw --bus loopback). Firmware rules: no heap, no exceptions, no RTTI.
add_library(auv_hal_loopback STATIC loopback_bus.cpp ram_freshness_store.cpp)
target_link_libraries(auv_hal_loopback PUBLIC auv_hal)
auv_firmware_target(auv_hal_loopback)
