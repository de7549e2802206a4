// can-attack: a stranger with a recording, for the HIL test of the authenticated bus
// (docs/security.md, issue 13 part 2).
//
//   can-attack --bus vcan0 --replay earlier/candump.log --error-frames 2 --priority 50
//
// For every SYNC another sender puts on the bus: the next recorded group of each stream
// of an earlier flight (commands, navigation, the node's outputs), forged groups built from
// docs/protocol.md without the key (CMD_MODE ABORT, a wild CMD_PARAM and a CMD_FRESHNESS
// sync toward the node; a wild ACT_COMMAND and NODE_STATUS in ABORT toward the simulator,
// each with the counter and freshness bits the next genuine group will carry and a random
// tag), and controller error frames (CAN_ERR_FLAG), all at once. See replay_attack.hpp.
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "firmware/protocol/table.hpp"
#include "hal/linux/linux_clock.hpp"
#include "hal/linux/socketcan_bus.hpp"
#include "host_sim/tools/replay_attack.hpp"
#include "host_sim/tools/stranger_tool.hpp"

namespace {

constexpr const char* kUsage =
    "usage: can-attack --bus IFACE --replay CANDUMP_LOG [--replayed N] [--forged N]\n"
    "                  [--error-frames N] [--seed N] [--priority P] [--quiet]\n"
    "\n"
    "For every SYNC (id 0x080) another sender puts on IFACE, until SIGINT/SIGTERM, sends at\n"
    "once:\n"
    "  --replay LOG      a candump -L log of an earlier flight: its sealed groups, played\n"
    "                    back in order, round robin, the next N of each stream per SYNC\n"
    "  --replayed N      recorded groups per stream and SYNC (default 1; 0: none)\n"
    "  --forged N        forged command groups and forged node-output groups per SYNC\n"
    "                    (default 1), built for the next value of their stream (learnt\n"
    "                    from the genuine seals on the bus) with a random tag\n"
    "  --error-frames N  controller error frames (CAN_ERR_FLAG: warnings, protocol, no-ACK,\n"
    "                    bus errors, lost arbitration; never bus-off) per SYNC (default 0)\n"
    "  --seed N          the forgeries are the same for the same seed (default 1)\n"
    "  --priority P      run as SCHED_FIFO priority P (needs root or CAP_SYS_NICE)\n"
    "  --quiet           no summary line\n"
    "Exit 0; 1 when the log or the interface cannot be used; 2 for bad arguments.\n";

/// A raw socket that sends error frames (SocketCanBus sends data frames only).
class ErrorFrameSender {
 public:
  bool open(const char* iface) {
    const unsigned index = if_nametoindex(iface);
    fd_ = index == 0 ? -1 : ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
    if (fd_ < 0) {
      return false;
    }
    sockaddr_can address{};
    address.can_family = AF_CAN;
    address.can_ifindex = static_cast<int>(index);
    return bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
  }
  ~ErrorFrameSender() {
    if (fd_ >= 0) {
      (void)::close(fd_);
    }
  }
  /// The n-th of a cycle of error classes; false when the kernel refused it.
  bool send(std::uint64_t n) {
    can_frame f{};
    f.len = CAN_ERR_DLC;
    switch (n % 5) {
      case 0:
        f.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
        f.data[1] = CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING;
        break;
      case 1:
        f.can_id = CAN_ERR_FLAG | CAN_ERR_PROT;
        f.data[2] = CAN_ERR_PROT_BIT | CAN_ERR_PROT_FORM;
        f.data[3] = CAN_ERR_PROT_LOC_CRC_SEQ;
        break;
      case 2:
        f.can_id = CAN_ERR_FLAG | CAN_ERR_ACK;
        break;
      case 3:
        f.can_id = CAN_ERR_FLAG | CAN_ERR_BUSERROR;
        break;
      default:
        f.can_id = CAN_ERR_FLAG | CAN_ERR_LOSTARB;
        break;
    }
    errno_ = 0;
    if (::write(fd_, &f, sizeof f) == static_cast<ssize_t>(sizeof f)) {
      return true;
    }
    errno_ = errno;
    return false;
  }
  [[nodiscard]] int last_errno() const { return errno_; }

