// CLOCK_MONOTONIC and clock_nanosleep.
#include "hal/linux/linux_clock.hpp"

#include <cerrno>
#include <ctime>

namespace auv::hal {

Micros monotonic_now_us() {
  timespec ts{};
  (void)clock_gettime(CLOCK_MONOTONIC, &ts);  // cannot fail for CLOCK_MONOTONIC
  return static_cast<Micros>(ts.tv_sec) * 1'000'000 + static_cast<Micros>(ts.tv_nsec) / 1'000;
}

void LinuxClock::sleep_until(Micros deadline_us) {
  timespec deadline{};
  deadline.tv_sec = static_cast<time_t>(deadline_us / 1'000'000);
  deadline.tv_nsec = static_cast<long>((deadline_us % 1'000'000) * 1'000);
  // clock_nanosleep returns the error number (not -1/errno); EINTR: a signal came, the
  // absolute deadline is still right, so sleep again.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
}

}  // namespace auv::hal
