// The codec's and the scaling's contracts (programming errors, not bad data): a caller that
// breaks one is reported to the contract handler once, and the function still takes its
// defined, safe path (firmware/contract/contract.hpp).
#include <cstdint>
#include <limits>

#include "firmware/contract/contract.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/integer_scaling.hpp"
#include "firmware/protocol/layout.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/signal_codec.hpp"

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::protocol;

namespace {

/// Violations counted while the default handler (count only) replaces the tests' aborting one.
class CountedContracts {
 public:
  CountedContracts() : tests_handler_(auv::contract::set_handler(nullptr)) {}
  ~CountedContracts() { (void)auv::contract::set_handler(tests_handler_); }
  CountedContracts(const CountedContracts&) = delete;
  CountedContracts& operator=(const CountedContracts&) = delete;
  [[nodiscard]] std::uint32_t since_start() const {
    return auv::contract::violation_count() - start_;
  }

 private:
  auv::contract::Handler tests_handler_;
  std::uint32_t start_ = auv::contract::violation_count();
};

}  // namespace

TEST_GROUP(CodecContracts){};

TEST(CodecContracts, PackWithTooFewFieldsIsReportedAndPacksThoseThereAre) {
  const MessageLayout& act = layout_of<ActCommand>();
  const std::uint64_t two[] = {100, 200};
  CountedContracts counted;
  const Encoded e = pack(act, two, 3);
  LONGS_EQUAL(1, counted.since_start());
  RawFields back{};
  unpack(act, e.frame, back);
  LONGS_EQUAL(100, back[0]);
  LONGS_EQUAL(200, back[1]);
  LONGS_EQUAL(0, back[2]);
}

TEST(CodecContracts, UnpackIntoTooSmallAViewIsReportedAndFillsIt) {
  const MessageLayout& act = layout_of<ActCommand>();
  const std::uint64_t four[] = {1, 2, 3, 4};
  const Encoded e = pack(act, four, 0);
  std::uint64_t one[1] = {0};
  CountedContracts counted;
  unpack(act, e.frame, one);
  LONGS_EQUAL(1, counted.since_start());
  LONGS_EQUAL(1, one[0]);
}

TEST(CodecContracts, RangesOfAFrameOfAnotherLengthAreReported) {
  const MessageLayout& act = layout_of<ActCommand>();
  CanFrame shorter = encode(ActCommand{}, 0).frame;
  shorter.dlc = 4;
  CountedContracts counted;
  (void)check_ranges(act, shorter);
  LONGS_EQUAL(1, counted.since_start());
}

TEST(CodecContracts, ScalingOutsideItsRangeIsReportedAndDefined) {
  CountedContracts counted;
  // A zero scale would divide by zero: reported, and 0.
  CHECK(0.0f == steps_to_float(5, 0));
  LONGS_EQUAL(1, counted.since_start());
  // Steps beyond 2^62: reported, and still a finite float (the shifts held in range).
  const float huge = steps_to_float(std::numeric_limits<std::int64_t>::max(), 1);
  LONGS_EQUAL(2, counted.since_start());
  CHECK(huge > 4.0e18f && huge < 5.0e18f);
  // |x * n| >= 2^60 (the codec saturates before it calls): reported, no undefined shift.
  (void)scaled_steps(1.0e20f, 1000);
  LONGS_EQUAL(3, counted.since_start());
  (void)scaled_steps(std::numeric_limits<float>::infinity(), 1);
  LONGS_EQUAL(4, counted.since_start());
  (void)scaled_steps(0x1p50f, 1000);  // 2^50 * 1000 > 2^59.9: the bound is 2^(60 - 10)
  LONGS_EQUAL(5, counted.since_start());
  // Inside every contract: exact, nothing reported (up to 2^58 with one step a unit).
  LONGLONGS_EQUAL(1234, scaled_steps(1.234f, 1000));
  LONGLONGS_EQUAL(std::int64_t{1} << 40, nearest_integer(0x1p40f));
  LONGLONGS_EQUAL(-(std::int64_t{1} << 58), nearest_integer(-0x1p58f));
  LONGLONGS_EQUAL((std::int64_t{1} << 39) * 1000, scaled_steps(0x1p39f, 1000));
  LONGS_EQUAL(5, counted.since_start());
}
