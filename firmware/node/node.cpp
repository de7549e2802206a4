// The node (node.hpp), in the build of the core it is compiled for (auv_node: float,
// auv_node_fx: AUV_CORE_FIXED).
#include "firmware/node/node.hpp"

#include <optional>

#include "firmware/contract/contract.hpp"
#include "firmware/core/guidance/los.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/node/node_real.hpp"
#include "firmware/node/seconds.hpp"
#include "firmware/node/telemetry_frames.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/float_order.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {
namespace node_detail {

namespace p = protocol;
using p::AckResult;
using p::CommandKind;
using p::NodeMode;

inline constexpr core::ActuatorCommand kNeutral{};  // propellers stopped, fins centred

/// What a released group reports: its SYNC, else that it held a command, else navigation.
inline int rank(FrameKind kind) {
  switch (kind) {
    case FrameKind::kSync:
      return 3;
    case FrameKind::kCommand:
      return 2;
    case FrameKind::kNavigation:
      return 1;
    case FrameKind::kRejected:
    case FrameKind::kHeld:
    case FrameKind::kIgnored:
    case FrameKind::kMission:
      break;
  }
  return 0;
}

}  // namespace node_detail

namespace p = protocol;
using node_detail::kNeutral;
using node_detail::rank;
using p::AckResult;
using p::CommandKind;
using p::NodeMode;

Node::Node(hal::CanBus& bus, hal::Clock& clock, p::KeyRing& keys, hal::FreshnessStore& freshness)
    : bus_(bus),
      clock_(clock),
      checker_(keys.key(), freshness, p::Node::Autopilot),
      sender_(bus, keys.key(), freshness),
      actuators_(sender_),
      keys_(keys),
      mission_link_(bus, keys, freshness) {}

template <class M>
void Node::take_request(const M& m) {
  // A sync served the checker; a request asks this node's stream to go on above it.
  if (m.kind == p::FreshnessKind::Request && m.stream == p::Stream::Node) {
    sender_.sequencer().raise(p::Stream::Node, m.value);
  }
}

void Node::seal_outputs(bool alone) {
  for (const p::Stream stream : {p::Stream::Cmd, p::Stream::Nav}) {
    if (const std::optional<std::uint32_t> floor = checker_.request(stream)) {
      sender_.sequencer().ask(stream, *floor);
    }
  }
  sender_.seal(alone);
}

BootResult Node::boot(const NodeConfig& config) {
  if (mode_ != NodeMode::Boot) {
    return BootResult::kOk;
  }
  const core::AscentConfig ascent = core::ascent_config(config.ascent);
  if (validate(config.parameters.monitors)[0] != '\0' || core::validate(ascent)[0] != '\0') {
    return BootResult::kBadSupervision;
  }
  if (!apply_configuration(config.parameters)) {
    return BootResult::kBadConfiguration;
  }
  ascent_.configure(ascent);
  if (config.path_id != path_id::kNone) {
    if (!select_path(config.path_id)) {
      return BootResult::kUnknownPath;
    }
    path_id_ = config.path_id;
  }
  mode_ = NodeMode::Idle;
  return BootResult::kOk;
}

bool Node::apply_configuration(const NodeParameters& next) {
  // configure() is all or nothing; on refusal the old configuration and path stand. The
  // configuration is made here once (it is a kilobyte of stack), in this build's arithmetic.
  const core::AutopilotConfig config = core::make_autopilot_config(next.autopilot);
  if (autopilot_.configure(config) != core::AutopilotError::kOk) {
    return false;
  }
  params_ = next;
  monitor_.configure(next.monitors);
  mission_link_.set_corner_radius(next.autopilot.corner_radius_m);
  output_stage_.configure(config.limits);
  period_s_ = config.period_s;
  if (path_id_ != path_id::kNone && !select_path(path_id_)) {  // configure() forgets the path
    path_id_ = path_id::kNone;
  }
  return true;
}

