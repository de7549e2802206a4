// The key file and the freshness file of the simulator.
#include "host_sim/mission/credential_files.hpp"

#include "hal/linux/key_file.hpp"

namespace auv::sim {

CredentialFiles open_credential_files(const std::string& key_path,
                                      const std::string& freshness_path) {
  CredentialFiles c;
  if (key_path.empty() || freshness_path.empty()) {
    c.error = "over a CAN interface the simulator needs --key FILE and --freshness FILE";
    return c;
  }
  const hal::KeyFileResult loaded = hal::load_key_file(key_path.c_str());
  if (loaded.status != hal::KeyFileStatus::kOk) {
    c.error = "--key " + key_path + ": " + hal::describe(loaded.status);
    return c;
  }
  auto freshness = std::make_unique<hal::FileFreshnessStore>(freshness_path.c_str());
  std::uint64_t probe = 0;
  const hal::FreshnessStatus stored = freshness->load(0, probe);
  if (!freshness->usable() ||
      (stored != hal::FreshnessStatus::kOk && stored != hal::FreshnessStatus::kMissing)) {
    c.error = "--freshness " + freshness_path + ": the freshness file cannot be used (" +
              (stored == hal::FreshnessStatus::kCorrupt ? "it fails its checks" : "I/O error") +
              "); the simulator would not know which values it has sent";
    return c;
  }
  c.key.emplace(loaded.key);
  c.key_id = loaded.id;
  c.freshness = std::move(freshness);
  return c;
}

}  // namespace auv::sim
