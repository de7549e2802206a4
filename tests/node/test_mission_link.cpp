// The node's mission transfer, end to end on the loopback bus: an operator (ISO-TP sender
// and receiver of its own) uploads the lawnmower; the ack carries the CRC of the upload, the
// read-back is the upload's bytes, and CMD_PATH 255 flies it. Bad uploads (CRC, gap, too
// many segments, a transfer interrupted by another, one in RUN) are refused with their
// reason and leave the stored mission as it was.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "firmware/contract/contract.hpp"
#include "firmware/node/mission_link.hpp"
#include "firmware/protocol/crc32_ieee.hpp"
#include "firmware/protocol/isotp_receiver.hpp"
#include "firmware/protocol/isotp_sender.hpp"
#include "firmware/protocol/key_change_wire.hpp"
#include "firmware/protocol/mission_wire.hpp"
#include "firmware/protocol/transfer_auth.hpp"
#include "tests/node/node_bench.hpp"
#include "tests/support/bus_key.hpp"
#include "tests/support/failing_freshness_store.hpp"
#include "tests/support/real_value.hpp"

using namespace auv::node;
using namespace auv::node::test;
namespace m = auv::protocol::mission;
namespace isotp = auv::protocol::isotp;

namespace {

std::int32_t cm(double metres) {
  return static_cast<std::int32_t>(std::lround(metres * 100.0));
}

m::WireSegment line(double n0, double e0, double n1, double e1, double depth) {
  m::WireSegment s;
  s.kind = m::SegmentKind::kLine;
  s.north0_cm = cm(n0), s.east0_cm = cm(e0), s.down0_cm = cm(depth);
  s.north1_cm = cm(n1), s.east1_cm = cm(e1), s.down1_cm = cm(depth);
  return s;
}

m::WireSegment half_circle(double cn, double ce, bool clockwise, double depth) {
  m::WireSegment s;
  s.kind = clockwise ? m::SegmentKind::kArcClockwise : m::SegmentKind::kArcCounterClockwise;
  s.centre_north_cm = cm(cn), s.centre_east_cm = cm(ce);
  s.radius_cm = 2500;
  s.start_bearing_urad = static_cast<std::int32_t>(std::lround(1.5 * 3.14159265358979 * 1e6));
  s.sweep_urad = static_cast<std::uint32_t>(std::lround(3.14159265358979 * 1e6));
  s.start_down_cm = cm(depth);
  return s;
}

/// A mission at 1.8 m/s, 50 m deep at most, of these segments.
m::WireMission mission_of(std::uint16_t id, std::initializer_list<m::WireSegment> segments) {
  m::WireMission w;
  w.id = id;
  w.speed_mmps = 1800;
  w.max_depth_cm = 5000;
  for (const m::WireSegment& s : segments) {
    w.segments[w.count++] = s;
  }
  return w;
}

m::WireMission lawnmower(std::uint16_t id = 42) {
  return mission_of(
      id, {line(0, 0, 150, 0, 10), half_circle(150, 25, true, 10), line(150, 50, 0, 50, 10),
           half_circle(0, 75, false, 10), line(0, 100, 150, 100, 10)});
}

std::vector<std::uint8_t> bytes_of(const m::WireMission& w) {
  std::vector<std::uint8_t> b(m::kMaxMissionBytes);
  b.resize(m::encode(w, b));
  return b;
}

/// The operator's end: its own ISO-TP over the bench's bus.
struct Operator {
  NodeBench& bench;
  isotp::Sender<m::kMaxMissionBytes + m::kRequestTrailerBytes> tx;
  isotp::Receiver<m::kMaxReadBackBytes + m::kAnswerTrailerBytes> rx;
  std::uint32_t value = 0;                                ///< of the last request
  auv::crypto::CmacKey key{auv::test::kTestBusKeyBytes};  ///< the operator's key and its id
  std::uint8_t key_id = 0;

  explicit Operator(NodeBench& b) : bench(b) {
    isotp::SenderConfig sc;
    sc.tx_id = kMissionRxId;
    sc.rx_id = kMissionTxId;
    isotp::ReceiverConfig rc;
    rc.rx_id = kMissionTxId;
    rc.tx_id = kMissionRxId;
    CHECK(tx.configure(sc));
    CHECK(rx.configure(rc));
  }

  /// Sends message, sealed with the operator's next transfer value (protocol/
  /// transfer_auth.hpp), and runs both ends, 100 us a step, until the node's answer is
  /// whole; returns the answer without its tag (empty: none, or one whose tag failed).
  std::vector<std::uint8_t> exchange(const std::vector<std::uint8_t>& message) {
    const std::optional<std::uint32_t> v = m::next_transfer_value(bench.sim_freshness);
    CHECK_TRUE(v.has_value());
    value = *v;
    return exchange_sealed(seal(message, value));
  }
  /// The request as it goes on the bus.
  [[nodiscard]] std::vector<std::uint8_t> seal(const std::vector<std::uint8_t>& message,
                                               std::uint32_t with) const {
    std::vector<std::uint8_t> sealed(message);
    sealed.resize(message.size() + m::kRequestTrailerBytes);
    sealed.resize(m::seal_request(key, key_id, with, sealed, message.size()));
    return sealed;
  }
  /// Sends bytes as they are; the answer is checked against `value`.
  std::vector<std::uint8_t> exchange_sealed(const std::vector<std::uint8_t>& sealed) {
    CHECK(tx.start(sealed, std::uint64_t(bench.clock.now_us())) == isotp::TxError::kNone);
    const std::vector<std::uint8_t> answer = run();
    const auto opened = m::open_answer(key, value, answer);
    if (!opened) {
      return {};
    }
    return {opened->begin(), opened->end()};
  }