 private:
  int fd_ = -1;
  int errno_ = 0;
};

bool parse_count(const char* text, int& out) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (*text == '\0' || *end != '\0' || v < 0 || v > 1000) {
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const char* iface = nullptr;
  const char* replay = nullptr;
  auv::sim::AttackPlan plan;
  int error_frames = 0;
  int priority = 0;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--bus" && has_value) {
      iface = argv[++i];
    } else if (a == "--replay" && has_value) {
      replay = argv[++i];
    } else if ((a == "--replayed" || a == "--forged" || a == "--error-frames") && has_value) {
      int& target = a == "--replayed" ? plan.replayed_groups_per_stream
                    : a == "--forged" ? plan.forged_groups_per_stream
                                      : error_frames;
      if (!parse_count(argv[++i], target)) {
        std::fprintf(stderr, "can-attack: %s wants a count from 0 to 1000, not '%s'\n", a.c_str(),
                     argv[i]);
        return 2;
      }
    } else if (a == "--seed" && has_value) {
      plan.seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--priority" && has_value) {
      priority = std::atoi(argv[++i]);
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      std::fprintf(stderr, "can-attack: unknown or incomplete argument '%s'\n%s", a.c_str(),
                   kUsage);
      return 2;
    }
  }
  if (iface == nullptr || replay == nullptr) {
    std::fprintf(stderr, "can-attack: needs --bus and --replay\n%s", kUsage);
    return 2;
  }
  std::ifstream log_file(replay);
  if (!log_file) {
    std::fprintf(stderr, "can-attack: cannot read the recording '%s': %s\n", replay,
                 std::strerror(errno));
    return 1;
  }
  const auv::sim::CandumpLog log = auv::sim::read_candump_log(log_file);
  if (!log.error.empty()) {
    std::fprintf(stderr, "can-attack: %s: %s\n", replay, log.error.c_str());
    return 1;
  }
  auv::sim::ReplayAttack attack(auv::sim::sealed_groups(log.frames), plan);
  if (plan.replayed_groups_per_stream > 0 && attack.recorded(auv::protocol::Stream::Cmd) == 0 &&
      attack.recorded(auv::protocol::Stream::Nav) == 0 &&
      attack.recorded(auv::protocol::Stream::Node) == 0) {
    std::fprintf(stderr, "can-attack: %s holds no sealed group of the protocol (%zu frames)\n",
                 replay, log.frames.size());
    return 1;
  }

  auv::hal::SocketCanBus bus;
  if (!auv::sim::tool::open_bus(bus, "can-attack", iface)) {
    return 1;
  }
  ErrorFrameSender errors;
  if (error_frames > 0 && !errors.open(iface)) {
    std::fprintf(stderr, "can-attack: cannot open a socket for error frames on '%s': %s\n", iface,
                 std::strerror(errno));
    return 1;
  }
  auv::sim::tool::stop_on_signals();
  auv::sim::tool::run_as_fifo("can-attack", priority);

  auv::hal::LinuxClock clock;
  std::uint64_t syncs = 0, sent = 0, not_sent = 0, retries = 0, errors_sent = 0, errors_refused = 0;
  int refused_errno = 0;
  while (!auv::sim::tool::stop_requested()) {
    auv::protocol::CanFrame in;
    if (bus.receive(in, clock.now_us() + 100'000) != auv::hal::IoStatus::kOk) {
      continue;
    }
    attack.observe(in);
    if (in.id != auv::protocol::ids::kSync) {
      continue;
    }
    ++syncs;
    for (const auv::protocol::CanFrame& f : attack.next_tick()) {
      (auv::sim::tool::send_waiting(bus, clock, f, retries) ? sent : not_sent) += 1;
    }
    for (int i = 0; i < error_frames; ++i) {
      if (errors.send(errors_sent + errors_refused)) {
        ++errors_sent;
      } else {
        ++errors_refused;
        refused_errno = errors.last_errno();
      }
    }
  }
  if (!quiet) {
    const auv::sim::ReplayAttack::Stats& a = attack.stats();
    std::printf(
        "can-attack: %llu SYNC; replayed %llu groups (%llu frames) of %zu/%zu/%zu recorded "
        "(cmd/nav/node), forged %llu groups (%llu frames); %llu frames sent, %llu not sent; "
        "%llu error frames sent, %llu refused%s%s\n",
        static_cast<unsigned long long>(syncs), static_cast<unsigned long long>(a.replayed_groups),
        static_cast<unsigned long long>(a.replayed_frames),
        attack.recorded(auv::protocol::Stream::Cmd), attack.recorded(auv::protocol::Stream::Nav),
        attack.recorded(auv::protocol::Stream::Node),
        static_cast<unsigned long long>(a.forged_groups),
        static_cast<unsigned long long>(a.forged_frames), static_cast<unsigned long long>(sent),
        static_cast<unsigned long long>(not_sent), static_cast<unsigned long long>(errors_sent),
        static_cast<unsigned long long>(errors_refused), refused_errno != 0 ? ": " : "",
        refused_errno != 0 ? std::strerror(refused_errno) : "");
  }
  return 0;
}
