// A vehicle at rest at (0, 35, 0.5) m, heading 90 deg.
#include "firmware/app/linux/loopback_stimulus.hpp"

#include "firmware/core/guidance/paper_mission.hpp"
#include "firmware/protocol/messages.hpp"

namespace auv::app {

namespace p = protocol;

void LoopbackStimulus::request_run() {
  p::CmdMode m;
  m.mode = p::ModeRequest::Run;
  send(m);
}

void LoopbackStimulus::send_navigation() {
  const core::guidance::StartPose pose = core::guidance::paper_start_pose();
  p::NavPosition position;
  position.north_m = pose.position.north_m;
  position.east_m = pose.position.east_m;
  position.valid = true;
  p::NavDepth depth;
  depth.depth_m = pose.position.down_m;
  depth.valid = true;
  p::NavAttitude attitude;
  attitude.yaw_rad = pose.heading_rad;
  attitude.valid = true;
  p::NavBodyVelocity velocity;
  velocity.valid = true;
  p::NavBodyRates rates;
  rates.valid = true;
  p::NavGroundVelocity ground;
  ground.valid = true;
  send(position);
  send(depth);
  send(attitude);
  send(velocity);
  send(rates);
  send(ground);
}

void LoopbackStimulus::send_sync(std::uint32_t tick) {
  p::Sync m;
  m.tick = tick;
  send(m);
}

void LoopbackStimulus::drain() {
  p::CanFrame frame;
  while (bus_.receive(frame, 0) == hal::IoStatus::kOk) {
  }
}

}  // namespace auv::app