  std::vector<std::uint8_t> run() {
    for (int step = 0; step < 100000; ++step) {
      bench.clock.advance(100);
      const auto now = std::uint64_t(bench.clock.now_us());
      auv::protocol::CanFrame f;
      while (tx.next(now, f) == isotp::TxStep::kFrame) {
        bench.send_frame(f);
      }
      while (bench.bus.b().receive(f, 0) == auv::hal::IoStatus::kOk) {
        (void)bench.node.handle(f);
      }
      while (bench.bus.a().receive(f, 0) == auv::hal::IoStatus::kOk) {
        tx.on_frame(f, now);
        const isotp::RxResult r = rx.on_frame(f, now);
        if (r.send_flow_control) {
          bench.send_frame(r.flow_control);
        }
        if (r.outcome == isotp::RxOutcome::kComplete) {
          return {rx.message().begin(), rx.message().end()};
        }
      }
    }
    return {};
  }

  m::Ack upload(const std::vector<std::uint8_t>& message) {
    m::Ack ack;
    const auto answer = exchange(message);
    CHECK(m::decode_ack(answer, ack));
    return ack;
  }
};

/// The next once-a-second report (NODE_HEALTH, NODE_AUTH) the node sends, within ten ticks.
template <class T>
T next_report(NodeBench& bench, bool TickOutput::*has, T TickOutput::*report) {
  for (int k = 0; k < 10; ++k) {
    const TickOutput out = bench.tick_with_nav();
    if (out.*has) {
      return out.*report;
    }
  }
  FAIL("no report in ten ticks");
  return T{};
}

void check_result(m::MissionResult expected, const m::Ack& ack) {
  STRCMP_EQUAL(std::string(m::to_string(expected)).c_str(),
               std::string(m::to_string(ack.result)).c_str());
}

}  // namespace

TEST_GROUP(MissionLink) {
  NodeBench bench;
  void setup() override {
    bench.boot();
  }
};

TEST(MissionLink, AnUploadedLawnmowerIsAckedWithItsCrcReadBackAndFlown) {
  Operator op(bench);
  const m::WireMission w = lawnmower();
  const auto bytes = bytes_of(w);
  const m::Ack ack = op.upload(bytes);
  check_result(m::MissionResult::kOk, ack);
  LONGS_EQUAL(42, ack.id);
  LONGS_EQUAL(5, ack.count);
  // The CRC of what the node stored, re-encoded, is the one the upload carried.
  const std::uint32_t sent_crc =
      std::uint32_t(bytes[bytes.size() - 4]) | std::uint32_t(bytes[bytes.size() - 3]) << 8 |
      std::uint32_t(bytes[bytes.size() - 2]) << 16 | std::uint32_t(bytes[bytes.size() - 1]) << 24;
  LONGS_EQUAL(sent_crc, ack.crc);
  LONGS_EQUAL(1, bench.node.mission_link().counters().missions_stored);

  // The read-back is 0x82 and then the upload, byte for byte.
  const auto data = op.exchange({m::kServiceReadBack});
  LONGS_EQUAL(bytes.size() + 1, data.size());
  LONGS_EQUAL(m::kServiceData, data[0]);
  CHECK(std::vector<std::uint8_t>(data.begin() + 1, data.end()) == bytes);

  auv::protocol::CmdPath path;
  path.path_id = path_id::kUploaded;
  const auv::protocol::CmdAck path_ack = bench.command(path);
  CHECK(path_ack.result == auv::protocol::AckResult::Accepted);
  LONGS_EQUAL(path_id::kUploaded, bench.node.path());
}

TEST(MissionLink, NodeHealthCountsTheLinkAndTheBrokenContracts) {
  Operator op(bench);
  const auto report = [&] {
    return next_report(bench, &TickOutput::has_health, &TickOutput::health);
  };
  const auto before = report();
  check_result(m::MissionResult::kOk, op.upload(bytes_of(lawnmower())));
  m::WireMission apart = lawnmower(43);
  apart.segments[2].north0_cm += 500;  // 5 m from where the leg before ends
  check_result(m::MissionResult::kGap, op.upload(bytes_of(apart)));
  check_result(m::MissionResult::kGap, op.upload(bytes_of(apart)));
  // A contract broken once (the default handler counts; the tests' own aborts).
  const auv::contract::Handler tests_handler = auv::contract::set_handler(nullptr);
  auv::contract::violated({"a test", "test_mission_link.cpp", 1});
  (void)auv::contract::set_handler(tests_handler);
  const auto after = report();
  LONGS_EQUAL(1, static_cast<std::uint8_t>(after.missions_stored - before.missions_stored));
  LONGS_EQUAL(2, static_cast<std::uint8_t>(after.missions_refused - before.missions_refused));
  LONGS_EQUAL(0, static_cast<std::uint8_t>(after.transfers_dropped - before.transfers_dropped));
  LONGS_EQUAL(1,
              static_cast<std::uint16_t>(after.contract_violations - before.contract_violations));
}

TEST(MissionLink, ReadBackWithNothingStoredSaysSo) {
  Operator op(bench);
  m::Ack ack;
  CHECK(m::decode_ack(op.exchange({m::kServiceReadBack}), ack));
  check_result(m::MissionResult::kNoMission, ack);
  LONGS_EQUAL(0, ack.count);
  LONGS_EQUAL(0, ack.crc);
}