Handled Node::handle(const p::CanFrame& frame) {
  // The mission transfer's frames carry ISO-TP's PCI in byte 0, not the E2E header.
  // In RUN a mission is stored for a CMD_PATH switch; the flown path is the autopilot's copy.
  const MissionGate gate = mode_ == NodeMode::Idle  ? MissionGate::kIdle
                           : mode_ == NodeMode::Run ? MissionGate::kRun
                                                    : MissionGate::kClosed;
  if (mission_link_.on_frame(frame, clock_.now_us(), gate)) {
    take_mission();
    return {FrameKind::kMission, 0};
  }
  const p::RxStatus status = checker_.check(frame);
  if (status == p::RxStatus::kPending) {
    return {FrameKind::kHeld, 0};
  }
  if (status == p::RxStatus::kSkippedCounter && stale_seals_++ % kAnswerEveryStaleSeal == 0) {
    // A stale seal: its sender may have lost its store, or this node rebooted. In lockstep
    // nothing else would go out (no SYNC is accepted), so a group of the request alone.
    seal_outputs(true);
  }
  if (status != p::RxStatus::kOk) {
    return {FrameKind::kRejected, 0};
  }
  // A group in member order (ascending id): SYNC comes before its NAV parts here, and its
  // tick runs only after this returns, on all of them.
  Handled result{FrameKind::kIgnored, 0};
  for (const p::CommittedFrame& f : checker_.committed()) {
    const Handled h = dispatch(f);
    if (rank(h.kind) > rank(result.kind)) {
      result = h;
    }
  }
  seal_outputs();  // the acks of the commands, if any
  return result;
}

Handled Node::dispatch(const p::CommittedFrame& frame) {
  if (navigation_.accept(frame)) {
    return {FrameKind::kNavigation, 0};
  }
  switch (frame.frame().id) {
    case p::ids::kCmdMode: {
      const p::Decoded<p::CmdMode> d = p::decode<p::CmdMode>(frame);
      on_mode(d.message, d.counter);
      return {FrameKind::kCommand, 0};
    }
    case p::ids::kCmdPath: {
      const p::Decoded<p::CmdPath> d = p::decode<p::CmdPath>(frame);
      on_path(d.message, d.counter);
      return {FrameKind::kCommand, 0};
    }
    case p::ids::kCmdParam: {
      const p::Decoded<p::CmdParam> d = p::decode<p::CmdParam>(frame);
      on_param(d.message, d.counter);
      return {FrameKind::kCommand, 0};
    }
    case p::ids::kSync:
      return {FrameKind::kSync, p::decode<p::Sync>(frame).message.tick};
    case p::ids::kCmdFreshness:
      take_request(p::decode<p::CmdFreshness>(frame).message);
      return {FrameKind::kIgnored, 0};
    case p::ids::kNavFreshness:
      take_request(p::decode<p::NavFreshness>(frame).message);
      return {FrameKind::kIgnored, 0};
    default:
      return {FrameKind::kIgnored, 0};
  }
}

void Node::ack(AckResult result, CommandKind kind, std::uint8_t counter, std::uint8_t argument,
               float value) {
  p::CmdAck m;
  m.result = result;
  m.command = kind;
  m.command_counter = counter;
  m.argument = argument;
  m.value = value;
  (void)sender_.send(m);  // a dropped ack is counted; the operator repeats the command
}

void Node::on_mode(const p::CmdMode& m, std::uint8_t counter) {
  AckResult result = AckResult::Accepted;
  if (mode_ == NodeMode::Boot) {
    result = AckResult::RejectedInMode;
  } else {
    switch (m.mode) {
      case p::ModeRequest::Idle:
        mode_ = NodeMode::Idle;
        abort_reason_ = AbortReason::None;
        switch_ = PathSwitchState::kNone;
        reselect_uploaded();  // a mission stored in flight is path 255 from now on
        break;
      case p::ModeRequest::Abort:
        enter_abort(AbortReason::Operator);
        break;
      case p::ModeRequest::Run:
        // A fresh start of the path from its first piece (its window may have moved on in
        // an earlier run): adaptive states, filters and guidance from zero, the slew limits
        // from the neutral command the actuators hold in IDLE.
        if (mode_ == NodeMode::Idle && autopilot_.ready() && select_path(path_id_)) {
          autopilot_.reset(command_);
          autopilot_out_ = core::AutopilotOutput{};
          progress_ = MissionProgress{};
          monitor_.reset();
          run_clock_started_ = false;
          mode_ = NodeMode::Run;
        } else if (mode_ == NodeMode::Failsafe && watchdog_.fresh()) {
          mode_ = NodeMode::Run;  // resume: the autopilot kept its state while frozen
        } else if (mode_ != NodeMode::Run) {
          result = AckResult::RejectedInMode;
        }
        break;
    }
  }
  ack(result, CommandKind::Mode, counter, static_cast<std::uint8_t>(m.mode), 0.0f);
}

