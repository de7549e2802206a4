# firmware/protocol: the CAN message set (table, fixed-point codec, E2E counter and CRC,
# receive checks, the seals' tags and freshness). Shared by the firmware node and the host
# simulator; depends on the C++ standard library, the contract hook, firmware/crypto and the
# HAL's freshness store interface (no firmware/core).
add_library(auv_protocol STATIC
  crc32.cpp
  crc32_ieee.cpp
  crc8.cpp
  freshness.cpp
  e2e.cpp
  isotp_receiver.cpp
  isotp_sender.cpp
  mission_wire.cpp
  integer_scaling.cpp
  transfer_auth.cpp
  key_ring.cpp
  key_change_wire.cpp
  rx_checker.cpp
  seal.cpp
  tx_sequencer.cpp
  signal_codec.cpp
  table_checks.cpp
  static_checks.cpp)
target_include_directories(auv_protocol PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(auv_protocol PUBLIC cxx_std_20)
target_link_libraries(auv_protocol PUBLIC auv_contract auv_crypto auv_hal)
auv_firmware_target(auv_protocol)
