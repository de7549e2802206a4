// mlockall and SCHED_FIFO.
#include "firmware/app/linux/realtime_setup.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace auv::app {

RealtimeSetup setup_realtime(int priority) {
  RealtimeSetup s;
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    s.memory_locked = true;
  } else {
    s.memory_errno = errno;
  }
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) == 0) {
    s.fifo = true;
    s.fifo_priority = priority;
  } else {
    s.fifo_errno = errno;
  }
  return s;
}

void print_realtime_setup(const RealtimeSetup& s) {
  char fifo[128];
  char memory[128];
  if (s.fifo) {
    std::snprintf(fifo, sizeof fifo, "SCHED_FIFO priority %d", s.fifo_priority);
  } else {
    std::snprintf(fifo, sizeof fifo,
                  "SCHED_OTHER (SCHED_FIFO not permitted: %s; needs root, CAP_SYS_NICE or an "
                  "rtprio limit)",
                  std::strerror(s.fifo_errno));
  }
  if (s.memory_locked) {
    std::snprintf(memory, sizeof memory, "memory locked");
  } else {
    std::snprintf(memory, sizeof memory, "memory not locked (mlockall: %s)",
                  std::strerror(s.memory_errno));
  }
  std::printf("auv-fw: scheduling: %s; %s\n", fifo, memory);
}

}  // namespace auv::app
