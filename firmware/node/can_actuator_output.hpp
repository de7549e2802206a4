// hal::ActuatorOutput over CAN: the command as one ACT_COMMAND frame, so the actuator
// nodes apply one consistent set per tick.
#pragma once

#include "firmware/core/variant.hpp"
#include "firmware/node/frame_sender.hpp"
#include "hal/actuator_output.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

class CanActuatorOutput final : public hal::ActuatorOutput {
 public:
  explicit CanActuatorOutput(FrameSender& sender) : sender_(sender) {}

  /// kLater: the frame waits in the sender's backlog.
  hal::IoStatus write(const hal::ActuatorCommand& command) override;

  /// The last command had a value outside the wire's range (limited when encoded).
  [[nodiscard]] bool last_saturated() const { return last_saturated_; }

 private:
  FrameSender& sender_;
  bool last_saturated_ = false;
};

}  // namespace auv::node::inline AUV_CORE_VARIANT
