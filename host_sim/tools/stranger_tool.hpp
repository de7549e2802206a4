// What the strangers' command-line tools share (can-garbage, can-attack): stopping on a
// signal, the bus opened with a message that names the problem, SCHED_FIFO, and a send that
// waits out a full transmit queue.
#pragma once

#include <sched.h>
#include <signal.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "hal/linux/linux_clock.hpp"
#include "hal/linux/socketcan_bus.hpp"

namespace auv::sim::tool {

inline volatile sig_atomic_t g_stop = 0;

/// SIGINT and SIGTERM end the tool's loop (stop_requested()).
inline void stop_on_signals() {
  const auto handler = +[](int) { g_stop = 1; };
  signal(SIGINT, handler);
  signal(SIGTERM, handler);
}
[[nodiscard]] inline bool stop_requested() {
  return g_stop != 0;
}

/// Opens iface; false (and a message naming the tool, the interface and the reason) when not.
[[nodiscard]] inline bool open_bus(hal::SocketCanBus& bus, const char* tool, const char* iface) {
  const hal::SocketCanBus::OpenResult r = bus.open(iface);
  if (!r.ok()) {
    std::fprintf(stderr, "%s: cannot open '%s': %s (%s)\n", tool, iface,
                 hal::SocketCanBus::describe(r.error), std::strerror(r.errno_value));
  }
  return r.ok();
}

/// SCHED_FIFO at `priority` (> 0; needs root or CAP_SYS_NICE): a tick's frames go out before
/// the programs under test go on. Refused: said, and the tool runs on without it.
inline void run_as_fifo(const char* tool, int priority) {
  if (priority <= 0) {
    return;
  }
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
    std::fprintf(stderr, "%s: SCHED_FIFO %d refused (%s); running without it\n", tool, priority,
                 std::strerror(errno));
  }
}

/// Sends one frame, waiting out a full queue (ENOBUFS) for up to 100 ms.
[[nodiscard]] inline bool send_waiting(hal::SocketCanBus& bus, hal::LinuxClock& clock,
                                       const protocol::CanFrame& f, std::uint64_t& retries) {
  for (int i = 0; i < 500; ++i) {
    const hal::IoStatus s = bus.send(f);
    if (s == hal::IoStatus::kOk) {
      return true;
    }
    if (s == hal::IoStatus::kError) {
      return false;
    }
    ++retries;
    clock.sleep_until(clock.now_us() + 200);
  }
  return false;
}

}  // namespace auv::sim::tool
