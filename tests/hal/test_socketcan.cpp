// The SocketCAN back end without a bus: frame conversion both ways, error frames, the
// kernel filter list (and that it keeps 29-bit frames out), open errors, an unopened bus.
#include <linux/can.h>
#include <linux/can/error.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <string>

#include "hal/linux/linux_clock.hpp"
#include "hal/linux/socketcan_bus.hpp"
#include "hal/linux/socketcan_frames.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::hal;
namespace sc = auv::hal::socketcan;

namespace {

/// The kernel's CAN_RAW match rule (net/can/af_can.c): received id & mask == filter id & mask.
bool kernel_accepts(const can_filter& f, canid_t received) {
  return (received & f.can_mask) == (f.can_id & f.can_mask);
}

}  // namespace

TEST_GROUP(SocketCanFrames){};

TEST(SocketCanFrames, OurFrameBecomesAClassicDataFrame) {
  CanFrame in;
  in.id = 0x115;
  in.dlc = 8;
  for (std::uint8_t i = 0; i < 8; ++i) {
    in.data[i] = static_cast<std::uint8_t>(0xA0 + i);
  }
  can_frame out{};
  CHECK_TRUE(sc::to_kernel(in, out));
  LONGS_EQUAL(0x115, out.can_id);  // no EFF / RTR / ERR flag
  LONGS_EQUAL(8, out.len);
  MEMCMP_EQUAL(in.data.data(), out.data, 8);
}

TEST(SocketCanFrames, OnlyClassicElevenBitFramesGoOut) {
  can_frame out{};
  CanFrame in;
  in.id = 0x800;
  CHECK_FALSE(sc::to_kernel(in, out));
  in.id = 0x100;
  in.dlc = 9;
  CHECK_FALSE(sc::to_kernel(in, out));
}

TEST(SocketCanFrames, AReceivedDataFrameComesBackAsIs) {
  can_frame in{};
  in.can_id = 0x7FF;
  in.len = 3;
  in.data[0] = 1;
  in.data[2] = 3;
  CanFrame out;
  CHECK_TRUE(sc::from_kernel(in, out) == sc::Received::kData);
  LONGS_EQUAL(0x7FF, out.id);
  LONGS_EQUAL(3, out.dlc);
  LONGS_EQUAL(3, out.data[2]);
}

TEST(SocketCanFrames, ExtendedAndRemoteFramesCannotPassForOurIds) {
  // A 29-bit frame with id 0x100 must not be read as ACT_COMMAND.
  can_frame in{};
  in.can_id = 0x100 | CAN_EFF_FLAG;
  in.len = 8;
  CanFrame out;
  CHECK_TRUE(sc::from_kernel(in, out) == sc::Received::kForeign);
  CHECK(out.id > 0x7FF);
  in.can_id = 0x100 | CAN_RTR_FLAG;
  CHECK_TRUE(sc::from_kernel(in, out) == sc::Received::kForeign);
  CHECK(out.id > 0x7FF);
}

TEST(SocketCanFrames, ErrorFramesReportBusOffRestartAndOverflow) {
  can_frame in{};
  in.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  in.len = CAN_ERR_DLC;
  CanFrame out;
  CHECK_TRUE(sc::from_kernel(in, out) == sc::Received::kError);
  sc::ErrorEvent e = sc::decode_error(in);
  CHECK_TRUE(e.bus_off);
  CHECK_FALSE(e.restarted);
  in.can_id = CAN_ERR_FLAG | CAN_ERR_RESTARTED;
  e = sc::decode_error(in);
  CHECK_FALSE(e.bus_off);
  CHECK_TRUE(e.restarted);
  in.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  in.data[1] = CAN_ERR_CRTL_RX_OVERFLOW;
  CHECK_TRUE(sc::decode_error(in).rx_overflow);
}

TEST_GROUP(SocketCanFilters){};

