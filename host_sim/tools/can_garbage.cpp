// can-garbage: a stranger on a CAN interface, for the HIL test of the receive rule.
//
//   can-garbage --bus vcan0 --load 0.2 --per-sync        # 20 % of 500 kbit/s per lockstep tick
//   can-garbage --bus vcan0 --load 0.2 --duration-s 60    # 20 % of 500 kbit/s of wall time
//
// Frames of any id, length and content; a share on the protocol's ids, and a share made to
// pass every check a frame can pass on its own (the table's DLC, values in range, a correct
// E2E CRC with a random counter). See bus_garbage.hpp and docs/protocol.md.
#include <time.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "firmware/protocol/table.hpp"
#include "hal/linux/linux_clock.hpp"
#include "hal/linux/socketcan_bus.hpp"
#include "host_sim/tools/bus_garbage.hpp"
#include "host_sim/tools/stranger_tool.hpp"

namespace {

constexpr const char* kUsage =
    "usage: can-garbage --bus IFACE [--load FRACTION] [--bitrate BPS] [--seed N]\n"
    "                   [--ids all|ID[-ID][,...]] [--mix ANY,PROTOCOL,FORGED]\n"
    "                   [--per-sync] [--priority P] [--duration-s S] [--quiet]\n"
    "\n"
    "Puts garbage CAN frames on IFACE until SIGINT/SIGTERM or --duration-s.\n"
    "  --load FRACTION   share of the bus the garbage takes (default 0.2), counted with the\n"
    "                    bits each frame needs on the wire (stuff bits included)\n"
    "  --bitrate BPS     the bus it is a share of (default 500000)\n"
    "  --seed N          the garbage is the same for the same seed (default 1)\n"
    "  --ids ...         ids of the protocol-id and forged frames, hex (default all: every\n"
    "                    id of the message table, both directions, SYNC and seals included)\n"
    "  --mix A,P,F       shares of frames with any 11-bit id and random DLC and bytes (A),\n"
    "                    a protocol id with random DLC and bytes (P), forged: a protocol id,\n"
    "                    its DLC, values in range, a correct E2E CRC, random counter (F);\n"
    "                    default 0.4,0.3,0.3\n"
    "  --per-sync        lockstep time: one 100 ms tick's worth of garbage for every SYNC\n"
    "                    (id 0x080) another sender puts on the bus, sent at once; without it\n"
    "                    the load is of wall-clock time\n"
    "  --priority P      run as SCHED_FIFO priority P (needs root or CAP_SYS_NICE), so the\n"
    "                    garbage of a tick goes out before the programs under test go on\n"
    "  --duration-s S    stop after S seconds (default: run until a signal)\n"
    "  --quiet           no summary line\n"
    "Exit 0; 1 when the interface cannot be opened; 2 for bad arguments.\n";

bool parse_ids(const char* text, std::vector<std::uint16_t>& ids) {
  if (std::strcmp(text, "all") == 0) {
    return true;
  }
  std::string s(text);
  std::size_t at = 0;
  while (at < s.size()) {
    const std::size_t comma = s.find(',', at);
    const std::string item =
        s.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    char* end = nullptr;
    const unsigned long first = std::strtoul(item.c_str(), &end, 16);
    unsigned long last = first;
    if (*end == '-') {
      last = std::strtoul(end + 1, &end, 16);
    }
    if (*end != '\0' || item.empty() || first > 0x7FF || last > 0x7FF || last < first) {
      return false;
    }
    for (unsigned long id = first; id <= last; ++id) {
      ids.push_back(static_cast<std::uint16_t>(id));
    }
    if (comma == std::string::npos) {
      break;
    }
    at = comma + 1;
  }
  return !ids.empty();
}

}  // namespace