TEST(MissionLink, BadUploadsAreRefusedWithTheirReasonAndTheStoredMissionStays) {
  Operator op(bench);
  const m::Ack first = op.upload(bytes_of(lawnmower(1)));
  check_result(m::MissionResult::kOk, first);

  auto bad_crc = bytes_of(lawnmower(2));
  bad_crc[20] ^= 0x01;
  m::Ack ack = op.upload(bad_crc);
  check_result(m::MissionResult::kBadCrc, ack);
  LONGS_EQUAL(first.crc, ack.crc);  // still the first mission
  LONGS_EQUAL(5, ack.count);

  m::WireMission gap = lawnmower(3);
  gap.segments[2].north0_cm += 100;  // 1 m from the end of the arc before it
  ack = op.upload(bytes_of(gap));
  check_result(m::MissionResult::kGap, ack);
  LONGS_EQUAL(2, ack.index);
  LONGS_EQUAL(3, ack.id);
  LONGS_EQUAL(first.crc, ack.crc);

  const auto truncated = bytes_of(lawnmower(4));
  ack = op.upload(std::vector<std::uint8_t>(truncated.begin(), truncated.end() - 1));
  check_result(m::MissionResult::kTruncated, ack);

  // A segment 1,000.01 km north of the mission's origin: beyond what the check takes.
  m::WireMission far = lawnmower(5);
  far.segments[4].north1_cm = 100'000'001;
  far.segments[4].north0_cm = 100'000'001 - 15'000;
  ack = op.upload(bytes_of(far));
  check_result(m::MissionResult::kPositionOutOfRange, ack);
  LONGS_EQUAL(4, ack.index);
  LONGS_EQUAL(first.crc, ack.crc);

  LONGS_EQUAL(1, bench.node.mission_link().counters().missions_stored);
  LONGS_EQUAL(4, bench.node.mission_link().counters().missions_refused);
  const auto data = op.exchange({m::kServiceReadBack});
  m::WireMission back;
  CHECK(m::decode(std::span<const std::uint8_t>(data).subspan(1), back).result ==
        m::MissionResult::kOk);
  LONGS_EQUAL(1, back.id);

  // 33 legs of a staircase and, with corners of 10 m rounded (parameter 7), their 32 arcs:
  // 65 segments, more than the guidance holds (64). It flies them through its window of the
  // mission (mission_window.hpp): stored, and flown by CMD_PATH 255.
  m::WireMission many;
  many.id = 6;
  many.speed_mmps = 1800;
  many.max_depth_cm = 5000;
  double n = 0, e = 0;
  for (int i = 0; i < 33; ++i) {
    const double n1 = i % 2 == 0 ? n + 100 : n, e1 = i % 2 == 0 ? e : e + 100;
    many.segments[many.count++] = line(n, e, n1, e1, 10);
    n = n1, e = e1;
  }
  CHECK(bench.command(auv::protocol::CmdParam{7, 10.0f}).result ==
        auv::protocol::AckResult::Accepted);
  check_result(m::MissionResult::kOk, op.upload(bytes_of(many)));
  auv::protocol::CmdPath path;
  path.path_id = path_id::kUploaded;
  CHECK(bench.command(path).result == auv::protocol::AckResult::Accepted);
  LONGS_EQUAL(33, bench.node.flown_segments());
}

TEST(MissionLink, ANewTransferDropsTheOneInProgress) {
  Operator op(bench);
  const auto one = bytes_of(lawnmower(1));
  const auto two = bytes_of(lawnmower(2));
  // The first frame of `one`, then `two` whole: the node takes `two` only.
  auv::protocol::CanFrame f;
  CHECK(op.tx.start(one, std::uint64_t(bench.clock.now_us())) == isotp::TxError::kNone);
  CHECK(op.tx.next(std::uint64_t(bench.clock.now_us()), f) == isotp::TxStep::kFrame);
  bench.send_frame(f);
  op.tx.reset();
  const m::Ack ack = op.upload(two);
  check_result(m::MissionResult::kOk, ack);
  LONGS_EQUAL(2, ack.id);
  LONGS_EQUAL(1, bench.node.mission_link().counters().transfers_dropped);
  LONGS_EQUAL(1, bench.node.mission_link().counters().missions_stored);
}

namespace {

namespace pr = auv::protocol;

/// The vehicle at (north, east), 10 m deep, heading north at 1.8 m/s.
auv::core::NavSample at(double north_m, double east_m) {
  auv::core::NavSample n;
  n.north_m = auv::test::real(static_cast<float>(north_m));
  n.east_m = auv::test::real(static_cast<float>(east_m));
  n.depth_m = auv::test::real(10.0f);
  n.surge_mps = auv::test::real(1.8f);
  n.ground_north_mps = auv::test::real(1.8f);
  n.valid = true;
  return n;
}

void start_run(NodeBench& bench) {
  (void)bench.tick_with_nav();
  CHECK(bench.command(pr::CmdMode{pr::ModeRequest::Run}).result == pr::AckResult::Accepted);
  CHECK(bench.node.mode() == pr::NodeMode::Run);
}

pr::CmdPath switch_to(std::uint8_t path_id, pr::PathSwitch when) {
  pr::CmdPath m;
  m.path_id = path_id;
  m.when = when;
  return m;
}

/// Uploads the mission, selects it (path 255) and starts the run.
void run_on(NodeBench& bench, Operator& op, const m::WireMission& mission) {
  check_result(m::MissionResult::kOk, op.upload(bytes_of(mission)));
  CHECK(bench.command(switch_to(path_id::kUploaded, pr::PathSwitch::AtOnce)).result ==
        pr::AckResult::Accepted);
  CHECK(bench.command(pr::CmdMode{pr::ModeRequest::Run}).result == pr::AckResult::Accepted);
}

}  // namespace

TEST(MissionLink, AnUploadInRunIsStoredAndFlownOnlyAfterACmdPath) {
  Operator op(bench);
  start_run(bench);
  auv::core::NavSample slow = at(0.0, 35.0);
  slow.surge_mps =
      auv::test::real(1.7f);  // 0.1 m/s short: the speed law adapts until its thrust saturates
  for (int k = 0; k < 30; ++k) {
    bench.send_nav(slow);
    (void)bench.tick();
  }
  const auto spiral = bench.node.flown_segments();
  check_result(m::MissionResult::kOk, op.upload(bytes_of(lawnmower())));
  CHECK(bench.node.mission_link().has_mission());
  bench.send_nav(slow);
  (void)bench.tick();
  // Stored, not flown: the autopilot follows the spiral it had.
  LONGS_EQUAL(path_id::kPaperSpiral, bench.node.path());
  LONGS_EQUAL(spiral, bench.node.flown_segments());
  const double speed_weights =
      auv::test::value(bench.node.autopilot().speed().network().weight_norm());
  CHECK(speed_weights > 0.0f);

  const pr::CmdAck ack = bench.command(switch_to(path_id::kUploaded, pr::PathSwitch::AtOnce));
  CHECK(ack.result == pr::AckResult::Accepted);
  LONGS_EQUAL(path_id::kUploaded, bench.node.path());
  LONGS_EQUAL(5, bench.node.flown_segments());
  // The laws went on: no reset of what they learnt, and still in RUN.
  DOUBLES_EQUAL(speed_weights,
                auv::test::value(bench.node.autopilot().speed().network().weight_norm()), 0.0);
  CHECK(bench.node.mode() == pr::NodeMode::Run);
  bench.send_nav(slow);
  const TickOutput out = bench.tick();
  LONGS_EQUAL(0, bench.node.telemetry().segment_index);
  CHECK(out.has_act);
  CHECK(auv::test::value(bench.node.autopilot().speed().network().weight_norm()) >=
        speed_weights);  // not reset

  // An unknown path or one in ABORT is refused, and the flown one stays.
  CHECK(bench.command(switch_to(7, pr::PathSwitch::AtOnce)).result == pr::AckResult::UnknownId);
  CHECK(bench.command(pr::CmdMode{pr::ModeRequest::Abort}).result == pr::AckResult::Accepted);
  CHECK(bench.command(switch_to(path_id::kPaperSpiral, pr::PathSwitch::AtOnce)).result ==
        pr::AckResult::RejectedInMode);
  check_result(m::MissionResult::kBusy, op.upload(bytes_of(lawnmower(9))));
  LONGS_EQUAL(path_id::kUploaded, bench.node.path());
}

