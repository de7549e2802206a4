// Real-time process setup for --tick realtime: lock memory (no page faults in the loop) and
// run under SCHED_FIFO. Both need privileges (CAP_IPC_LOCK / RLIMIT_MEMLOCK, CAP_SYS_NICE /
// RLIMIT_RTPRIO); without them the node runs anyway and says what it got.
#pragma once

namespace auv::app {

struct RealtimeSetup {
  bool memory_locked = false;
  int memory_errno = 0;
  bool fifo = false;
  int fifo_priority = 0;
  int fifo_errno = 0;
};

/// mlockall(MCL_CURRENT | MCL_FUTURE), then SCHED_FIFO at priority.
[[nodiscard]] RealtimeSetup setup_realtime(int priority);

/// One line: "SCHED_FIFO 80, memory locked" or what was refused and why.
void print_realtime_setup(const RealtimeSetup& s);

}  // namespace auv::app
