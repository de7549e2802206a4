// hal::NavigationInput over CAN: the six NAV frames, already accepted by the receive
// checker, decoded into one reading; and the other way, for whoever plays the navigation
// unit (the bench, auv-fw's loopback stand-in, tests): a sample as the six NAV messages.
#pragma once

#include "firmware/core/autopilot/nav_sample.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/committed_frame.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/navigation_input.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

/// A navigation sample as the seven NAV messages (each part with the sample's valid flag).
struct NavMessages {
  protocol::NavOrigin origin;
  protocol::NavPosition position;
  protocol::NavDepth depth;
  protocol::NavAttitude attitude;
  protocol::NavBodyVelocity velocity;
  protocol::NavBodyRates rates;
  protocol::NavGroundVelocity ground;
};

/// The sample's north and east are relative to the grid point (origin_north_km,
/// origin_east_km) of mission coordinates.
[[nodiscard]] NavMessages nav_messages(const core::NavSample& n, std::int32_t origin_north_km,
                                       std::int32_t origin_east_km);

/// Encodes the seven NAV frames of a sample in id order with tx, so they join its NAV_SEAL
/// group (the caller sends tx.seal(ids::kNavSeal) after them, and after SYNC in lockstep),
/// and hands each to send(const protocol::CanFrame&).
template <class Send>
void encode_navigation(protocol::TxSequencer& tx, const core::NavSample& n,
                       std::int32_t origin_north_km, std::int32_t origin_east_km, Send&& send) {
  const NavMessages m = nav_messages(n, origin_north_km, origin_east_km);
  send(tx.encode(m.position).frame);
  send(tx.encode(m.depth).frame);
  send(tx.encode(m.attitude).frame);
  send(tx.encode(m.velocity).frame);
  send(tx.encode(m.rates).frame);
  send(tx.encode(m.ground).frame);
  send(tx.encode(m.origin).frame);
}

class CanNavigationInput final : public hal::NavigationInput {
 public:
  /// Takes one frame, checking it. false: not a valid navigation frame (nothing changes).
  bool accept(const protocol::CanFrame& frame);
  /// Takes one frame the receive rule committed (checked there).
  bool accept(const protocol::CommittedFrame& frame);

  hal::NavReading take() override;

 private:
  hal::NavReading reading_{};
};

}  // namespace auv::node::inline AUV_CORE_VARIANT
