// KeyStore in RAM (hal/key_store.hpp): for tests and the in-process bench. It can be told
// to fail, as a worn or full flash page would.
#pragma once

#include <array>
#include <cstdint>

#include "hal/key_store.hpp"

namespace auv::hal {

class RamKeyStore final : public KeyStore {
 public:
  KeyStoreStatus store(std::span<const std::uint8_t, kBusKeyBytes> key, std::uint8_t id) override {
    if (failing_) {
      return KeyStoreStatus::kIoError;
    }
    for (std::size_t i = 0; i < key.size(); ++i) {
      key_[i] = key[i];
    }
    id_ = id;
    ++writes_;
    return KeyStoreStatus::kOk;
  }
  void set_failing(bool failing) { failing_ = failing; }
  [[nodiscard]] std::uint32_t writes() const { return writes_; }
  [[nodiscard]] const std::array<std::uint8_t, kBusKeyBytes>& key() const { return key_; }
  [[nodiscard]] std::uint8_t id() const { return id_; }

 private:
  std::array<std::uint8_t, kBusKeyBytes> key_{};
  std::uint8_t id_ = 0;
  std::uint32_t writes_ = 0;
  bool failing_ = false;
};

}  // namespace auv::hal
