// The fixed-point side of the boundary: records -> fixed-point structs -> Autopilot -> records.
// Compiled with AUV_CORE_FIXED only (firmware/core/CMakeLists.txt).
#include "firmware/core/fixed/fixed_core_bridge.hpp"

#include <array>
#include <new>
#include <type_traits>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/fixed/q_convert.hpp"

#if !defined(AUV_CORE_FIXED)
#error "fixed_core_bridge.cpp is the fixed-point side: compile it with AUV_CORE_FIXED"
#endif

namespace auv::core::boundary {

namespace {

static_assert(sizeof(Autopilot) <= kFixedAutopilotBytes && alignof(Autopilot) <= 8,
              "kFixedAutopilotBytes is too small for the fixed-point Autopilot");
static_assert(std::is_trivially_destructible_v<Autopilot>, "the storage is never destroyed");
static_assert(count_fields<NavSample>([](auto& s, auto&& f) { visit_nav(s, f); }) == kNavValues);
static_assert(count_fields<guidance::PathSegment>([](auto& s, auto&& f) { visit_segment(s, f); }) ==
              kSegmentValues);
static_assert(count_fields<AutopilotOutput>([](auto& s, auto&& f) { visit_output(s, f); }) ==
              kOutputValues);

Autopilot& autopilot(FixedAutopilotStorage& storage) {
  return *std::launder(reinterpret_cast<Autopilot*>(storage.bytes));
}
const Autopilot& autopilot(const FixedAutopilotStorage& storage) {
  return *std::launder(reinterpret_cast<const Autopilot*>(storage.bytes));
}

Real real(float v) {
  return fixed::from_float<Real>(v);
}

}  // namespace

void fixed_construct(FixedAutopilotStorage& storage) {
  // Placement new into the caller's storage: it constructs, it allocates nothing (the
  // image checks fail the build if operator new is linked).
  new (storage.bytes) Autopilot();
}

std::uint8_t fixed_configure(FixedAutopilotStorage& storage, const AutopilotSetup& setup) {
  return static_cast<std::uint8_t>(autopilot(storage).configure(make_autopilot_config(setup)));
}

namespace {

/// The records as the fixed-point core's segments, in `path`; false when too many.
bool to_segments(std::span<const Segment> segments,
                 std::array<guidance::PathSegment, guidance::kMaxPathSegments>& path) {
  if (segments.size() > path.size()) {
    return false;
  }
  for (std::size_t i = 0; i < segments.size(); ++i) {
    guidance::PathSegment& p = path[i];
    p.kind = static_cast<guidance::SegmentKind>(segments[i].kind);
    p.arc.direction = static_cast<guidance::TurnDirection>(segments[i].direction);
    std::size_t k = 0;
    visit_segment(p, [&](Real& v) { v = real(segments[i].values[k++]); });
  }
  return true;
}

}  // namespace

/// call(path) on the records as the fixed-point core's segments; kBadPath when too many.
template <class Call>
std::uint8_t on_path(std::span<const Segment> segments, Call&& call) {
  std::array<guidance::PathSegment, guidance::kMaxPathSegments> path{};
  if (!to_segments(segments, path)) {
    return static_cast<std::uint8_t>(AutopilotError::kBadPath);
  }
  return static_cast<std::uint8_t>(
      call(std::span<const guidance::PathSegment>(path.data(), segments.size())));
}

std::uint8_t fixed_set_path(FixedAutopilotStorage& storage, std::span<const Segment> segments) {
  return on_path(segments, [&](auto path) { return autopilot(storage).set_path(path); });
}

std::uint8_t fixed_continue_path(FixedAutopilotStorage& storage, std::span<const Segment> segments,
                                 float& dropped_progress_m) {
  return on_path(segments, [&](auto path) {
    Real dropped = R(0);
    const AutopilotError error = autopilot(storage).continue_path(path, dropped);
    dropped_progress_m = fixed::to_float(dropped);
    return error;
  });
}

void fixed_shift_origin(FixedAutopilotStorage& storage, std::int32_t north_m, std::int32_t east_m) {
  autopilot(storage).shift_origin(north_m, east_m);
}

std::uint8_t fixed_switch_path(FixedAutopilotStorage& storage, std::span<const Segment> segments) {
  return on_path(segments, [&](auto path) { return autopilot(storage).switch_path(path); });
}

std::uint8_t fixed_check_path(const FixedAutopilotStorage& storage,
                              std::span<const Segment> segments) {
  return on_path(segments, [&](auto path) { return autopilot(storage).check_path(path); });
}

std::uint8_t fixed_set_surge_ref(FixedAutopilotStorage& storage, float surge_ref_mps) {
  return static_cast<std::uint8_t>(autopilot(storage).set_surge_ref(real(surge_ref_mps)));
}

static_assert(guidance::kMaxPathSegments <= 255, "a segment index is a byte at the boundary");

std::uint8_t fixed_segment_index(const FixedAutopilotStorage& storage) {
  return static_cast<std::uint8_t>(autopilot(storage).guidance().last_output().segment_index);
}

void fixed_step(FixedAutopilotStorage& storage, const Nav& nav, Output& out) {
  NavSample sample;
  std::size_t k = 0;
  visit_nav(sample, [&](Real& v) { v = real(nav.values[k++]); });
  sample.valid = nav.valid;
  AutopilotOutput result = autopilot(storage).step(sample);
  k = 0;
  visit_output(result, [&](Real& v) { out.values[k++] = fixed::to_float(v); });
  k = 0;
  visit_output_flags(result, [&](bool& v) { out.flags[k++] = v; });
  out.segment_index = result.telemetry.segment_index;
  out.status = static_cast<std::uint8_t>(result.status);
}

void fixed_reset(FixedAutopilotStorage& storage) {
  autopilot(storage).reset();
}

void fixed_reset_from(FixedAutopilotStorage& storage, const std::array<float, 4>& command) {
  const ActuatorCommand current{real(command[0]), real(command[1]), real(command[2]),
                                real(command[3])};
  autopilot(storage).reset(current);
}

bool fixed_ready(const FixedAutopilotStorage& storage) {
  return autopilot(storage).ready();
}

}  // namespace auv::core::boundary
