// A vehicle at rest at (0, 35, 0.5) m, heading 90 deg.
#include "firmware/app/linux/loopback_stimulus.hpp"

#include "firmware/core/guidance/paper_mission.hpp"
#include "firmware/node/can_navigation_input.hpp"
#include "firmware/protocol/messages.hpp"

namespace auv::app {

namespace p = protocol;

void LoopbackStimulus::request_run() {
  p::CmdMode m;
  m.mode = p::ModeRequest::Run;
  send(sequencer_.encode(m).frame);
  for (const p::CanFrame& f : sequencer_.seal(p::ids::kCmdSeal)) {
    send(f);
  }
}

void LoopbackStimulus::send_navigation() {
  const core::guidance::StartPose pose = core::guidance::paper_start_pose();
  core::NavSample n;
  n.north_m = pose.position.north_m;
  n.east_m = pose.position.east_m;
  n.depth_m = pose.position.down_m;
  n.yaw_rad = pose.heading_rad;
  n.valid = true;
  node::encode_navigation(sequencer_, n, 0, 0, [this](const p::CanFrame& f) { send(f); });
}

void LoopbackStimulus::send_sync(std::uint32_t tick) {
  p::Sync m;
  m.tick = tick;
  send(sequencer_.encode(m).frame);
}

void LoopbackStimulus::seal_navigation() {
  for (const p::CanFrame& f : sequencer_.seal(p::ids::kNavSeal)) {
    send(f);
  }
}

void LoopbackStimulus::drain() {
  p::CanFrame frame;
  while (bus_.receive(frame, 0) == hal::IoStatus::kOk) {
  }
}

}  // namespace auv::app
