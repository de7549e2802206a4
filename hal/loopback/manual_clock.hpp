// A clock that moves only when told: tests and simulations step it; sleep_until() jumps to
// the deadline instead of waiting, so a "real-time" loop runs as fast as the CPU allows.
#pragma once

#include "hal/clock.hpp"

namespace auv::hal {

class ManualClock final : public Clock {
 public:
  explicit ManualClock(Micros start_us = 0) : now_us_(start_us) {}

  [[nodiscard]] Micros now_us() const override { return now_us_; }
  void sleep_until(Micros deadline_us) override {
    if (deadline_us > now_us_) {
      now_us_ = deadline_us;
    }
  }

  /// Moves time forward by dt_us (negative values are ignored: the clock is monotonic).
  void advance(Micros dt_us) {
    if (dt_us > 0) {
      now_us_ += dt_us;
    }
  }

 private:
  Micros now_us_;
};

}  // namespace auv::hal