void Node::on_path(const p::CmdPath& m, std::uint8_t counter) {
  AckResult result = AckResult::Accepted;
  if (mode_ == NodeMode::Run) {
    result = switch_in_flight(m);
  } else if (mode_ != NodeMode::Idle) {
    result = AckResult::RejectedInMode;
  } else if (paths_.find(m.path_id).empty()) {
    result = AckResult::UnknownId;
  } else if (!select_path(m.path_id)) {
    result = AckResult::ValueOutOfRange;
  } else {
    path_id_ = m.path_id;
    fly_mission_speed();
  }
  ack(result, CommandKind::Path, counter, m.path_id, 0.0f);
}

AckResult Node::switch_in_flight(const p::CmdPath& m) {
  if (paths_.find(m.path_id).empty()) {
    return AckResult::UnknownId;
  }
  // The pending window holds the new path from now until the switch (the latest command).
  MissionWindow& next = pending_window();
  if (!load(next, m.path_id) || autopilot_.check_path(next.pieces()) != core::AutopilotError::kOk) {
    // Refused: a pending switch stands, its window built again (the latest accepted
    // command wins); if it cannot be, it is cancelled rather than flown empty.
    next.clear();
    if (switch_ != PathSwitchState::kNone && !load(next, switch_path_id_)) {
      switch_ = PathSwitchState::kNone;
    }
    return AckResult::ValueOutOfRange;
  }
  if (m.when == p::PathSwitch::SegmentEnd) {
    // The latest command wins: a pending switch is replaced, an AT_ONCE one cancels it, and
    // a SEGMENT_END to the path being flown cancels it and changes nothing else (so a
    // repeated command, whose first copy switched already, does not switch twice).
    const bool flown =
        m.path_id == path_id_ && !(m.path_id == path_id::kUploaded && slot_restored_);
    switch_ = flown ? PathSwitchState::kNone : PathSwitchState::kPending;
    switch_path_id_ = m.path_id;
    // The mission's segment of the guidance's own index: right after an AT_ONCE switch the
    // telemetry still shows the old path's.
    switch_from_segment_ = flown_window().mission_segment(autopilot_.guidance_segment_index());
    return AckResult::Accepted;
  }
  switch_ = PathSwitchState::kNone;
  return switch_path(m.path_id) ? AckResult::Accepted : AckResult::ValueOutOfRange;
}

bool Node::switch_path(std::uint8_t id) {
  if (autopilot_.switch_path(pending_window().pieces()) != core::AutopilotError::kOk) {
    return false;
  }
  fly_pending(id);
  path_id_ = id;
  slot_restored_ = false;
  monitor_.path_switched();  // a new approach: the tracking monitors are armed again
  fly_mission_speed();
  return true;
}

void Node::reselect_uploaded() {
  slot_restored_ = false;
  if (path_id_ != path_id::kUploaded) {
    return;
  }
  path_id_ = path_id::kNone;
  if (select_path(path_id::kUploaded)) {
    path_id_ = path_id::kUploaded;
    fly_mission_speed();
  }
}

bool Node::load(MissionWindow& window, std::uint8_t id) {
  const PathSource source = paths_.find(id);
  const WindowResult result =
      source.mission.empty()
          ? window.start_local(source.local, real_of(params_.autopilot.corner_radius_m), origin_)
          : window.start(source.mission, real_of(params_.autopilot.corner_radius_m), origin_);
  return result == WindowResult::kOk;
}

void Node::fly_pending(std::uint8_t id) {
  flown_ = 1 - flown_;
  pending_window().clear();
  paths_.pin_upload(id == path_id::kUploaded);
}

bool Node::select_path(std::uint8_t id) {
  MissionWindow& next = pending_window();
  if (!load(next, id) || autopilot_.set_path(next.pieces()) != core::AutopilotError::kOk) {
    next.clear();
    return false;
  }
  fly_pending(id);
  return true;
}

void Node::follow_origin(const hal::NavReading& reading) {
  if (!reading.complete() || (reading.valid & hal::nav_part::kOrigin) == 0) {
    return;
  }
  const GridOrigin origin{reading.origin_north_km, reading.origin_east_km};
  if (origin == origin_) {
    return;
  }
  origin_ = origin;
  if (!pending_window().empty()) {
    std::int32_t north_m = 0;
    std::int32_t east_m = 0;
    (void)pending_window().move_origin(origin, north_m, east_m);  // the core has not got it
  }
  move_origin(flown_window(), autopilot_, origin);
}

