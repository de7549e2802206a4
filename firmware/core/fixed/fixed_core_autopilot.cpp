// The float side of the boundary: float structs <-> records.
#include "firmware/core/fixed/fixed_core_autopilot.hpp"

#include <cmath>
#include <cstddef>

namespace auv::core::inline AUV_CORE_VARIANT {

namespace {

// A field added to one of these structs must be added to boundary.hpp as well.
static_assert(sizeof(NavSample) == 16 * 4 + 4, "NavSample changed: update boundary.hpp");
static_assert(sizeof(guidance::PathSegment) == 60, "PathSegment changed: update boundary.hpp");
static_assert(sizeof(AutopilotOutput) == 108, "AutopilotOutput changed: update boundary.hpp");

}  // namespace

FixedCoreAutopilot::FixedCoreAutopilot() {
  boundary::fixed_construct(storage_);
}

AutopilotError FixedCoreAutopilot::configure(const AutopilotSetup& setup) {
  return static_cast<AutopilotError>(boundary::fixed_configure(storage_, setup));
}

namespace {

using SegmentRecords = std::array<boundary::Segment, guidance::kMaxPathSegments>;

/// The segments as the bridge's records; false when too many.
bool to_records(std::span<const guidance::PathSegment> segments, SegmentRecords& records) {
  if (segments.size() > records.size()) {
    return false;
  }
  for (std::size_t i = 0; i < segments.size(); ++i) {
    guidance::PathSegment s = segments[i];
    records[i].kind = static_cast<std::uint8_t>(s.kind);
    records[i].direction = static_cast<std::uint8_t>(s.arc.direction);
    std::size_t k = 0;
    boundary::visit_segment(s, [&](Real& v) { records[i].values[k++] = v; });
  }
  return true;
}

/// call(records) on the segments as the bridge's records; kBadPath when too many.
template <class Call>
AutopilotError on_records(std::span<const guidance::PathSegment> segments, Call&& call) {
  SegmentRecords records{};
  if (!to_records(segments, records)) {
    return AutopilotError::kBadPath;
  }
  return static_cast<AutopilotError>(
      call(std::span<const boundary::Segment>(records.data(), segments.size())));
}

}  // namespace

AutopilotError FixedCoreAutopilot::set_path(std::span<const guidance::PathSegment> segments) {
  return on_records(segments,
                    [this](auto records) { return boundary::fixed_set_path(storage_, records); });
}

AutopilotError FixedCoreAutopilot::continue_path(std::span<const guidance::PathSegment> segments,
                                                 Real& dropped_progress_m) {
  return on_records(segments, [&](auto records) {
    return boundary::fixed_continue_path(storage_, records, dropped_progress_m);
  });
}

void FixedCoreAutopilot::shift_origin(std::int32_t north_m, std::int32_t east_m) {
  boundary::fixed_shift_origin(storage_, north_m, east_m);
}

AutopilotError FixedCoreAutopilot::switch_path(std::span<const guidance::PathSegment> segments) {
  return on_records(
      segments, [this](auto records) { return boundary::fixed_switch_path(storage_, records); });
}

AutopilotError FixedCoreAutopilot::check_path(
    std::span<const guidance::PathSegment> segments) const {
  return on_records(segments,
                    [this](auto records) { return boundary::fixed_check_path(storage_, records); });
}

AutopilotError FixedCoreAutopilot::set_surge_ref(Real surge_ref_mps) {
  return static_cast<AutopilotError>(boundary::fixed_set_surge_ref(storage_, surge_ref_mps));
}

std::size_t FixedCoreAutopilot::guidance_segment_index() const {
  return boundary::fixed_segment_index(storage_);
}

AutopilotOutput FixedCoreAutopilot::step(const NavSample& nav) {
  boundary::Nav record;
  NavSample copy = nav;
  bool finite = true;
  std::size_t k = 0;
  boundary::visit_nav(copy, [&](Real& v) {
    finite = finite && std::isfinite(v);
    record.values[k++] = v;
  });
  record.valid = nav.valid && finite;
  boundary::Output out;
  boundary::fixed_step(storage_, record, out);
  AutopilotOutput result;
  k = 0;
  boundary::visit_output(result, [&](Real& v) { v = out.values[k++]; });
  k = 0;
  boundary::visit_output_flags(result, [&](bool& v) { v = out.flags[k++]; });
  result.telemetry.segment_index = out.segment_index;
  result.status = static_cast<AutopilotStatus>(out.status);
  return result;
}

void FixedCoreAutopilot::reset() {
  boundary::fixed_reset(storage_);
}

void FixedCoreAutopilot::reset(const ActuatorCommand& current) {
  boundary::fixed_reset_from(
      storage_, {current.rpm_port, current.rpm_stbd, current.rudder_rad, current.stern_rad});
}

bool FixedCoreAutopilot::ready() const {
  return boundary::fixed_ready(storage_);
}

}  // namespace auv::core::inline AUV_CORE_VARIANT
