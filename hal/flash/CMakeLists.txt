# hal/flash: the freshness store and the rotated key, each in two pages of NOR flash (any FlashPage: an MCU's port, or
# hal/loopback's RAM page with NOR's rules). Firmware rules: no heap, no exceptions, no RTTI.
add_library(auv_hal_flash STATIC flash_freshness_store.cpp flash_key_store.cpp)
target_link_libraries(auv_hal_flash PUBLIC auv_hal auv_protocol)
auv_firmware_target(auv_hal_flash)
