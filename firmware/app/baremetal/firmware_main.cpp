// The flight image (core + protocol): every 100 ms it takes the navigation frames the CAN
// controller received, checks and decodes them into a NavSample, runs the autopilot step
// and sends the actuator command and the node status. The node runtime (modes, watchdogs,
// failsafe) replaces this loop when it lands; docs/embedded.md says what is left.
#include <cstdint>

#include "firmware/app/baremetal/board_stubs.hpp"
#include "firmware/app/baremetal/replay_setup.hpp"
#include "firmware/app/baremetal/startup.hpp"
#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/protocol/protocol.hpp"

namespace {

namespace core = auv::core;
namespace proto = auv::protocol;

// MPS2 AN386: 25 MHz core clock; the control period is 0.1 s.
constexpr std::uint32_t kCoreClock_hz = 25'000'000u;
constexpr std::uint32_t kControlRate_hz = 10u;

core::Autopilot autopilot;
proto::RxChecker rx_checker;
proto::TxSequencer tx_sequencer;
auv::baremetal::StubCan can;
auv::baremetal::SysTickClock control_clock;
core::NavSample nav;

void apply(const proto::CanFrame& frame) {
  if (rx_checker.check(frame) != proto::RxStatus::Ok) {
    return;  // counted by the checker; it becomes NODE_RX_ERRORS telemetry
  }
  switch (frame.id) {
    case proto::NavPosition::kId: {
      const auto d = proto::decode<proto::NavPosition>(frame);
      nav.north_m = d.message.north_m;
      nav.east_m = d.message.east_m;
      nav.valid = d.ok() && d.message.valid;
      break;
    }
    case proto::NavDepth::kId: {
      const auto d = proto::decode<proto::NavDepth>(frame);
      nav.depth_m = d.message.depth_m;
      break;
    }
    case proto::NavAttitude::kId: {
      const auto d = proto::decode<proto::NavAttitude>(frame);
      nav.roll_rad = d.message.roll_rad;
      nav.pitch_rad = d.message.pitch_rad;
      nav.yaw_rad = d.message.yaw_rad;
      break;
    }
    case proto::NavBodyVelocity::kId: {
      const auto d = proto::decode<proto::NavBodyVelocity>(frame);
      nav.surge_mps = d.message.u_mps;
      nav.sway_mps = d.message.v_mps;
      nav.heave_mps = d.message.w_mps;
      break;
    }
    case proto::NavBodyRates::kId: {
      const auto d = proto::decode<proto::NavBodyRates>(frame);
      nav.roll_rate_rps = d.message.p_rps;
      nav.pitch_rate_rps = d.message.q_rps;
      nav.yaw_rate_rps = d.message.r_rps;
      break;
    }
    case proto::NavGroundVelocity::kId: {
      const auto d = proto::decode<proto::NavGroundVelocity>(frame);
      nav.ground_north_mps = d.message.north_mps;
      nav.ground_east_mps = d.message.east_mps;
      nav.ground_down_mps = d.message.down_mps;
      break;
    }
    default:
      break;
  }
}

void send(const proto::Encoded& encoded) {
  (void)can.transmit(encoded.frame);  // a full mailbox drops the frame; the next tick resends
}

}  // namespace

extern "C" void auv_systick_handler() noexcept {
  control_clock.on_interrupt();
}

// CAN receive interrupt (external interrupt 0 on a board with a CAN controller): the
// controller's receive mailbox, read as registers. The MPS2 has none, so it never fires.
struct CanMailbox {
  volatile std::uint32_t id;
  volatile std::uint32_t dlc;
  volatile std::uint32_t data_low;
  volatile std::uint32_t data_high;
};
extern "C" void auv_can_rx_handler() noexcept {
  constexpr std::uintptr_t kMailboxAddress = 0x40006580u;  // as on an STM32F4's CAN1 FIFO0
  const auto& mailbox = *reinterpret_cast<const CanMailbox*>(kMailboxAddress);
  proto::CanFrame frame;
  frame.id = mailbox.id;
  frame.dlc = static_cast<std::uint8_t>(mailbox.dlc & 0xFu);
  const std::uint32_t low = mailbox.data_low;
  const std::uint32_t high = mailbox.data_high;
  for (std::size_t i = 0; i < 4; ++i) {
    frame.data[i] = static_cast<std::uint8_t>(low >> (8 * i));
    frame.data[i + 4] = static_cast<std::uint8_t>(high >> (8 * i));
  }
  (void)can.on_receive_interrupt(frame);
}

extern "C" int auv_app_main() {
  if (!auv::baremetal::setup_replay(autopilot)) {
    auv_default_handler();
  }
  control_clock.start(kCoreClock_hz, kControlRate_hz);
  for (;;) {
    control_clock.wait();
    while (const auto frame = can.receive()) {
      apply(*frame);
    }
    const core::AutopilotOutput out = autopilot.step(nav);
    proto::ActCommand act;
    act.port_rpm = out.command.rpm_port;
    act.starboard_rpm = out.command.rpm_stbd;
    act.rudder_rad = out.command.rudder_rad;
    act.stern_plane_rad = out.command.stern_rad;
    send(tx_sequencer.encode(act));
    proto::NodeRxErrors errors = proto::rx_errors_message(rx_checker.counters());
    send(tx_sequencer.encode(errors));
  }
}
