// CppUTest glue for protocol types (found by argument-dependent lookup), and what the
// receive-side tests share: a stranger's well-formed frame and a genuine NAV sender.
#pragma once

#include <cstdint>
#include <string>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/status.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/protocol/reference.hpp"
#include "tests/support/bus_key.hpp"

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/SimpleString.h>
#include <CppUTest/TestHarness.h>

namespace auv::protocol {
inline SimpleString StringFrom(RxStatus status) {
  return SimpleString(std::string(to_string(status)).c_str());
}
}  // namespace auv::protocol

namespace auv::test {

/// A frame of id/dlc with the given payload word and a correct E2E header: what a stranger
/// who knows the (public) CRC can put on the bus.
inline protocol::CanFrame well_formed(std::uint16_t id, std::uint8_t dlc, std::uint64_t word,
                                      std::uint8_t counter) {
  protocol::CanFrame frame{id, dlc, {}};
  for (unsigned i = 0; i < 8; ++i) {
    frame.data[i] = static_cast<std::uint8_t>(word >> (8 * i));
  }
  frame.data[1] = static_cast<std::uint8_t>((frame.data[1] & 0xF0) | counter);
  frame.data[0] = ::reference::e2e_crc(frame);
  return frame;
}

/// The tick a SYNC frame carries.
inline std::uint32_t tick_of(const protocol::CanFrame& f) {
  return static_cast<std::uint32_t>(protocol::bits::extract(protocol::bits::load(f), 16, 32));
}

/// The sim's side: SYNC and NAV_DEPTH per tick, then NAV_SEAL (after NAV_FRESHNESS when a
/// sync is due: the stream's first group, and after a raise), with its own store.
struct Sender {
  explicit Sender(const crypto::CmacKey& key = test_bus_key())
      : tx(key, store, protocol::Node::Sim) {}
  Sender(const crypto::CmacKey& key, hal::RamFreshnessStore& shared)
      : tx(key, shared, protocol::Node::Sim) {}
  hal::RamFreshnessStore store;
  protocol::TxSequencer tx;
  protocol::CanFrame sync(std::uint32_t tick) { return tx.encode(protocol::Sync{tick}).frame; }
  protocol::CanFrame depth(float depth_m) {
    return tx.encode(protocol::NavDepth{depth_m, true}).frame;
  }
  protocol::SealFrames seal() { return tx.seal(protocol::ids::kNavSeal); }
};

}  // namespace auv::test

/// CHECK_EQUAL evaluates its second argument again to print it: check a call once.
#define EXPECT_STATUS(expected, call)               \
  do {                                              \
    const auv::protocol::RxStatus status_ = (call); \
    CHECK_EQUAL((expected), status_);               \
  } while (false)
