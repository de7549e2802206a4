// `auv-sim rotate-key`: the node's next bus key, wrapped under the current one (RFC 3394),
// sent over the authenticated mission transfer (docs/security.md, "Keys").
#include "host_sim/cli/rotate_key_command.hpp"

#include <sys/stat.h>

#include <cstring>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "hal/linux/key_file.hpp"
#include "hal/linux/linux_clock.hpp"
#include "hal/linux/socketcan_bus.hpp"
#include "hal/loopback/manual_clock.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "host_sim/mission/credential_files.hpp"
#include "host_sim/mission/in_process_operator.hpp"
#include "host_sim/mission/mission_upload.hpp"
#include "host_sim/mission/open_can_interface.hpp"

namespace auv::sim::cli {
namespace {

namespace m = protocol::mission;

struct Options {
  std::string bus;
  std::string key_path;
  std::string freshness_path;
  std::string new_key_path;
  int attempts = 3;
  double timeout_s = 2.0;
};

/// The new key: NEWFILE's when it exists (a rotation tried again), else a random one that
/// is written there first (so that a key the node may take is never only in memory).
struct NewKey {
  std::string error;  ///< empty: bytes and id hold the new key
  crypto::Aes128Key bytes{};
  std::uint8_t id = 0;
  bool created = false;
};

NewKey new_key(const std::string& path, std::uint8_t id) {
  NewKey k;
  k.id = id;
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0) {
    const hal::KeyFileResult loaded = hal::load_key_file(path.c_str());
    if (loaded.status != hal::KeyFileStatus::kOk) {
      k.error = "--new-key " + path + ": " + hal::describe(loaded.status);
    } else if (loaded.id != id) {
      k.error = "--new-key " + path + " holds key id " + std::to_string(loaded.id) +
                ", but the rotation from the current key takes id " + std::to_string(id);
    } else {
      k.bytes = loaded.key;
    }
    return k;
  }
  std::random_device random;  // the kernel's entropy on Linux (getrandom)
  for (std::uint8_t& b : k.bytes) {
    b = static_cast<std::uint8_t>(random());
  }
  if (!hal::save_key_file(path.c_str(), k.bytes, id)) {
    k.error = "--new-key " + path + ": the new key file could not be written";
    return k;
  }
  k.created = true;
  return k;
}

/// The rotation over `bus`: the node's answer, or, when none came, whether the node answers
/// under the new key (it took it and the answer was lost). The exit code.
int rotate_over(hal::CanBus& bus, hal::Clock& clock, const BusCredentials& current,
                const crypto::Aes128Key& next_bytes, std::uint8_t next_id, const Options& o,
                bool created) {
  const auto timeout_us = static_cast<hal::Micros>(o.timeout_s * 1e6);
  const KeyChangeResult changed =
      change_key(bus, clock, current, next_bytes, o.attempts, timeout_us);
  nlohmann::ordered_json j;
  j["bus"] = o.bus;
  j["key_id_before"] = current.key_id;
  j["key_id_new"] = next_id;
  j["new_key_file_created"] = created;
  const crypto::CmacKey next_key(next_bytes);
  const BusCredentials next{next_key, current.freshness, next_id};
  if (changed.error.empty()) {
    j["result"] = std::string(m::to_string(changed.answer.result));
    j["node_key_id"] = changed.answer.key_id;
    if (changed.answer.result != m::KeyChangeResult::kOk) {
      std::cout << j.dump(2) << "\n";
      std::cerr << "auv-sim rotate-key: the node refused the new key: "
                << m::to_string(changed.answer.result) << "; it keeps key id "
                << unsigned(changed.answer.key_id) << "\n";
      return 3;
    }
  } else {
    j["answer_lost"] = true;
  }
  // Confirmed under the new key either way: a read-back answered with its tag.
  const ReadBackResult back = read_back_mission(bus, clock, next, o.attempts, timeout_us);
  j["answers_under_new_key"] = back.error.empty();
  std::cout << j.dump(2) << "\n";
  if (!back.error.empty()) {
    std::cerr << "auv-sim rotate-key: "
              << (changed.error.empty() ? "the node took the new key but does not answer under it"
                                        : changed.error)
              << "\n";
    return 1;
  }
  if (!o.new_key_path.empty()) {
    std::cerr << "auv-sim rotate-key: the node holds key id " << unsigned(next_id)
              << " now; use --key " << o.new_key_path << " from here on\n";
  }
  return 0;
}

int run(const Options& o) {
  if (o.bus == "loopback") {
    if (!o.key_path.empty() || !o.freshness_path.empty() || !o.new_key_path.empty()) {
      std::cerr << "auv-sim rotate-key: --key, --freshness and --new-key go with --bus IFACE "
                   "(in this process both keys are made for the run)\n";
      return 2;
    }
    InProcessOperator local;
    return rotate_over(local.firmware, local.clock, local.credentials(), random_bus_key(), 1, o,
                       false);
  }
  if (o.key_path.empty() || o.freshness_path.empty() || o.new_key_path.empty()) {
    std::cerr << "auv-sim rotate-key: on a CAN interface --key, --freshness and --new-key are "
                 "required (try --help)\n";
    return 2;
  }
  const CredentialFiles credentials = open_credential_files(o.key_path, o.freshness_path);
  if (!credentials.error.empty()) {
    std::cerr << "auv-sim rotate-key: " << credentials.error << "\n";
    return 1;
  }
  // The bus first: nothing is written for a rotation that cannot start.
  hal::SocketCanBus socketcan;
  if (const std::string opened = open_can_interface(socketcan, o.bus); !opened.empty()) {
    std::cerr << "auv-sim rotate-key: " << opened << "\n";
    return 1;
  }
  const auto next_id = static_cast<std::uint8_t>(credentials.key_id + 1u);
  const NewKey next = new_key(o.new_key_path, next_id);
  if (!next.error.empty()) {
    std::cerr << "auv-sim rotate-key: " << next.error << "\n";
    return 2;
  }
  hal::LinuxClock clock;
  return rotate_over(socketcan, clock,
                     {*credentials.key, *credentials.freshness, credentials.key_id}, next.bytes,
                     next_id, o, next.created);
}

}  // namespace