TEST(MissionLink, ASegmentEndSwitchWaitsForTheVehicleToLeaveItsSegment) {
  Operator op(bench);
  check_result(m::MissionResult::kOk, op.upload(bytes_of(lawnmower())));
  CHECK(bench.command(switch_to(path_id::kUploaded, pr::PathSwitch::AtOnce)).result ==
        pr::AckResult::Accepted);  // in IDLE: selects the path for the run
  CHECK(bench.command(pr::CmdMode{pr::ModeRequest::Run}).result == pr::AckResult::Accepted);
  // Along the lawnmower's first leg, (0, 0) -> (150, 0).
  for (int k = 0; k < 10; ++k) {
    bench.send_nav(at(100.0 + k, 0.0));
    (void)bench.tick();
  }
  LONGS_EQUAL(0, bench.node.telemetry().segment_index);
  // A second mission, uploaded in flight, to take the place of the first at the leg's end:
  // two legs, the first one eastward from the origin (across the lawnmower's first leg).
  const m::WireMission east = mission_of(43, {line(0, 0, 0, 150, 10), line(0, 150, 150, 150, 10)});
  check_result(m::MissionResult::kOk, op.upload(bytes_of(east)));
  CHECK(bench.command(switch_to(path_id::kUploaded, pr::PathSwitch::SegmentEnd)).result ==
        pr::AckResult::Accepted);
  for (int k = 0; k < 10; ++k) {
    bench.send_nav(at(120.0 + k, 0.0));
    (void)bench.tick();
    // Still on the first mission's first leg (on the second's, the progress would be 0).
    CHECK(auv::test::value(bench.node.telemetry().progress_m) > 100.0);
    LONGS_EQUAL(5, bench.node.flown_segments());
  }
  // Past the leg's end: the guidance moves to the arc on this tick; the next tick flies the
  // new mission from its first leg, near its start again.
  bench.send_nav(at(151.0, 1.0));
  (void)bench.tick();
  LONGS_EQUAL(1, bench.node.telemetry().segment_index);
  LONGS_EQUAL(5, bench.node.flown_segments());
  bench.send_nav(at(0.0, 10.0));
  (void)bench.tick();
  LONGS_EQUAL(2, bench.node.flown_segments());
  LONGS_EQUAL(0, bench.node.telemetry().segment_index);
  DOUBLES_EQUAL(10.0, auv::test::value(bench.node.telemetry().progress_m), 0.5);
  CHECK(bench.node.mode() == pr::NodeMode::Run);
}

TEST(MissionLink, ASegmentEndSwitchOnTheLastSegmentGoesOnInsteadOfCompleting) {
  Operator op(bench);
  const m::WireMission one = mission_of(45, {line(0, 0, 150, 0, 10)});
  run_on(bench, op, one);
  bench.send_nav(at(140.0, 0.0));
  CHECK_FALSE(bench.tick().guidance.complete);
  CHECK(bench.command(switch_to(path_id::kPaperSpiral, pr::PathSwitch::SegmentEnd)).result ==
        pr::AckResult::Accepted);
  // Past the end of the only segment: without the switch this tick would complete the path;
  // the next one flies the spiral.
  bench.send_nav(at(151.0, 0.0));
  const TickOutput end = bench.tick();
  CHECK_FALSE(end.guidance.complete);
  bench.send_nav(at(152.0, 0.0));
  CHECK_FALSE(bench.tick().guidance.complete);
  LONGS_EQUAL(path_id::kPaperSpiral, bench.node.path());
  CHECK(bench.node.mode() == pr::NodeMode::Run);
}

TEST(MissionLink, AfterASwitchTheMonitorsWatchTheNewPathFromItsStart) {
  // A long first leg north, flown past the monitors' arming (120 s), then a segment-end
  // switch to a mission that goes on north from there: its progress starts at 0, and the
  // progress monitor (10 m a minute) must judge it from there, not from the old 250 m.
  Operator op(bench);
  const m::WireMission a = mission_of(50, {line(0, 0, 250, 0, 10), line(250, 0, 250, 250, 10)});
  run_on(bench, op, a);
  double north = 0.0;
  const auto fly = [&](int ticks, double east_m) {
    for (int k = 0; k < ticks; ++k) {
      bench.send_nav(at(north, east_m));
      (void)bench.tick();
      north += 0.18;  // 1.8 m/s
    }
  };
  fly(1300, 0.0);  // 130 s, 234 m: armed
  const m::WireMission b = mission_of(51, {line(250, 0, 1250, 0, 10)});
  check_result(m::MissionResult::kOk, op.upload(bytes_of(b)));
  CHECK(bench.command(switch_to(path_id::kUploaded, pr::PathSwitch::SegmentEnd)).result ==
        pr::AckResult::Accepted);
  fly(200, 0.0);  // past 250 m: switched
  LONGS_EQUAL(1, bench.node.flown_segments());
  fly(700, 0.0);  // 70 s on the new path
  CHECK(bench.node.mode() == pr::NodeMode::Run);
  CHECK(bench.node.abort_reason() == AbortReason::None);

  // An AT_ONCE switch to a path 40 m off is a new approach: the cross-track monitor (25 m
  // for 60 s) is armed again only after 120 s.
  const m::WireMission c = mission_of(52, {line(0, 40, 3000, 40, 10)});
  check_result(m::MissionResult::kOk, op.upload(bytes_of(c)));
  CHECK(bench.command(switch_to(path_id::kUploaded, pr::PathSwitch::AtOnce)).result ==
        pr::AckResult::Accepted);
  fly(700, 0.0);  // 70 s, 40 m off
  CHECK(bench.node.mode() == pr::NodeMode::Run);
  fly(1200, 0.0);  // armed again after 120 s, then 60 s more 40 m off: that trips
  CHECK(bench.node.mode() == pr::NodeMode::Abort);
  CHECK(bench.node.abort_reason() == AbortReason::CrossTrack);
}

