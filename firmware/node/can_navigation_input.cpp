// NAV_* frames -> NavReading.
#include "firmware/node/can_navigation_input.hpp"

#include "firmware/node/node_real.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/integer_scaling.hpp"
#include "firmware/protocol/messages.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {
namespace {

namespace p = protocol;

/// Decodes M and hands it to apply; records the part as updated and its validity. Frame is
/// a CanFrame (checked here) or a CommittedFrame (checked by the receive rule).
template <class M, class Frame, class Apply>
bool take_part(const Frame& frame, hal::NavReading& r, std::uint8_t part, Apply apply) {
  const p::Decoded<M> d = p::decode<M>(frame);
  if (!d.ok()) {
    return false;
  }
  apply(d.message, r.sample);
  r.updated = static_cast<std::uint8_t>(r.updated | part);
  r.valid = d.message.valid ? static_cast<std::uint8_t>(r.valid | part)
                            : static_cast<std::uint8_t>(r.valid & ~part);
  return true;
}

/// Whether NAV_POSITION can carry the position: beyond its range the codec saturates.
bool position_carried(core::Real north_m, core::Real east_m) {
  constexpr core::Real limit = real_of(p::kNavPositionLimit_m);
  return north_m >= -limit && north_m <= limit && east_m >= -limit && east_m <= limit;
}

}  // namespace

NavMessages nav_messages(const core::NavSample& n, std::int32_t origin_north_km,
                         std::int32_t origin_east_km) {
  NavMessages m;
  m.origin = {float_of_whole(origin_north_km), float_of_whole(origin_east_km), n.valid};
  // A position beyond the wire's range goes out invalid rather than saturated, so the node
  // treats it as lost navigation (its failsafe) instead of flying the range's edge.
  m.position = {float_of(n.north_m), float_of(n.east_m),
                n.valid && position_carried(n.north_m, n.east_m)};
  m.depth = {float_of(n.depth_m), n.valid};
  m.attitude = {float_of(n.roll_rad), float_of(n.pitch_rad), float_of(n.yaw_rad), n.valid};
  m.velocity = {float_of(n.surge_mps), float_of(n.sway_mps), float_of(n.heave_mps), n.valid};
  m.rates = {float_of(n.roll_rate_rps), float_of(n.pitch_rate_rps), float_of(n.yaw_rate_rps),
             n.valid};
  m.ground = {float_of(n.ground_north_mps), float_of(n.ground_east_mps),
              float_of(n.ground_down_mps), n.valid};
  return m;
}

namespace {

template <class Frame>
bool accept_into(const Frame& frame, std::uint32_t id, hal::NavReading& reading_) {
  namespace part = hal::nav_part;
  switch (id) {
    case p::ids::kNavPosition:
      return take_part<p::NavPosition>(frame, reading_, part::kPosition,
                                       [](const p::NavPosition& m, hal::NavSample& s) {
                                         s.north_m = m.north_m;
                                         s.east_m = m.east_m;
                                       });
    case p::ids::kNavDepth:
      return take_part<p::NavDepth>(
          frame, reading_, part::kDepth,
          [](const p::NavDepth& m, hal::NavSample& s) { s.depth_m = m.depth_m; });
    case p::ids::kNavAttitude:
      return take_part<p::NavAttitude>(frame, reading_, part::kAttitude,
                                       [](const p::NavAttitude& m, hal::NavSample& s) {
                                         s.roll_rad = m.roll_rad;
                                         s.pitch_rad = m.pitch_rad;
                                         s.yaw_rad = m.yaw_rad;
                                       });
    case p::ids::kNavBodyVelocity:
      return take_part<p::NavBodyVelocity>(frame, reading_, part::kBodyVelocity,
                                           [](const p::NavBodyVelocity& m, hal::NavSample& s) {
                                             s.surge_mps = m.u_mps;
                                             s.sway_mps = m.v_mps;
                                             s.heave_mps = m.w_mps;
                                           });
    case p::ids::kNavBodyRates:
      return take_part<p::NavBodyRates>(frame, reading_, part::kBodyRates,
                                        [](const p::NavBodyRates& m, hal::NavSample& s) {
                                          s.roll_rate_rps = m.p_rps;
                                          s.pitch_rate_rps = m.q_rps;
                                          s.yaw_rate_rps = m.r_rps;
                                        });
    case p::ids::kNavGroundVelocity:
      return take_part<p::NavGroundVelocity>(frame, reading_, part::kGroundVelocity,
                                             [](const p::NavGroundVelocity& m, hal::NavSample& s) {
                                               s.ground_north_mps = m.north_mps;
                                               s.ground_east_mps = m.east_mps;
                                               s.ground_down_mps = m.down_mps;
                                             });
    case p::ids::kNavOrigin: {
      const p::Decoded<p::NavOrigin> d = p::decode<p::NavOrigin>(frame);
      if (!d.ok()) {
        return false;
      }
      // Whole kilometres on the wire (factor 1): the decoded float is an integer (taken in
      // integers: a float to int conversion is a soft-float helper without an FPU).
      reading_.origin_north_km = static_cast<std::int32_t>(p::nearest_integer(d.message.north_km));
      reading_.origin_east_km = static_cast<std::int32_t>(p::nearest_integer(d.message.east_km));
      reading_.updated = static_cast<std::uint8_t>(reading_.updated | part::kOrigin);
      reading_.valid = d.message.valid ? static_cast<std::uint8_t>(reading_.valid | part::kOrigin)
                                       : static_cast<std::uint8_t>(reading_.valid & ~part::kOrigin);
      return true;
    }
    default:
      return false;
  }
}

}  // namespace

bool CanNavigationInput::accept(const p::CanFrame& frame) {
  return accept_into(frame, frame.id, reading_);
}

bool CanNavigationInput::accept(const p::CommittedFrame& frame) {
  return accept_into(frame, frame.frame().id, reading_);
}

hal::NavReading CanNavigationInput::take() {
  hal::NavReading out = reading_;
  out.sample.valid = out.valid == hal::nav_part::kAll;
  if (out.complete()) {
    reading_.updated = 0;
  }
  return out;
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
