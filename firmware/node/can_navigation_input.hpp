// hal::NavigationInput over CAN: the six NAV frames, already accepted by the receive
// checker, decoded into one reading.
#pragma once

#include "firmware/protocol/can_frame.hpp"
#include "hal/navigation_input.hpp"

namespace auv::node {

class CanNavigationInput final : public hal::NavigationInput {
 public:
  /// Takes one checked frame. false: not a navigation frame (nothing changes).
  bool accept(const protocol::CanFrame& frame);

  hal::NavReading take() override;

 private:
  hal::NavReading reading_{};
};

}  // namespace auv::node