TEST(MissionLink, AnUploadCancelsAPendingSwitchToTheUploadSlot) {
  // The switch flies what was commanded and acknowledged; the upload is not sealed.
  Operator op(bench);
  run_on(bench, op, lawnmower());
  bench.send_nav(at(100.0, 0.0));
  (void)bench.tick();
  check_result(m::MissionResult::kOk, op.upload(bytes_of(lawnmower(60))));
  CHECK(bench.command(switch_to(path_id::kUploaded, pr::PathSwitch::SegmentEnd)).result ==
        pr::AckResult::Accepted);
  m::WireMission other = lawnmower(61);
  other.count = 3;
  check_result(m::MissionResult::kOk, op.upload(bytes_of(other)));  // after the command
  for (int k = 0; k < 3; ++k) {
    bench.send_nav(at(151.0 + k, 1.0));  // past the first leg's end
    (void)bench.tick();
  }
  // No switch: still the first mission (five segments), on its arc.
  LONGS_EQUAL(5, bench.node.flown_segments());
  LONGS_EQUAL(1, bench.node.telemetry().segment_index);
}

TEST(MissionLink, AnAtOnceSwitchOrASegmentEndOneToTheFlownPathCancelsAPendingSwitch) {
  Operator op(bench);
  run_on(bench, op, lawnmower());
  for (const pr::PathSwitch cancel : {pr::PathSwitch::AtOnce, pr::PathSwitch::SegmentEnd}) {
    bench.send_nav(at(100.0, 0.0));  // on the lawnmower's first leg
    (void)bench.tick();
    CHECK(bench.command(switch_to(path_id::kPaperSpiral, pr::PathSwitch::SegmentEnd)).result ==
          pr::AckResult::Accepted);
    CHECK(bench.command(switch_to(path_id::kUploaded, cancel)).result == pr::AckResult::Accepted);
    for (int k = 0; k < 3; ++k) {
      bench.send_nav(at(151.0 + k, 1.0));  // past the first leg's end
      (void)bench.tick();
    }
    // Still the lawnmower, on its arc: the pending switch to the spiral is gone.
    LONGS_EQUAL(path_id::kUploaded, bench.node.path());
    LONGS_EQUAL(5, bench.node.flown_segments());
    LONGS_EQUAL(1, bench.node.telemetry().segment_index);
    CHECK(bench.command(pr::CmdMode{pr::ModeRequest::Idle}).result == pr::AckResult::Accepted);
    CHECK(bench.command(pr::CmdMode{pr::ModeRequest::Run}).result == pr::AckResult::Accepted);
  }
}

TEST(MissionLink, BackInIdleTheMissionStoredInFlightIsPath255) {
  Operator op(bench);
  check_result(m::MissionResult::kOk, op.upload(bytes_of(lawnmower())));
  CHECK(bench.command(switch_to(path_id::kUploaded, pr::PathSwitch::AtOnce)).result ==
        pr::AckResult::Accepted);
  start_run(bench);
  m::WireMission three = lawnmower(44);
  three.count = 3;  // a shorter one, stored in flight, not flown
  check_result(m::MissionResult::kOk, op.upload(bytes_of(three)));
  LONGS_EQUAL(5, bench.node.flown_segments());
  CHECK(bench.command(pr::CmdMode{pr::ModeRequest::Idle}).result == pr::AckResult::Accepted);
  // IDLE: path 255 is what the store holds, as a CMD_PATH 255 would select it.
  LONGS_EQUAL(path_id::kUploaded, bench.node.path());
  LONGS_EQUAL(3, bench.node.flown_segments());
}

TEST(MissionLink, StrangersOnTheNodesOwnAnswerIdChangeNothing) {
  Operator op(bench);
  for (int i = 0; i < 100; ++i) {
    auv::protocol::CanFrame f = isotp::padded_frame(kMissionTxId, static_cast<std::uint8_t>(i));
    bench.send_frame(f);
  }
  bench.deliver();
  const m::Ack ack = op.upload(bytes_of(lawnmower()));
  check_result(m::MissionResult::kOk, ack);
  LONGS_EQUAL(0, bench.node.mission_link().counters().transfers_dropped);
}

TEST(MissionLink, TheMissionIsStoredByTheNodeAsTheCoresPath) {
  Operator op(bench);
  check_result(m::MissionResult::kOk, op.upload(bytes_of(lawnmower())));
  auv::protocol::CmdPath path;
  path.path_id = path_id::kUploaded;
  CHECK(bench.command(path).result == auv::protocol::AckResult::Accepted);
  // A second upload while the upload slot is selected replaces the path and keeps it selected.
  check_result(m::MissionResult::kOk, op.upload(bytes_of(lawnmower(9))));
  LONGS_EQUAL(path_id::kUploaded, bench.node.path());
}