int main(int argc, char** argv) {
  const char* iface = nullptr;
  double load = 0.2;
  double bitrate = 500000;
  unsigned long long seed = 1;
  std::vector<std::uint16_t> ids;
  auv::sim::GarbageMix mix;
  bool per_sync = false;
  int priority = 0;
  double duration_s = 0.0;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--bus" && has_value) {
      iface = argv[++i];
    } else if (a == "--load" && has_value) {
      load = std::atof(argv[++i]);
    } else if (a == "--bitrate" && has_value) {
      bitrate = std::atof(argv[++i]);
    } else if (a == "--seed" && has_value) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--ids" && has_value) {
      if (!parse_ids(argv[++i], ids)) {
        std::fprintf(stderr, "can-garbage: --ids wants all or hex ids and ranges (080,110-116)\n");
        return 2;
      }
    } else if (a == "--mix" && has_value) {
      if (std::sscanf(argv[++i], "%lf,%lf,%lf", &mix.any_id, &mix.protocol_id, &mix.forged) != 3) {
        std::fprintf(stderr, "can-garbage: --mix wants three shares, e.g. 0.4,0.3,0.3\n");
        return 2;
      }
    } else if (a == "--per-sync") {
      per_sync = true;
    } else if (a == "--priority" && has_value) {
      priority = std::atoi(argv[++i]);
    } else if (a == "--duration-s" && has_value) {
      duration_s = std::atof(argv[++i]);
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      std::fprintf(stderr, "can-garbage: unknown or incomplete argument '%s'\n%s", a.c_str(),
                   kUsage);
      return 2;
    }
  }
  const double shares = mix.any_id + mix.protocol_id + mix.forged;
  if (iface == nullptr || !(load > 0.0 && load <= 1.0) || !(bitrate > 0.0) || mix.any_id < 0 ||
      mix.protocol_id < 0 || mix.forged < 0 || shares < 0.999 || shares > 1.001) {
    std::fprintf(stderr,
                 "can-garbage: needs --bus, a load in (0, 1], a bitrate > 0, shares "
                 "adding up to 1\n%s",
                 kUsage);
    return 2;
  }

  auv::hal::SocketCanBus bus;
  if (!auv::sim::tool::open_bus(bus, "can-garbage", iface)) {
    return 1;
  }
  const auv::hal::CanFilter sync_only{auv::protocol::ids::kSync, 0x7FF};
  // Per SYNC: listen to SYNC only. Otherwise to (almost) nothing, read now and then.
  const auv::hal::CanFilter nothing{0x7FF, 0x7FF};
  (void)bus.set_filters({per_sync ? &sync_only : &nothing, 1});
  auv::sim::tool::stop_on_signals();
  auv::sim::tool::run_as_fifo("can-garbage", priority);

  auv::sim::GarbageSource source(seed, mix, ids);
  auv::hal::LinuxClock clock;
  const auv::hal::Micros start_us = clock.now_us();
  const auv::hal::Micros end_us =
      duration_s > 0 ? start_us + static_cast<auv::hal::Micros>(duration_s * 1e6) : 0;
  std::uint64_t frames = 0, bits = 0, syncs = 0, retries = 0, failed = 0;
  const auto put = [&](const auv::protocol::CanFrame& f) {
    if (auv::sim::tool::send_waiting(bus, clock, f, retries)) {
      ++frames;
      bits += auv::sim::frame_bits_on_wire(f);
    } else {
      ++failed;
    }
  };
  auv::protocol::CanFrame next = source.next();
  double budget_bits = 0.0;
  auv::hal::Micros last_us = start_us;
  while (!auv::sim::tool::stop_requested() && (end_us == 0 || clock.now_us() < end_us)) {
    if (per_sync) {
      auv::protocol::CanFrame in;
      const auv::hal::IoStatus s = bus.receive(in, clock.now_us() + 100'000);
      if (s == auv::hal::IoStatus::kOk && in.id == auv::protocol::ids::kSync) {
        ++syncs;
        for (const auto& f :
             auv::sim::garbage_for_one_tick(source, load, static_cast<std::uint32_t>(bitrate))) {
          put(f);
        }
      }
      continue;
    }
    const auv::hal::Micros now_us = clock.now_us();
    auv::protocol::CanFrame ignored;
    while (bus.receive(ignored, now_us) == auv::hal::IoStatus::kOk) {
    }
    budget_bits += load * bitrate * static_cast<double>(now_us - last_us) * 1e-6;
    last_us = now_us;
    while (budget_bits >= auv::sim::frame_bits_on_wire(next)) {
      budget_bits -= auv::sim::frame_bits_on_wire(next);
      put(next);
      next = source.next();
    }
    clock.sleep_until(now_us + 1000);
  }
  const double wall_s = static_cast<double>(clock.now_us() - start_us) * 1e-6;
  if (!quiet) {
    if (per_sync) {
      const double per_tick =
          syncs > 0 ? static_cast<double>(bits) / static_cast<double>(syncs) : 0.0;
      std::printf(
          "can-garbage: %llu frames, %llu bits for %llu SYNC in %.1f s: %.1f frames and "
          "%.0f bits per tick = %.2f %% of %.0f bit/s per 100 ms; %llu retries, %llu "
          "not sent, %u SYNC lost to a full socket queue\n",
          static_cast<unsigned long long>(frames), static_cast<unsigned long long>(bits),
          static_cast<unsigned long long>(syncs), wall_s,
          syncs > 0 ? static_cast<double>(frames) / static_cast<double>(syncs) : 0.0, per_tick,
          100.0 * per_tick / (bitrate * 0.1), bitrate, static_cast<unsigned long long>(retries),
          static_cast<unsigned long long>(failed), bus.counters().rx_overflows);
    } else {
      std::printf(
          "can-garbage: %llu frames, %llu bits in %.1f s = %.2f %% of %.0f bit/s; %llu "
          "retries, %llu not sent\n",
          static_cast<unsigned long long>(frames), static_cast<unsigned long long>(bits), wall_s,
          wall_s > 0 ? 100.0 * static_cast<double>(bits) / wall_s / bitrate : 0.0, bitrate,
          static_cast<unsigned long long>(retries), static_cast<unsigned long long>(failed));
    }
  }
  return 0;
}
