// The simulator's bus credentials on a CAN interface (docs/security.md, "Keys"): the key file
// and the freshness file, checked before the bus is opened, with a message that names the
// file and the problem (never the key).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "firmware/crypto/cmac.hpp"
#include "hal/linux/file_freshness_store.hpp"

namespace auv::sim {

struct CredentialFiles {
  std::string error;  ///< empty: key and freshness hold usable credentials
  std::optional<crypto::CmacKey> key;
  std::uint8_t key_id = 0;  ///< the key file's (0 when it names none)
  std::unique_ptr<hal::FileFreshnessStore> freshness;
};

/// Reads the key file and opens the freshness file (created on the first store when
/// missing; one that fails its checks, or cannot be read, is refused).
[[nodiscard]] CredentialFiles open_credential_files(const std::string& key_path,
                                                    const std::string& freshness_path);

}  // namespace auv::sim