void Node::step_window(core::AutopilotTelemetry& t) {
  // Refused, the window's rounding and the core's would disagree on a piece (the same code
  // on the same floats): a programming error; the old window flies on.
  const bool followed = follow_window(flown_window(), autopilot_, t, progress_);
  // The mission check refuses what no window can fly, so this is a programming error; and
  // the vehicle must not fly on past a window's end: up it comes.
  AUV_EXPECTS(followed);
  if (!followed) {
    enter_abort(AbortReason::MissionWindow);
  }
}

void Node::fly_mission_speed() {
  // The uploaded mission says at what speed to fly it: selecting it, or storing a new one
  // while it is selected, sets parameter 2 to that speed. A CMD_PARAM 2 after that still
  // sets the speed, until the mission is selected or replaced again.
  const float speed_mps = paths_.upload_speed_mps();
  if (path_id_ != path_id::kUploaded || !p::float_less(0.0f, speed_mps) ||
      p::float_equal(speed_mps, params_.autopilot.surge_ref_mps)) {
    return;
  }
  NodeParameters next = params_;
  next.autopilot.surge_ref_mps = speed_mps;
  // The mission check held the speed to 0.5-2.5 m/s, inside parameter 2's (0, 3]: this
  // configuration is the current one with another valid speed. In flight only the speed
  // changes (a new configuration would reset the laws).
  if (mode_ == NodeMode::Run) {
    const bool applied = autopilot_.set_surge_ref(real_of(speed_mps)) == core::AutopilotError::kOk;
    AUV_EXPECTS(applied);
    if (applied) {
      params_ = next;
    }
    return;
  }
  const bool applied = apply_configuration(next);
  AUV_EXPECTS(applied);
}

void Node::on_param(const p::CmdParam& m, std::uint8_t counter) {
  AckResult result = AckResult::RejectedInMode;
  if (mode_ == NodeMode::Idle) {
    NodeParameters next = params_;
    result = set_parameter(next, m.param_id, m.value);
    if (result == AckResult::Accepted && !apply_configuration(next)) {
      result = AckResult::ValueOutOfRange;
    }
  }
  ack(result, CommandKind::Param, counter, m.param_id, parameter_value(params_, m.param_id));
}

void Node::take_mission() {
  if (!mission_link_.mission_changed()) {
    return;
  }
  mission_link_.clear_mission_changed();
  // The link stores only in IDLE or RUN and only what converts (mission_check.hpp).
  const bool stored = paths_.store_upload(mission_link_.mission());
  if (stored && mode_ == NodeMode::Run && path_id_ == path_id::kUploaded) {
    slot_restored_ = true;  // the flown copy of path 255 is no longer what the slot holds
  }
  if (stored && switch_path_id_ == path_id::kUploaded && switch_ != PathSwitchState::kNone) {
    // A pending switch flies what was commanded and acknowledged, not a mission stored
    // since (the upload is not sealed): it is cancelled, the operator commands again.
    switch_ = PathSwitchState::kNone;
  }
  if (mode_ == NodeMode::Idle) {
    // The selected path changed under the autopilot: select it again (or lose it).
    if (stored) {
      reselect_uploaded();
    } else if (path_id_ == path_id::kUploaded) {
      path_id_ = path_id::kNone;
    }
  }
}

