// Parameter bounds and the configuration they make; the path store and built-in ids.
#include <cstdint>
#include <vector>

#include "firmware/core/autopilot/autopilot_config.hpp"
#include "firmware/core/guidance/paper_mission.hpp"
#include "firmware/node/node_parameters.hpp"
#include "firmware/node/path_store.hpp"
#include "firmware/protocol/mission_wire.hpp"
#include "tests/support/real_value.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

#include <cmath>

using namespace auv;
using namespace auv::node;
using p = protocol::AckResult;
namespace g = core::guidance;

TEST_GROUP(Parameters) {
  NodeParameters params;
};

TEST(Parameters, ChoicesAreExactlyOneOfTheirValues) {
  using core::guidance::GuidanceLaw;
  CHECK_TRUE(set_parameter(params, param::kGuidanceLaw, 1.0f) == p::Accepted);
  CHECK_TRUE(params.autopilot.guidance_law == GuidanceLaw::kIlos);
  CHECK_TRUE(set_parameter(params, param::kGuidanceLaw, 0.999f) == p::ValueOutOfRange);
  CHECK_TRUE(params.autopilot.guidance_law == GuidanceLaw::kIlos);
  CHECK_TRUE(set_parameter(params, param::kGuidanceLaw, 2.0f) == p::Accepted);
  CHECK_TRUE(params.autopilot.guidance_law == GuidanceLaw::kAlos);
  CHECK_TRUE(set_parameter(params, param::kGuidanceLaw, 3.0f) == p::ValueOutOfRange);
  CHECK_TRUE(set_parameter(params, param::kGuidanceLaw, 1.5f) == p::ValueOutOfRange);
  CHECK_TRUE(params.autopilot.guidance_law == GuidanceLaw::kAlos);
  CHECK_TRUE(set_parameter(params, param::kPropeller, 2.0f) == p::ValueOutOfRange);
}

TEST(Parameters, RangesAreEnforcedAndNothingChangesOnRefusal) {
  CHECK_TRUE(set_parameter(params, param::kSurgeRef, 0.0f) == p::ValueOutOfRange);
  CHECK_TRUE(set_parameter(params, param::kSurgeRef, 3.5f) == p::ValueOutOfRange);
  CHECK_TRUE(set_parameter(params, param::kLookaheadFactor, 1.9f) == p::ValueOutOfRange);
  CHECK_TRUE(set_parameter(params, param::kFailsafeSternRise, -0.1f) == p::ValueOutOfRange);
  CHECK_TRUE(set_parameter(params, param::kCornerRadius, 5.0f) == p::ValueOutOfRange);
  CHECK_TRUE(set_parameter(params, param::kCornerRadius, 201.0f) == p::ValueOutOfRange);
  CHECK_TRUE(set_parameter(params, param::kTurnPreview, -0.5f) == p::ValueOutOfRange);
  CHECK_TRUE(set_parameter(params, param::kTurnPreview, 10.5f) == p::ValueOutOfRange);
  DOUBLES_EQUAL(1.8, params.autopilot.surge_ref_mps, 1e-6);
  CHECK_TRUE(set_parameter(params, param::kLookaheadFactor, 5.0f) == p::Accepted);
  DOUBLES_EQUAL(5.0, parameter_value(params, param::kLookaheadFactor), 0.0);
  CHECK_TRUE(set_parameter(params, param::kCount, 1.0f) == p::UnknownId);
}

TEST(Parameters, EveryParameterReadsBackWhatWasSet) {
  const float values[param::kCount] = {
      1.0f,  0.0f, 1.25f, 3.0f,    2.0f,   1.0f,    0.1f,   20.0f, 2.5f, 90.0f,   12.5f, 30.0f,
      45.0f, 5.0f, 80.0f, -500.0f, 500.0f, -400.0f, 400.0f, 0.5f,  0.6f, 3600.0f, 20.0f};
  for (std::uint8_t id = 0; id < param::kCount; ++id) {
    CHECK_TRUE(set_parameter(params, id, values[id]) == p::Accepted);
    DOUBLES_EQUAL(values[id], parameter_value(params, id), 0.0);
  }
}

TEST(Parameters, TheMonitorsLimitsAreParametersCheckedOneByOne) {
  CHECK_TRUE(set_parameter(params, param::kCrossTrackLimit, 40.0f) == p::Accepted);
  DOUBLES_EQUAL(40.0, params.monitors.cross_track_limit_m, 0.0);
  CHECK_TRUE(set_parameter(params, param::kMaxDepth, -1.0f) == p::ValueOutOfRange);
  CHECK_TRUE(set_parameter(params, param::kNavigationLostTime, std::nanf("")) ==
             p::ValueOutOfRange);
  CHECK_TRUE(set_parameter(params, param::kBoxNorthMax, 1000001.0f) == p::ValueOutOfRange);
  CHECK_TRUE(set_parameter(params, param::kBoxNorthMax, 1000000.0f) == p::Accepted);
  CHECK_TRUE(set_parameter(params, param::kBoxNorthMax, 0.0f) == p::Accepted);
  DOUBLES_EQUAL(120.0, params.monitors.max_depth_m, 0.0);
  // A box edge before the other: accepted, and the box stays off until min < max.
  CHECK_TRUE(set_parameter(params, param::kBoxNorthMin, 100.0f) == p::Accepted);
  CHECK_TRUE(set_parameter(params, param::kBoxNorthMax, 200.0f) == p::Accepted);
  DOUBLES_EQUAL(100.0, parameter_value(params, param::kBoxNorthMin), 0.0);
  DOUBLES_EQUAL(200.0, parameter_value(params, param::kBoxNorthMax), 0.0);
}