std::function<int()> add_rotate_key_command(CLI::App& app) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "rotate-key",
      "Give the node its next bus key (docs/security.md 'Keys'): the new key, wrapped under "
      "the current one (AES key wrap, RFC 3394), goes over the authenticated mission transfer "
      "(service 0x03); the node, in IDLE, stores it, answers under the old key and then uses "
      "the new one for everything. The new key file is created (random, mode 0600, id = the "
      "current id + 1) when missing, and used as it is when it exists (a rotation tried "
      "again). Confirms with a read-back under the new key, which also tells a node that "
      "took the key from one that did not when the answer was lost. Prints JSON. Exit 0 "
      "rotated, 3 refused by the node (the reason on stderr), 2 bad input, 1 no answer.");
  cmd->add_option("--bus", options->bus,
                  "CAN interface with auv-fw on it (vcan0, can0), or 'loopback': a node in "
                  "this process")
      ->required();
  cmd->add_option("--key", options->key_path,
                  "The current bus key file (32 hexadecimal digits and its id, mode 0600)");
  cmd->add_option("--freshness", options->freshness_path,
                  "This side's freshness file (each request takes the next transfer value)");
  cmd->add_option("--new-key", options->new_key_path,
                  "The new key file: written when missing, read when present");
  cmd->add_option("--attempts", options->attempts, "Transfers tried before giving up")
      ->check(CLI::Range(1, 100))
      ->default_val(3);
  cmd->add_option("--timeout-s", options->timeout_s, "Longest wait for each answer [s]")
      ->check(CLI::Range(0.01, 60.0))
      ->default_val(2.0);
  return [options]() { return run(*options); };
}

}  // namespace auv::sim::cli