core::ActuatorCommand Node::run_tick(const hal::NavReading& reading, NavHealth health,
                                     hal::Micros node_time_us) {
  if (health == NavHealth::kLost) {
    mode_ = NodeMode::Failsafe;
    return core::failsafe_command(real_of(params_.failsafe_stern_rise_rad));
  }
  if (health == NavHealth::kHolding) {
    return command_;  // a reading is late: hold, the watchdog decides when that ends
  }
  core::NavSample sample = to_core(reading.sample);
  sample.time_s = seconds_of<core::Real>(node_time_us);
  if (switch_ == PathSwitchState::kDue) {
    // The last step left the segment: this one flies the new path (the switch between two
    // steps, as an AT_ONCE one, so that the monitors see the new path's progress next).
    // The path was checked when commanded, a new upload cancels a switch to 255, and the
    // parameters cannot change in RUN: the autopilot has no reason left to refuse it.
    switch_ = PathSwitchState::kNone;
    const bool switched = switch_path(switch_path_id_);
    AUV_EXPECTS(switched);
  }
  autopilot_out_ = autopilot_.step(sample);
  core::AutopilotTelemetry& flown = autopilot_out_.telemetry;
  step_window(flown);
  if (switch_ == PathSwitchState::kPending &&
      (flown.segment_index != switch_from_segment_ || flown.complete)) {
    switch_ = PathSwitchState::kDue;
    flown.complete = false;  // the path does not end here: it goes on on the new one
  }
  const core::ShapedCommand shaped = output_stage_.shape(autopilot_out_.command, period_s_);
  const core::AutopilotTelemetry& t = autopilot_out_.telemetry;
  limited_ = shaped.rudder_limited || shaped.stern_limited || shaped.rpm_limited ||
             t.rudder_saturated || t.stern_saturated || t.thrust_saturated;
  return shaped.command;
}

void Node::tick(const TickTime& time) {
  mission_link_.service(clock_.now_us());  // its timeouts, and what the bus could not take
  const hal::NavReading reading = navigation_.take();
  follow_origin(reading);
  const NavStatus nav =
      watchdog_.update(time.node_time_us, reading.complete(), reading.sample.valid);
  limited_ = false;
  if (mode_ != NodeMode::Boot) {
    core::ActuatorCommand out = kNeutral;
    switch (mode_) {
      case NodeMode::Run:
        out = run_tick(reading, nav.health, time.node_time_us);
        break;
      case NodeMode::Failsafe:
        out = core::failsafe_command(real_of(params_.failsafe_stern_rise_rad));
        break;
      case NodeMode::Abort:
        out = abort_tick(reading, nav);
        break;
      case NodeMode::Boot:
      case NodeMode::Idle:
        break;
    }
    if (mode_ == NodeMode::Run || mode_ == NodeMode::Failsafe) {
      supervise(reading, nav, time.node_time_us);
      if (mode_ == NodeMode::Abort) {
        out = abort_tick(reading, nav);  // the way up starts on the tick that tripped
      }
    }
    if (mode_ != NodeMode::Run) {
      output_stage_.reset(out);  // RUN's next command slews from what the actuators got
    }
    command_ = out;
    (void)actuators_.write(to_hal(out));  // kLater: in the backlog; kError: counted, tx-failed bit
    limited_ = limited_ || actuators_.last_saturated();
  }
  send_outputs(time, nav);
}

void Node::supervise(const hal::NavReading& reading, const NavStatus& nav,
                     hal::Micros node_time_us) {
  if (!run_clock_started_) {
    run_clock_started_ = true;
    run_started_us_ = node_time_us;
  }
  if (mode_ != NodeMode::Failsafe) {
    in_failsafe_ = false;
  } else if (!in_failsafe_) {
    in_failsafe_ = true;
    failsafe_since_us_ = node_time_us;
  }
  MonitorInputs in;
  in.run_time_s = seconds_of<core::LargeReal>(node_time_us - run_started_us_);
  in.navigation_lost_s =
      in_failsafe_ ? seconds_of<core::LargeReal>(node_time_us - failsafe_since_us_) : core::RL(0);
  // The reading the autopilot just stepped on, and its errors to the path.
  in.navigation = mode_ == NodeMode::Run && nav.health == NavHealth::kFresh;
  if (in.navigation) {
    const hal::NavSample& n = reading.sample;
    const core::AutopilotTelemetry& t = autopilot_out_.telemetry;
    using Large = core::LargeReal;
    in.cross_track_m = t.cross_track_m;
    in.progress_m = progress_.monitor_m;
    in.depth_m = real_of(n.depth_m);
    // The operating box is in mission coordinates.
    in.north_m = real_of<Large>(n.north_m) + kilometres_as_metres<Large>(origin_.north_km);
    in.east_m = real_of<Large>(n.east_m) + kilometres_as_metres<Large>(origin_.east_km);
    in.roll_rad = real_of(n.roll_rad);
    in.pitch_rad = real_of(n.pitch_rad);
  }
  const AbortReason reason = monitor_.update(in);
  if (reason != AbortReason::None) {
    enter_abort(reason);
  }
}

