// auv-fw's command line. Parsed without allocation: the values point into argv.
#pragma once

#include <cstdint>

#include "firmware/node/node_parameters.hpp"

namespace auv::app {

enum class TickMode : std::uint8_t { kSync, kRealtime };

/// Which build of the node and its core flies (node.hpp; fly_node.hpp).
enum class CoreBuild : std::uint8_t { kFloat, kFixed };

struct Options {
  const char* bus = "loopback";  ///< "loopback" or a SocketCAN interface (vcan0, can0, ...)
  TickMode tick = TickMode::kSync;
  CoreBuild core = CoreBuild::kFloat;
  node::NodeConfig node{node::NodeParameters{}, node::path_id::kPaperSpiral};
  std::uint32_t max_ticks = 0;  ///< stop after this many ticks (0: no limit)
  double duration_s = 0.0;      ///< stop after this wall time (0: no limit)
  int priority = 80;            ///< SCHED_FIFO priority in real time
  bool quiet = false;
  bool help = false;
  const char* key_path = nullptr;        ///< --key: the bus key file
  const char* freshness_path = nullptr;  ///< --freshness: the freshness store's file
};

struct ParseResult {
  bool ok = false;
  char message[160] = {};  ///< what is wrong, when !ok
};

/// Fills options from argv; defaults for what is not given.
ParseResult parse_options(int argc, char** argv, Options& options);

/// The --help text.
void print_usage();

/// --bus loopback: the in-memory bus with the stand-in vehicle.
[[nodiscard]] bool is_loopback(const Options& o);

}  // namespace auv::app