TEST(MissionLink, TheMissionIsFlownAtItsOwnSpeed) {
  Operator op(bench);
  m::WireMission slow = lawnmower(7);
  slow.speed_mmps = 1200;
  check_result(m::MissionResult::kOk, op.upload(bytes_of(slow)));
  // Stored but not selected: parameter 2 still holds the speed it had.
  DOUBLES_EQUAL(1.8, bench.node.parameters().autopilot.surge_ref_mps, 1e-6);
  auv::protocol::CmdPath path;
  path.path_id = path_id::kUploaded;
  CHECK(bench.command(path).result == auv::protocol::AckResult::Accepted);
  // Selected: the mission's speed is parameter 2 and the autopilot's reference.
  CHECK(bench.node.parameters().autopilot.surge_ref_mps == 1.2f);
  CHECK(bench.node.autopilot().config().surge_ref_mps == auv::test::real(1.2f));
  // The operator's CMD_PARAM 2 after that still sets it ...
  const auv::protocol::CmdAck set = bench.command(auv::protocol::CmdParam{2, 1.5f});
  CHECK(set.result == auv::protocol::AckResult::Accepted);
  CHECK(bench.node.autopilot().config().surge_ref_mps == auv::test::real(1.5f));
  // ... until a new mission is stored while the upload slot is selected: its speed, exactly
  // (1800 mm/s is 1.8f, what the operator's parameter 2 would be).
  check_result(m::MissionResult::kOk, op.upload(bytes_of(lawnmower(8))));
  LONGS_EQUAL(path_id::kUploaded, bench.node.path());
  CHECK(bench.node.parameters().autopilot.surge_ref_mps == 1.8f);
  CHECK(bench.node.autopilot().config().surge_ref_mps == auv::test::real(1.8f));
  // The paper spiral (built in, no speed of its own) keeps whatever parameter 2 says.
  CHECK(bench.command(auv::protocol::CmdParam{2, 1.5f}).result ==
        auv::protocol::AckResult::Accepted);
  path.path_id = path_id::kPaperSpiral;
  CHECK(bench.command(path).result == auv::protocol::AckResult::Accepted);
  CHECK(bench.node.autopilot().config().surge_ref_mps == auv::test::real(1.5f));
}

TEST(MissionLink, ARefusedCommandLeavesAPendingSwitchAsItWas) {
  Operator op(bench);
  run_on(bench, op, mission_of(45, {line(0, 0, 150, 0, 10), line(150, 0, 150, 150, 10)}));
  bench.send_nav(at(100.0, 0.0));
  (void)bench.tick();
  CHECK(bench.command(switch_to(path_id::kPaperSpiral, pr::PathSwitch::SegmentEnd)).result ==
        pr::AckResult::Accepted);
  // A mission 50 km north: the check stores it, but no window of it fits around the vehicle,
  // so a switch to it is refused. The pending switch stands (it was built in the same
  // window before, and the refusal emptied it: the switch then flew an empty path).
  check_result(m::MissionResult::kOk,
               op.upload(bytes_of(mission_of(46, {line(50000, 0, 50150, 0, 10)}))));
  CHECK(bench.command(switch_to(path_id::kUploaded, pr::PathSwitch::AtOnce)).result ==
        pr::AckResult::ValueOutOfRange);
  bench.send_nav(at(151.0, 1.0));  // past the first leg's end: the switch is due
  (void)bench.tick();
  bench.send_nav(at(152.0, 2.0));
  (void)bench.tick();
  LONGS_EQUAL(path_id::kPaperSpiral, bench.node.path());
  LONGS_EQUAL(1, bench.node.flown_segments());
  CHECK(bench.node.mode() == pr::NodeMode::Run);
}

TEST(MissionLink, ASegmentEndSwitchRightAfterAnAtOnceOneWaitsForTheNewPathsSegment) {
  Operator op(bench);
  run_on(bench, op, lawnmower());
  bench.send_nav(at(151.0, 1.0));  // on the lawnmower's first half circle: its segment 1
  (void)bench.tick();
  LONGS_EQUAL(1, bench.node.telemetry().segment_index);
  // Another mission at once, then (before any step on it) the spiral at its first segment's
  // end: the new path's segment 0 is the one to leave, not the lawnmower's 1.
  const m::WireMission east = mission_of(43, {line(0, 0, 0, 150, 10), line(0, 150, 150, 150, 10)});
  check_result(m::MissionResult::kOk, op.upload(bytes_of(east)));
  CHECK(bench.command(switch_to(path_id::kUploaded, pr::PathSwitch::AtOnce)).result ==
        pr::AckResult::Accepted);
  CHECK(bench.command(switch_to(path_id::kPaperSpiral, pr::PathSwitch::SegmentEnd)).result ==
        pr::AckResult::Accepted);
  for (int k = 0; k < 3; ++k) {
    bench.send_nav(at(0.0, 10.0 + k));
    (void)bench.tick();
    LONGS_EQUAL(0, bench.node.telemetry().segment_index);
    LONGS_EQUAL(path_id::kUploaded, bench.node.path());
  }
  bench.send_nav(at(1.0, 151.0));  // past the new mission's first leg: now it switches
  (void)bench.tick();
  bench.send_nav(at(2.0, 151.0));
  (void)bench.tick();
  LONGS_EQUAL(path_id::kPaperSpiral, bench.node.path());
}

TEST(MissionLink, AForgedRequestGetsNoAnswerAndChangesNothing) {
  Operator op(bench);
  check_result(m::MissionResult::kOk, op.upload(bytes_of(lawnmower(42))));
  // A stranger's upload: the right layout and CRC, a value above the last, any tag; and the
  // same sealed under another key.
  const std::vector<std::uint8_t> stranger = bytes_of(lawnmower(666));
  std::vector<std::uint8_t> forged = op.seal(stranger, op.value + 1);
  forged[forged.size() - 1] ^= 0x01;
  CHECK_TRUE(op.exchange_sealed(forged).empty());
  std::vector<std::uint8_t> other(stranger);
  other.resize(stranger.size() + m::kRequestTrailerBytes);
  const auv::crypto::CmacKey other_key(auv::test::kOtherBusKeyBytes);
  other.resize(m::seal_request(other_key, 0, op.value + 1, other, stranger.size()));
  CHECK_TRUE(op.exchange_sealed(other).empty());
  const MissionLinkCounters& c = bench.node.mission_link().counters();
  LONGS_EQUAL(2, c.requests_forged);
  LONGS_EQUAL(1, c.missions_stored);
  LONGS_EQUAL(42, bench.node.mission_link().mission().id());
  // The operator's next request still goes through (the stranger moved no value).
  const auto data = op.exchange({m::kServiceReadBack});
  CHECK(std::vector<std::uint8_t>(data.begin() + 1, data.end()) == bytes_of(lawnmower(42)));
}

