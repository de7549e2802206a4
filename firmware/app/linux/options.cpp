// Command-line parsing for auv-fw.
#include "firmware/app/linux/options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace auv::app {
namespace {

bool equal(const char* a, const char* b) {
  return std::strcmp(a, b) == 0;
}

template <class... Args>
ParseResult fail(const char* format, Args... args) {
  ParseResult r;
  std::snprintf(r.message, sizeof r.message, format, args...);
  return r;
}

bool whole_number(const char* text, unsigned long max, unsigned long& out) {
  char* end = nullptr;
  errno = 0;
  const unsigned long v = std::strtoul(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || text[0] == '-' || v > max) {
    return false;
  }
  out = v;
  return true;
}

}  // namespace

bool is_loopback(const Options& o) {
  return equal(o.bus, "loopback");
}

void print_usage() {
  std::printf(
      "auv-fw: the AUV autopilot firmware node (CAN in, CAN out)\n"
      "\n"
      "usage: auv-fw [--bus loopback|vcan0|can0|IFACE] [--tick sync|realtime] [--core "
      "float|fixed]\n"
      "              [--controller ann|pid] [--gains paper|tuned] [--path paper-spiral|none|ID]\n"
      "              [--ticks N] [--duration-s S] [--priority P] [--quiet]\n"
      "              [--key FILE --freshness FILE]\n"
      "\n"
      "  --bus B          loopback (default): an in-memory bus with a stand-in vehicle at rest\n"
      "                   that commands RUN, for trying the loop without CAN; otherwise a\n"
      "                   SocketCAN interface (on a host: ip link add dev vcan0 type vcan &&\n"
      "                   ip link set up vcan0)\n"
      "  --tick T         sync (default): each SYNC frame from auv-sim runs one tick\n"
      "                   (lockstep); realtime: own 10 Hz clock (CLOCK_MONOTONIC, absolute\n"
      "                   deadlines; SCHED_FIFO and mlockall when permitted)\n"
      "  --core K         the build of the node and its core: float (the vehicle build,\n"
      "                   default) or fixed (the Q15.16 build, integer only: the Cortex-M3\n"
      "                   image's code, docs/fixed-point.md)\n"
      "  --controller C   boot parameter: ann (the paper's adaptive NN laws, default) or pid\n"
      "  --gains G        boot parameter: tuned (default) or paper\n"
      "  --path P         path selected at boot: paper-spiral (id 1, default), none, or an id\n"
      "                   (CMD_PATH and CMD_PARAM from auv-sim override all three)\n"
      "  --ticks N        stop after N ticks\n"
      "  --duration-s S   stop after S seconds of wall time\n"
      "  --priority P     SCHED_FIFO priority in real time, 1..99 (default 80)\n"
      "  --quiet          no start line (the statistics at the end are still printed)\n"
      "  --key FILE       the bus key (docs/security.md): 32 hexadecimal digits, mode 0600;\n"
      "                   needed on a CAN interface (on loopback a key is made for the run)\n"
      "  --freshness FILE where the streams' freshness values survive a restart (created\n"
      "                   when missing); needed on a CAN interface\n"
      "\n"
      "Stops on SIGINT/SIGTERM or a limit and prints tick, cycle-time, jitter and bus\n"
      "statistics. Exit 0; 1 when the bus cannot be opened or the node does not boot; 2 for\n"
      "bad arguments.\n");
}

ParseResult parse_options(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const char* arg = argv[i];
    if (equal(arg, "--help") || equal(arg, "-h")) {
      o.help = true;
      continue;
    }
    if (equal(arg, "--quiet")) {
      o.quiet = true;
      continue;
    }
    const bool takes_value = equal(arg, "--bus") || equal(arg, "--tick") || equal(arg, "--core") ||
                             equal(arg, "--controller") || equal(arg, "--gains") ||
                             equal(arg, "--path") || equal(arg, "--ticks") ||
                             equal(arg, "--duration-s") || equal(arg, "--priority") ||
                             equal(arg, "--key") || equal(arg, "--freshness");
    if (!takes_value) {
      return fail("unknown argument '%s' (try --help)", arg);
    }
    if (i + 1 >= argc) {
      return fail("%s needs a value (try --help)", arg);
    }
    const char* value = argv[++i];
    if (equal(arg, "--bus")) {
      if (value[0] == '\0' || std::strlen(value) >= 16) {
        return fail("--bus: '%s' is not an interface name", value);
      }
      o.bus = value;
    } else if (equal(arg, "--tick")) {
      if (equal(value, "sync")) {
        o.tick = TickMode::kSync;
      } else if (equal(value, "realtime")) {
        o.tick = TickMode::kRealtime;
      } else {
        return fail("--tick must be sync or realtime, not '%s'", value);
      }
    } else if (equal(arg, "--core")) {
      if (equal(value, "float")) {
        o.core = CoreBuild::kFloat;
      } else if (equal(value, "fixed")) {
        o.core = CoreBuild::kFixed;
      } else {
        return fail("--core must be float or fixed, not '%s'", value);
      }
    } else if (equal(arg, "--controller")) {
      if (equal(value, "ann")) {
        o.node.parameters.autopilot.controller = core::ControllerKind::kAdaptive;
      } else if (equal(value, "pid")) {
        o.node.parameters.autopilot.controller = core::ControllerKind::kBaseline;
      } else {
        return fail("--controller must be ann or pid, not '%s'", value);
      }
    } else if (equal(arg, "--gains")) {
      if (equal(value, "tuned")) {
        o.node.parameters.autopilot.gains = core::GainPreset::kTuned;
      } else if (equal(value, "paper")) {
        o.node.parameters.autopilot.gains = core::GainPreset::kPaper;
      } else {
        return fail("--gains must be paper or tuned, not '%s'", value);
      }
    } else if (equal(arg, "--path")) {
      unsigned long id = 0;
      if (equal(value, "paper-spiral")) {
        o.node.path_id = node::path_id::kPaperSpiral;
      } else if (equal(value, "none")) {
        o.node.path_id = node::path_id::kNone;
      } else if (whole_number(value, 255, id)) {
        o.node.path_id = static_cast<std::uint8_t>(id);
      } else {
        return fail("--path must be paper-spiral, none or an id 0..255, not '%s'", value);
      }
    } else if (equal(arg, "--ticks")) {
      unsigned long n = 0;
      if (!whole_number(value, 0xFFFFFFFFul, n) || n == 0) {
        return fail("--ticks must be a whole number > 0, not '%s'", value);
      }
      o.max_ticks = static_cast<std::uint32_t>(n);
    } else if (equal(arg, "--duration-s")) {
      char* end = nullptr;
      const double s = std::strtod(value, &end);
      if (end == value || *end != '\0' || !(s > 0.0) || !std::isfinite(s)) {
        return fail("--duration-s must be a number > 0, not '%s'", value);
      }
      o.duration_s = s;
    } else if (equal(arg, "--priority")) {
      unsigned long p = 0;
      if (!whole_number(value, 99, p) || p == 0) {
        return fail("--priority must be 1..99, not '%s'", value);
      }
      o.priority = static_cast<int>(p);
    } else if (equal(arg, "--key")) {
      o.key_path = value;
    } else if (equal(arg, "--freshness")) {
      o.freshness_path = value;
    }
  }
  if (!is_loopback(o) && (o.key_path == nullptr || o.freshness_path == nullptr)) {
    return fail("%s",
                "on a CAN interface the node needs --key FILE and --freshness FILE (try --help)");
  }
  ParseResult ok;
  ok.ok = true;
  return ok;
}

}  // namespace auv::app