void Node::enter_abort(AbortReason reason) {
  if (mode_ == NodeMode::Abort) {
    return;  // the first reason stands
  }
  mode_ = NodeMode::Abort;
  abort_reason_ = reason;
  ascent_.reset();
}

core::ActuatorCommand Node::abort_tick(const hal::NavReading& reading, const NavStatus& nav) {
  const core::ActuatorCommand out = ascent_command(reading, nav);
  ascent_phase_ = ascent_.at_surface() || ascent_.timer_expired() ? p::AscentPhase::Surface
                  : nav.health == NavHealth::kFresh               ? p::AscentPhase::Controlled
                                                                  : p::AscentPhase::OpenLoop;
  return out;
}

core::ActuatorCommand Node::ascent_command(const hal::NavReading& reading, const NavStatus& nav) {
  if (nav.health == NavHealth::kFresh) {
    const hal::NavSample& n = reading.sample;
    core::AscentInputs in;
    in.depth_m = real_of(n.depth_m);
    in.pitch_rad = real_of(n.pitch_rad);
    in.yaw_rad = real_of(n.yaw_rad);
    in.pitch_rate_rps = real_of(n.pitch_rate_rps);
    in.yaw_rate_rps = real_of(n.yaw_rate_rps);
    return ascent_.with_navigation(in);
  }
  return ascent_.without_navigation(period_s_);
}

std::uint8_t Node::fault_bits(const NavStatus& nav) const {
  namespace f = p::fault;
  std::uint8_t bits = 0;
  const auto set = [&bits](bool condition, std::uint8_t bit) {
    if (condition) {
      bits = static_cast<std::uint8_t>(bits | bit);
    }
  };
  set(nav.stale, f::kNavStale);
  set(nav.invalid, f::kNavInvalid);
  set(checker_.counters().rejected() != rejected_at_status_, f::kRxErrors);
  set(stats_.overruns != overruns_at_status_, f::kOverrun);
  set(bus_.counters().bus_off, f::kBusOff);
  set(sender_.dropped() != dropped_at_status_, f::kTxFailed);
  set(limited_, f::kActuatorLimit);
  set(mode_ == NodeMode::Failsafe || mode_ == NodeMode::Abort, f::kFailsafe);
  return bits;
}

void Node::send_outputs(const TickTime& time, const NavStatus& nav) {
  if (mode_ != NodeMode::Boot) {
    const TelemetryFrames f = telemetry_frames(autopilot_out_.telemetry, progress_.wire_m);
    (void)sender_.send(f.tracking);
    (void)sender_.send(f.adaptive);
    (void)sender_.send(f.steering);
    (void)sender_.send(f.guidance);
    (void)sender_.send(f.heading);
    (void)sender_.send(f.control);
    if (time.index % kRxErrorsEveryTicks == 0) {
      const p::RxReport r = p::rx_report(checker_.counters());
      (void)sender_.send(r.errors);
      (void)sender_.send(r.content);
      (void)sender_.send(r.sequence);
      (void)sender_.send(health_report(mission_link_.counters(), contract::violation_count()));
      (void)sender_.send(auth_report(mission_link_.counters()));
    }
  }
  if (mode_ == NodeMode::Abort) {
    p::NodeAbort abort;
    abort.reason = abort_reason_;
    abort.ascent = ascent_phase_;
    (void)sender_.send(abort);
  }
  // The cycle ends here: everything but the status itself is on its way.
  stats_.record(clock_.now_us() - time.started_us);
  fault_bits_ = fault_bits(nav);
  p::NodeStatus status;
  status.mode = mode_;
  status.fault_bits = fault_bits_;
  status.cycle_time_us = stats_.last_us;
  status.max_cycle_time_us = stats_.max_us;
  status.overruns = stats_.overruns;
  (void)sender_.send(status);  // values above 16 / 8 bits saturate, as documented
  seal_outputs();
  rejected_at_status_ = checker_.counters().rejected();
  overruns_at_status_ = stats_.overruns;
  dropped_at_status_ = sender_.dropped();
}

// Parameter 3's range (node_parameters.hpp, compiled in float) is this build's core's too.
static_assert(real_of(kLookaheadFactorMin) == core::guidance::kLookaheadFactorMin &&
              real_of(kLookaheadFactorMax) == core::guidance::kLookaheadFactorMax);

}  // namespace auv::node::inline AUV_CORE_VARIANT
