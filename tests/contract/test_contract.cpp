// The contract hook: a broken contract reaches the installed handler once, with its site;
// the default handler only counts; and a contract of the code (a view read past its
// segments) is reported while the code still returns a defined value.
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "firmware/contract/contract.hpp"
#include "firmware/protocol/mission_wire.hpp"

using namespace auv;

namespace {

int g_calls = 0;
contract::Violation g_last{};

void record(const contract::Violation& v) {
  ++g_calls;
  g_last = v;
}

}  // namespace

TEST_GROUP(Contract) {
  contract::Handler previous = nullptr;
  void setup() override {
    g_calls = 0;
    g_last = {};
    previous = contract::set_handler(record);
  }
  void teardown() override {
    (void)contract::set_handler(previous);
  }
};

TEST(Contract, AKeptContractCallsNothing) {
  const std::uint32_t before = contract::violation_count();
  AUV_EXPECTS(1 + 1 == 2);
  LONGS_EQUAL(0, g_calls);
  LONGS_EQUAL(before, contract::violation_count());
}

TEST(Contract, ABrokenOneReachesTheHandlerOnceWithItsSite) {
  const std::uint32_t before = contract::violation_count();
  int evaluated = 0;
  AUV_EXPECTS(++evaluated > 1);
  const int line = __LINE__ - 1;
  LONGS_EQUAL(1, evaluated);  // the condition is evaluated once
  LONGS_EQUAL(1, g_calls);
  LONGS_EQUAL(before + 1, contract::violation_count());
  STRCMP_EQUAL("++evaluated > 1", g_last.condition);
  CHECK(std::strstr(g_last.file, "test_contract.cpp") != nullptr);
  LONGS_EQUAL(line, g_last.line);
}

TEST(Contract, TheDefaultHandlerOnlyCounts) {
  (void)contract::set_handler(nullptr);
  const std::uint32_t before = contract::violation_count();
  AUV_EXPECTS(false);
  LONGS_EQUAL(before + 1, contract::violation_count());
  LONGS_EQUAL(0, g_calls);
  // set_handler hands back what it replaced.
  CHECK(contract::set_handler(record) == nullptr);
}

TEST(Contract, AMissionViewReadPastItsSegmentsIsReportedAndReadsNothing) {
  protocol::mission::WireMission m;
  m.id = 7;
  m.speed_mmps = 1800;
  m.max_depth_cm = 5000;
  m.count = 1;
  m.segments[0].kind = protocol::mission::SegmentKind::kLine;
  m.segments[0].north1_cm = 10000;
  std::vector<std::uint8_t> bytes(protocol::mission::kMaxMissionBytes);
  bytes.resize(protocol::mission::encode(m, bytes));
  protocol::mission::MissionView view;
  CHECK(protocol::mission::MissionView::parse(bytes, view).result ==
        protocol::mission::MissionResult::kOk);
  CHECK(view.segment(0) == m.segments[0]);
  LONGS_EQUAL(0, g_calls);
  CHECK(view.segment(1) == protocol::mission::WireSegment{});
  LONGS_EQUAL(1, g_calls);
  STRCMP_EQUAL("index < count()", g_last.condition);
}
