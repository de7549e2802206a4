// `auv-sim upload`: a scenario's path as a mission to the node, read back and compared.
#include "host_sim/cli/upload_command.hpp"

#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "firmware/protocol/crc32_ieee.hpp"
#include "firmware/protocol/transfer_auth.hpp"
#include "hal/linux/linux_clock.hpp"
#include "hal/linux/socketcan_bus.hpp"
#include "hal/loopback/manual_clock.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "host_sim/mission/credential_files.hpp"
#include "host_sim/mission/in_process_operator.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/mission_upload.hpp"
#include "host_sim/mission/open_can_interface.hpp"
#include "host_sim/mission/scenario.hpp"

namespace auv::sim::cli {
namespace {

namespace m = protocol::mission;

struct Options {
  std::string scenario;
  std::string bus;
  int mission_id = 1;
  int attempts = 3;
  double timeout_s = 2.0;
  double max_depth_m = 100.0;
  bool print_hex = false;
  bool print_read_back_hex = false;
  std::string key_path;
  std::string freshness_path;
};

std::string hex(const std::vector<std::uint8_t>& bytes) {
  std::string s;
  char b[3];
  for (const std::uint8_t v : bytes) {
    std::snprintf(b, sizeof b, "%02X", v);
    s += b;
  }
  return s;
}

int upload_over(hal::CanBus& bus, hal::Clock& clock, BusCredentials credentials, const Options& o,
                const m::WireMission& w, const std::vector<std::uint8_t>& bytes) {
  const auto timeout_us = static_cast<hal::Micros>(o.timeout_s * 1e6);
  const UploadResult up = upload_mission(bus, clock, credentials, w, o.attempts, timeout_us);
  if (!up.error.empty()) {
    std::cerr << "auv-sim upload: " << up.error << "\n";
    return 1;
  }
  nlohmann::ordered_json j;
  j["scenario"] = o.scenario;
  j["bus"] = o.bus;
  j["mission_id"] = w.id;
  j["segments"] = w.count;
  j["bytes"] = bytes.size();
  j["crc32"] = m::crc_of(w);
  j["attempts"] = up.attempts;
  j["result"] = std::string(m::to_string(up.ack.result));
  if (up.ack.index != m::kNoIndex) {
    j["segment_at_fault"] = up.ack.index;
  }
  j["node_mission_id"] = up.ack.id;
  j["node_segments"] = up.ack.count;
  j["node_crc32"] = up.ack.crc;
  if (up.ack.result != m::MissionResult::kOk) {
    std::cout << j.dump(2) << "\n";
    std::cerr << "auv-sim upload: the node refused the mission: " << m::to_string(up.ack.result)
              << (up.ack.index != m::kNoIndex ? " (segment " + std::to_string(up.ack.index) + ")"
                                              : std::string())
              << "; its stored mission is unchanged\n";
    return 3;
  }
  const ReadBackResult back = read_back_mission(bus, clock, credentials, o.attempts, timeout_us);
  if (!back.error.empty()) {
    std::cerr << "auv-sim upload: " << back.error << "\n";
    return 1;
  }
  const bool same = back.stored && back.upload == bytes;
  j["read_back_equal"] = same;
  std::cout << j.dump(2) << "\n";
  if (!same || up.ack.crc != m::crc_of(w)) {
    std::cerr << "auv-sim upload: the node's stored mission differs from the upload\n";
    return 1;
  }
  return 0;
}

int run(const Options& o) {
  const ScenarioResult loaded = load_scenario(o.scenario, AUV_SCENARIO_DIR);
  if (!loaded.ok) {
    std::cerr << "auv-sim upload: " << loaded.error << "\n";
    return 2;
  }
  const Scenario& s = loaded.scenario;
  const WireMissionResult w = wire_mission(s.path, s.surge_ref_mps, o.max_depth_m,
                                           static_cast<std::uint16_t>(o.mission_id));
  if (!w.error.empty()) {
    std::cerr << "auv-sim upload: " << o.scenario << ": " << w.error << "\n";
    return 2;
  }
  const std::vector<std::uint8_t> bytes = upload_bytes(w.mission);
  const bool printing = o.print_hex || o.print_read_back_hex;
  if (o.bus.empty() && !printing) {
    std::cerr << "auv-sim upload: --bus IFACE (or loopback) is required unless --print-hex\n";
    return 2;
  }
  if (o.bus == "loopback") {
    if (!o.key_path.empty() || !o.freshness_path.empty()) {
      std::cerr << "auv-sim upload: --key and --freshness go with --bus IFACE or --print-hex (in "
                   "this process a key is made for the run)\n";
      return 2;
    }
    // A node in this process: the node's check, without hardware.
    InProcessOperator local;
    return upload_over(local.firmware, local.clock, local.credentials(), o, w.mission, bytes);
  }
  // The requests are sealed under the bus key with the next values of this side's transfer
  // stream, so the files come first, on a bus as for the printed requests.
  const CredentialFiles credentials = open_credential_files(o.key_path, o.freshness_path);
  if (!credentials.error.empty()) {
    std::cerr << "auv-sim upload: " << credentials.error
              << (printing ? " (the printed requests are sealed)" : "") << "\n";
    return o.key_path.empty() || o.freshness_path.empty() ? 2 : 1;
  }
  if (printing) {
    // One line per request: the upload, then the read-back (each with a value of its own).
    const std::vector<std::uint8_t> read_back{m::kServiceReadBack};
    for (const std::vector<std::uint8_t>* request :
         {o.print_hex ? &bytes : nullptr, o.print_read_back_hex ? &read_back : nullptr}) {
      if (request == nullptr) {
        continue;
      }
      const std::optional<std::uint32_t> value = m::next_transfer_value(*credentials.freshness);
      if (!value) {
        std::cerr << "auv-sim upload: --freshness " << o.freshness_path
                  << ": the next transfer value could not be stored\n";
        return 1;
      }
      std::cout << hex(sealed_request(*credentials.key, credentials.key_id, *value, *request))
                << "\n";
    }
    return 0;
  }
  hal::SocketCanBus socketcan;
  if (const std::string opened = open_can_interface(socketcan, o.bus); !opened.empty()) {
    std::cerr << "auv-sim upload: " << opened << "\n";
    return 1;
  }
  hal::LinuxClock clock;
  return upload_over(socketcan, clock,
                     {*credentials.key, *credentials.freshness, credentials.key_id}, o, w.mission,
                     bytes);
}

}  // namespace

std::function<int()> add_upload_command(CLI::App& app) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "upload",
      "Upload a scenario's path to the node as a mission (ISO-TP on 0x600/0x608, "
      "docs/protocol.md 'Missions'), read it back and compare. The node takes missions in "
      "IDLE; it checks them first (docs/node.md 'Missions') and keeps its stored one when it "
      "refuses. Prints JSON (the node's answer, its CRC-32, whether the read-back equals the "
      "upload). Exit 0 stored and read back equal, 3 refused by the node (the reason on "
      "stderr), 2 bad input, 1 no answer or a read-back that differs.");
  cmd->add_option("scenario", options->scenario,
                  "Scenario name (host_sim/scenarios) or a path to a .toml file")
      ->required();
  cmd->add_option("--bus", options->bus,
                  "CAN interface with auv-fw on it (vcan0, can0), or 'loopback': a node in "
                  "this process (the node's check without hardware)");
  cmd->add_option("--mission-id", options->mission_id, "The mission's id, echoed by the node")
      ->check(CLI::Range(0, 65535))
      ->default_val(1);
  cmd->add_option("--attempts", options->attempts, "Transfers tried before giving up")
      ->check(CLI::Range(1, 100))
      ->default_val(3);
  cmd->add_option("--timeout-s", options->timeout_s, "Longest wait for each answer [s]")
      ->check(CLI::Range(0.01, 60.0))
      ->default_val(2.0);
  cmd->add_option("--max-depth-m", options->max_depth_m,
                  "Deepest depth the mission declares [m] (the node takes the shallower of "
                  "this and its 100 m)")
      ->check(CLI::Range(0.0, 655.35))
      ->default_val(100.0);
  cmd->add_flag("--print-hex", options->print_hex,
                "Print the upload request as hex on stdout and exit (no bus): the upload's "
                "bytes sealed for the transfer (needs --key and --freshness: it takes the "
                "next transfer value), for isotpsend and other ISO-TP tools");
  cmd->add_flag("--print-read-back-hex", options->print_read_back_hex,
                "Print a sealed read-back request as hex (after the upload's, with "
                "--print-hex), the same way");
  cmd->add_option("--key", options->key_path,
                  "With --bus IFACE or --print-hex: the bus key file (32 hexadecimal digits, "
                  "mode 0600), the one auv-fw has (docs/security.md)");
  cmd->add_option("--freshness", options->freshness_path,
                  "With --bus IFACE or --print-hex: this side's freshness file (created when "
                  "missing); each request takes the next value of its transfer stream");
  return [options]() { return run(*options); };
}

}  // namespace auv::sim::cli