TEST(MissionLink, ARecordedRequestPlayedBackGetsNoAnswerEvenAfterAReboot) {
  Operator op(bench);
  const std::vector<std::uint8_t> first = op.seal(bytes_of(lawnmower(1)), 1);
  op.value = 1;
  m::Ack ack;
  CHECK(m::decode_ack(op.exchange_sealed(first), ack));
  check_result(m::MissionResult::kOk, ack);
  (void)m::next_transfer_value(bench.sim_freshness);  // the operator's store took value 1
  check_result(m::MissionResult::kOk, op.upload(bytes_of(lawnmower(2))));
  // The recording of the first upload, played back: its tag holds, its value is spent.
  CHECK_TRUE(op.exchange_sealed(first).empty());
  LONGS_EQUAL(1, bench.node.mission_link().counters().requests_stale);
  LONGS_EQUAL(2, bench.node.mission_link().mission().id());
  // After a reboot onto its store the node still knows the value it took last.
  m::TransferFreshness rebooted(bench.node_freshness);
  LONGS_EQUAL(op.value, rebooted.last());
  CHECK_FALSE(rebooted.take(1));
  CHECK_FALSE(rebooted.take(op.value));
  CHECK_TRUE(rebooted.take(op.value + 1));
  // A store that cannot be read or written takes nothing (a value might be taken twice).
  auv::test::FailingFreshnessStore broken(auv::hal::FreshnessStatus::kCorrupt,
                                          auv::hal::FreshnessStatus::kIoError);
  m::TransferFreshness stopped(broken);
  CHECK_FALSE(stopped.take(1000));
  auv::test::FailingFreshnessStore read_only(auv::hal::FreshnessStatus::kMissing,
                                             auv::hal::FreshnessStatus::kIoError);
  m::TransferFreshness unwritable(read_only);
  CHECK_FALSE(unwritable.take(1000));
  CHECK_FALSE(m::next_transfer_value(read_only).has_value());
}

TEST(MissionLink, AnAnswerHoldsOnlyForItsOwnRequest) {
  Operator op(bench);
  const std::vector<std::uint8_t> sealed = op.seal({m::kServiceReadBack}, 7);
  op.value = 7;
  CHECK(op.tx.start(sealed, std::uint64_t(bench.clock.now_us())) == isotp::TxError::kNone);
  const std::vector<std::uint8_t> answer = op.run();
  CHECK_TRUE(m::open_answer(auv::test::test_bus_key(), 7, answer).has_value());
  // Played back to an operator whose request had another value, it is refused.
  CHECK_FALSE(m::open_answer(auv::test::test_bus_key(), 8, answer).has_value());
  std::vector<std::uint8_t> flipped(answer);
  flipped[1] ^= 0x04;
  CHECK_FALSE(m::open_answer(auv::test::test_bus_key(), 7, flipped).has_value());
}

// Key rotation (protocol/key_change_wire.hpp): the next key, wrapped under the current one.
namespace {

constexpr auv::crypto::Aes128Key kNextKeyBytes{0x6e, 0x65, 0x78, 0x74, 0x2d, 0x6b, 0x65, 0x79,
                                               0x2d, 0x66, 0x6f, 0x72, 0x2d, 0x62, 0x75, 0x73};

std::vector<std::uint8_t> key_change(const auv::crypto::Aes128Key& kek,
                                     const auv::crypto::Aes128Key& next, std::uint8_t new_id) {
  m::KeyChangeRequest request;
  request.new_id = new_id;
  const auv::crypto::Aes128 cipher(kek);
  CHECK(auv::crypto::aes_key_wrap(cipher, next, request.wrapped) ==
        auv::crypto::KeyWrapStatus::kOk);
  const auto bytes = m::encode_key_change(request);
  return {bytes.begin(), bytes.end()};
}

m::KeyAnswer key_answer(Operator& op, const std::vector<std::uint8_t>& request) {
  const std::optional<m::KeyAnswer> answer = m::decode_key_answer(op.exchange(request));
  CHECK_TRUE(answer.has_value());
  return answer.value_or(m::KeyAnswer{});
}

}  // namespace

TEST(MissionLink, TheNodeTakesItsNextKeyAnswersUnderTheOldOneAndThenUsesTheNew) {
  Operator op(bench);
  bench.boot();
  const m::KeyAnswer answer =
      key_answer(op, key_change(auv::test::kTestBusKeyBytes, kNextKeyBytes, 1));
  STRCMP_EQUAL("key changed", std::string(m::to_string(answer.result)).c_str());
  LONGS_EQUAL(1, answer.key_id);
  // Stored before it is used: what a reboot finds.
  LONGS_EQUAL(1, bench.node_keys.store.writes());
  LONGS_EQUAL(1, bench.node_keys.store.id());
  CHECK(bench.node_keys.store.key() == kNextKeyBytes);
  LONGS_EQUAL(1, bench.node.key_id());
  LONGS_EQUAL(1, bench.node.mission_link().counters().keys_changed);
  // The operator still on the old key: no answer, counted as another key's.
  CHECK_TRUE(op.exchange({m::kServiceReadBack}).empty());
  LONGS_EQUAL(1, bench.node.mission_link().counters().requests_unknown_key);
  // The same request under the old key but naming id 1: forged (its tag is the old key's).
  op.key_id = 1;
  CHECK_TRUE(op.exchange({m::kServiceReadBack}).empty());
  LONGS_EQUAL(1, bench.node.mission_link().counters().requests_forged);
  // Under the new key it is answered.
  op.key = auv::crypto::CmacKey(kNextKeyBytes);
  m::Ack ack;
  CHECK(m::decode_ack(op.exchange({m::kServiceReadBack}), ack));
  check_result(m::MissionResult::kNoMission, ack);
  // The seals follow: a command sealed under the old key is refused, under the new one taken.
  const std::uint32_t bad_before = bench.node.rx_counters().bad_seal;
  p::CmdMode run;
  run.mode = p::ModeRequest::Run;
  (void)bench.command(run);
  CHECK(bench.node.mode() != p::NodeMode::Run);
  CHECK(bench.node.rx_counters().bad_seal > bad_before);
  const auv::crypto::CmacKey next_key(kNextKeyBytes);
  p::TxSequencer next_tx(next_key, bench.sim_freshness, p::Node::Sim);
  bench.send_frame(next_tx.encode(run).frame);
  for (const p::CanFrame& f : next_tx.seal(p::ids::kCmdSeal)) {
    bench.send_frame(f);
  }
  p::CanFrame f;
  while (bench.bus.b().receive(f, 0) == auv::hal::IoStatus::kOk) {
    (void)bench.node.handle(f);
  }
  CHECK(bench.node.mode() == p::NodeMode::Run);
}