TEST(Parameters, TheConfigurationFollowsTheParameters) {
  params.autopilot.controller = core::ControllerKind::kBaseline;
  params.autopilot.surge_ref_mps = 1.5f;
  params.autopilot.lookahead_factor = 3.0f;
  params.autopilot.guidance_law = core::guidance::GuidanceLaw::kIlos;
  params.autopilot.stock_propellers = true;
  const core::AutopilotConfig c = core::make_autopilot_config(params.autopilot);
  CHECK_TRUE(c.controller == core::ControllerKind::kBaseline);
  DOUBLES_EQUAL(1.5, auv::test::value(c.surge_ref_mps), 0.0);
  DOUBLES_EQUAL(3.0, auv::test::value(c.guidance.los.lookahead_factor), 0.0);
  CHECK_TRUE(c.guidance.los.integral_enabled);
  CHECK_FALSE(c.guidance.adaptive_los);
  params.autopilot.guidance_law = core::guidance::GuidanceLaw::kAlos;
  CHECK_TRUE(core::make_autopilot_config(params.autopilot).guidance.adaptive_los);
  CHECK_FALSE(core::make_autopilot_config(params.autopilot).guidance.los.integral_enabled);
  DOUBLES_EQUAL(1500.0, auv::test::value(c.limits.rpm_limit), 0.0);
  DOUBLES_EQUAL(auv::test::value(c.propellers.rpm_max), auv::test::value(c.limits.rpm_limit), 0.0);
}

TEST_GROUP(PathStore) {
  PathStore store;
};

TEST(PathStore, ThePaperSpiralIsBuiltIn) {
  const PathSource spiral = store.find(path_id::kPaperSpiral);
  LONGS_EQUAL(1, spiral.local.size());
  CHECK_TRUE(spiral.mission.empty());
  const g::SegmentResult made = g::make_paper_spiral();
  LONGS_EQUAL(path_id::kPaperSpiral, builtin_path_id({&made.segment, 1}));
  CHECK_TRUE(store.find(path_id::kNone).empty());
  CHECK_TRUE(store.find(2).empty());
}

TEST(PathStore, OtherPathsAreNotBuiltIn) {
  g::SegmentResult changed = g::make_paper_spiral();
  changed.segment.arc.radius_m += auv::test::real(0.001);
  LONGS_EQUAL(path_id::kNone, builtin_path_id({&changed.segment, 1}));
  const g::SegmentResult line = g::make_line({auv::core::R(0), auv::core::R(0), auv::core::R(5)},
                                             {auv::core::R(50), auv::core::R(0), auv::core::R(5)});
  LONGS_EQUAL(path_id::kNone, builtin_path_id({&line.segment, 1}));
}

namespace {

/// A mission of one line north from (north_m, 0), as an upload's bytes.
std::vector<std::uint8_t> one_line(double north_m, double length_m) {
  protocol::mission::WireMission m;
  m.speed_mmps = 1500;
  m.max_depth_cm = 5000;
  m.count = 1;
  auto& s = m.segments[0];
  s.north0_cm = static_cast<std::int32_t>(north_m * 100.0);
  s.north1_cm = static_cast<std::int32_t>((north_m + length_m) * 100.0);
  s.down0_cm = s.down1_cm = 500;
  std::vector<std::uint8_t> bytes(protocol::mission::kMaxMissionBytes);
  bytes.resize(protocol::mission::encode(m, bytes));
  return bytes;
}

bool store_bytes(PathStore& store, const std::vector<std::uint8_t>& bytes) {
  protocol::mission::MissionView view;
  CHECK(protocol::mission::MissionView::parse(bytes, view).result ==
        protocol::mission::MissionResult::kOk);
  return store.store_upload(view);
}

}  // namespace

TEST(PathStore, TheUploadSlotTakesMissionsThatConvertAndNotOthers) {
  CHECK_TRUE(store_bytes(store, one_line(900000.0, 50.0)));  // 900 km out: carried
  const PathSource stored = store.find(path_id::kUploaded);
  LONGS_EQUAL(1, stored.mission.size());
  LONGS_EQUAL(90000000, stored.mission[0].north0_cm);
  DOUBLES_EQUAL(1.5, store.upload_speed_mps(), 0.0);
  CHECK_FALSE(store_bytes(store, one_line(0.0, 0.0)));  // no length
  CHECK_TRUE(store.find(path_id::kUploaded).empty());
  DOUBLES_EQUAL(0.0, store.upload_speed_mps(), 0.0);
}

TEST(PathStore, AMissionUploadedInFlightNeverOverwritesTheOneFlown) {
  CHECK_TRUE(store_bytes(store, one_line(0.0, 50.0)));
  const PathSource flown = store.find(path_id::kUploaded);
  store.pin_upload(true);
  CHECK_TRUE(store_bytes(store, one_line(100.0, 50.0)));
  CHECK_TRUE(store_bytes(store, one_line(200.0, 50.0)));  // the unpinned slot again
  LONGS_EQUAL(0, flown.mission[0].north0_cm);
  LONGS_EQUAL(20000, store.find(path_id::kUploaded).mission[0].north0_cm);
  store.pin_upload(true);  // the switch to it: the first slot is free again
  const PathSource switched = store.find(path_id::kUploaded);
  CHECK_TRUE(store_bytes(store, one_line(300.0, 50.0)));
  LONGS_EQUAL(30000, store.find(path_id::kUploaded).mission[0].north0_cm);
  LONGS_EQUAL(20000, switched.mission[0].north0_cm);
  CHECK_TRUE(flown.mission.data() != switched.mission.data());
}