TEST(SocketCanFilters, KernelFiltersMatchOurIdsAndOnlyDataFrames) {
  const CanFilter ours[] = {{0x110, 0x7F8}, {0x080, 0x7FF}};
  std::array<can_filter, kMaxCanFilters> kernel{};
  LONGS_EQUAL(2, sc::build_kernel_filters(ours, kernel));
  CHECK_TRUE(kernel_accepts(kernel[0], 0x113));
  CHECK_FALSE(kernel_accepts(kernel[0], 0x118));
  CHECK_TRUE(kernel_accepts(kernel[1], 0x080));
  CHECK_FALSE(kernel_accepts(kernel[1], 0x081));
  CHECK_FALSE(kernel_accepts(kernel[0], 0x113 | CAN_EFF_FLAG));
  CHECK_FALSE(kernel_accepts(kernel[1], 0x080 | CAN_RTR_FLAG));
}

TEST(SocketCanFilters, AnEmptyListAcceptsEveryElevenBitDataFrame) {
  std::array<can_filter, kMaxCanFilters> kernel{};
  LONGS_EQUAL(1, sc::build_kernel_filters({}, kernel));
  CHECK_TRUE(kernel_accepts(kernel[0], 0x000));
  CHECK_TRUE(kernel_accepts(kernel[0], 0x7FF));
  CHECK_FALSE(kernel_accepts(kernel[0], 0x100 | CAN_EFF_FLAG));
}

TEST(SocketCanFilters, MoreFiltersThanRoomAreRefused) {
  const CanFilter ours[kMaxCanFilters + 1] = {};
  std::array<can_filter, kMaxCanFilters + 4> kernel{};
  LONGS_EQUAL(0, sc::build_kernel_filters(ours, kernel));
  std::array<can_filter, 1> small{};
  const CanFilter two[] = {{1, 0x7FF}, {2, 0x7FF}};
  LONGS_EQUAL(0, sc::build_kernel_filters(two, small));
}

TEST_GROUP(SocketCanOpen) {
  SocketCanBus bus;
};

TEST(SocketCanOpen, AMissingInterfaceIsReportedAsMissingWithTheRemedy) {
  const SocketCanBus::OpenResult r = bus.open("nocan7");
  CHECK_FALSE(r.ok());
  CHECK_TRUE(r.error == SocketCanBus::OpenError::kNoSuchInterface);
  CHECK(std::string(SocketCanBus::describe(r.error)).find("ip link add dev vcan0 type vcan") !=
        std::string::npos);
  CHECK_FALSE(bus.is_open());
}

TEST(SocketCanOpen, ANameLongerThanTheKernelTakesIsRefused) {
  CHECK_TRUE(bus.open("a_very_long_interface_name0").error ==
             SocketCanBus::OpenError::kNameTooLong);
}

TEST(SocketCanOpen, AnInterfaceThatIsNotCanDoesNotOpen) {
  // "lo" exists everywhere. Without kernel CAN the socket is refused; with it, the bind.
  const SocketCanBus::OpenResult r = bus.open("lo");
  CHECK_FALSE(r.ok());
  CHECK_TRUE(r.error == SocketCanBus::OpenError::kNoCanSupport ||
             r.error == SocketCanBus::OpenError::kBind);
  CHECK(r.errno_value != 0);
}

TEST(SocketCanOpen, AnUnopenedBusFailsEveryCallAndCountsTheSends) {
  CanFrame f;
  f.id = 0x100;
  f.dlc = 8;
  CHECK_TRUE(bus.send(f) == IoStatus::kError);
  CHECK_TRUE(bus.receive(f, 0) == IoStatus::kError);
  CHECK_TRUE(bus.set_filters({}) == IoStatus::kError);
  LONGS_EQUAL(1, bus.counters().tx_errors);
}

TEST_GROUP(LinuxClock){};

TEST(LinuxClock, SleepsToAnAbsoluteDeadlineAndIsMonotonic) {
  LinuxClock clock;
  const Micros start = clock.now_us();
  clock.sleep_until(start + 2000);
  const Micros woke = clock.now_us();
  CHECK(woke >= start + 2000);
  CHECK(woke < start + 2'000'000);  // not absurdly late
  clock.sleep_until(start);         // passed: at once
  CHECK(clock.now_us() - woke < 1'000'000);
  CHECK(monotonic_now_us() >= woke);
}