TEST(MissionLink, AKeyChangeThatIsNotRightIsRefusedWithItsReasonAndTheKeyStays) {
  Operator op(bench);
  bench.boot();
  const auto refused = [&](const std::vector<std::uint8_t>& request, m::KeyChangeResult why) {
    const m::KeyAnswer answer = key_answer(op, request);
    STRCMP_EQUAL(std::string(m::to_string(why)).c_str(),
                 std::string(m::to_string(answer.result)).c_str());
    LONGS_EQUAL(0, answer.key_id);
    LONGS_EQUAL(0, bench.node.key_id());
    LONGS_EQUAL(0, bench.node_keys.store.writes());
  };
  const auto& current = auv::test::kTestBusKeyBytes;
  refused(key_change(auv::test::kOtherBusKeyBytes, kNextKeyBytes, 1), m::KeyChangeResult::kBadWrap);
  refused(key_change(current, kNextKeyBytes, 2), m::KeyChangeResult::kBadId);
  refused(key_change(current, kNextKeyBytes, 0), m::KeyChangeResult::kBadId);
  refused(key_change(current, auv::crypto::Aes128Key{}, 1), m::KeyChangeResult::kWeakKey);
  std::vector<std::uint8_t> longer = key_change(current, kNextKeyBytes, 1);
  longer.push_back(0);
  refused(longer, m::KeyChangeResult::kBadLength);
  std::vector<std::uint8_t> flipped = key_change(current, kNextKeyBytes, 1);
  flipped[10] ^= 0x20;  // a changed bit of the wrapped key: the unwrap's check fails
  refused(flipped, m::KeyChangeResult::kBadWrap);
  bench.node_keys.store.set_failing(true);
  refused(key_change(current, kNextKeyBytes, 1), m::KeyChangeResult::kStoreFailed);
  bench.node_keys.store.set_failing(false);
  p::CmdMode run;
  run.mode = p::ModeRequest::Run;
  (void)bench.command(run);
  CHECK(bench.node.mode() == p::NodeMode::Run);
  refused(key_change(current, kNextKeyBytes, 1), m::KeyChangeResult::kBusy);
  LONGS_EQUAL(8, bench.node.mission_link().counters().keys_refused);
  // The old key still works for everything.
  m::Ack ack;
  CHECK(m::decode_ack(op.exchange({m::kServiceReadBack}), ack));
}

TEST(MissionLink, ARecordedKeyChangePlayedBackGetsNoAnswer) {
  Operator op(bench);
  bench.boot();
  const std::vector<std::uint8_t> sealed =
      op.seal(key_change(auv::test::kTestBusKeyBytes, kNextKeyBytes, 1), 1);
  (void)m::next_transfer_value(bench.sim_freshness);
  op.value = 1;
  CHECK_TRUE(m::decode_key_answer(op.exchange_sealed(sealed)).has_value());
  LONGS_EQUAL(1, bench.node.key_id());
  // Played back: it names the old key's id, which the node no longer holds.
  CHECK_TRUE(op.exchange_sealed(sealed).empty());
  LONGS_EQUAL(1, bench.node.mission_link().counters().requests_unknown_key);
  LONGS_EQUAL(1, bench.node_keys.store.writes());
}

TEST(MissionLink, NodeAuthReportsTheRefusedRequestsOnceASecond) {
  Operator op(bench);
  const auto report = [&] { return next_report(bench, &TickOutput::has_auth, &TickOutput::auth); };
  const p::NodeAuth before = report();
  // Three forged (a flipped tag bit), two replayed, one under another key id.
  std::vector<std::uint8_t> genuine = op.seal({m::kServiceReadBack}, 50);
  op.value = 50;
  CHECK_FALSE(op.exchange_sealed(genuine).empty());
  for (int k = 0; k < 3; ++k) {
    std::vector<std::uint8_t> forged = op.seal({m::kServiceReadBack}, 60 + k);
    forged.back() ^= 0x10;
    CHECK_TRUE(op.exchange_sealed(forged).empty());
  }
  CHECK_TRUE(op.exchange_sealed(genuine).empty());
  CHECK_TRUE(op.exchange_sealed(genuine).empty());
  op.key_id = 7;
  CHECK_TRUE(op.exchange_sealed(op.seal({m::kServiceReadBack}, 70)).empty());
  const p::NodeAuth after = report();
  LONGS_EQUAL(3, static_cast<std::uint16_t>(after.requests_forged - before.requests_forged));
  LONGS_EQUAL(2, static_cast<std::uint16_t>(after.requests_stale - before.requests_stale));
  LONGS_EQUAL(1,
              static_cast<std::uint16_t>(after.requests_unknown_key - before.requests_unknown_key));
  // The same as the link's own counters (which do not wrap here).
  const MissionLinkCounters& c = bench.node.mission_link().counters();
  LONGS_EQUAL(c.requests_forged, after.requests_forged);
  LONGS_EQUAL(c.requests_stale, after.requests_stale);
  LONGS_EQUAL(c.requests_unknown_key, after.requests_unknown_key);
}
