// protocol_dbc_samples: one frame of every message, encoded by the firmware codec with
// known values, printed as a `candump -L` log; each seal seals the members printed since
// the seal before it, with a given freshness value, its tag under the test bus key
// (tests/support/bus_key.hpp). decode_with_dbc_test decodes them with an independent DBC
// reader, an independent CRC-8 and an independent AES-CMAC (which must call every seal ok)
// and compares with dbc_samples.expected, written by hand (the tags as the independent
// decoder computes them).
#include <array>
#include <cstdio>

#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/seal.hpp"
#include "tests/support/bus_key.hpp"

namespace {

using namespace auv::protocol;

int failures = 0;
std::array<CanFrame, kMessageCount> last{};  // the latest frame of each member ...
std::array<bool, kMessageCount> open{};      // ... not sealed yet

void emit(const CanFrame& frame, unsigned counter) {
  std::printf("(%u.000000) can0 %03X#", counter, static_cast<unsigned>(frame.id));
  for (unsigned i = 0; i < frame.dlc; ++i) {
    std::printf("%02X", frame.data[i]);
  }
  std::printf("\n");
}

template <class M>
void print(const M& message, unsigned counter) {
  const Encoded encoded = encode(message, static_cast<std::uint8_t>(counter));
  if (encoded.saturated()) {
    std::fprintf(stderr, "sample of id %03X saturated\n", static_cast<unsigned>(M::kId));
    ++failures;
  }
  const std::size_t index = message_index(M::kId);
  last[index] = encoded.frame;
  open[index] = true;
  emit(encoded.frame, counter);
}

/// The seal of the members printed since its last one, for freshness value `value`.
void print_seal(std::uint16_t seal_id, std::uint32_t value) {
  const std::size_t index = message_index(seal_id);
  std::array<std::uint64_t, 3> fields{(value >> 4) & 0xFu, 0, 0};
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    if (i != index && seal::kPlaces[i].seal_index == index && open[i]) {
      fields[1] |= 1u << seal::kPlaces[i].position;
    }
  }
  const auto c = static_cast<std::uint8_t>(value & 15u);
  seal::Digest digest(auv::test::test_bus_key(), value, pack(kLayouts[index], fields, c).frame);
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    if (i != index && seal::kPlaces[i].seal_index == index && open[i]) {
      digest.add(last[i]);
      open[i] = false;
    }
  }
  fields[2] = digest.tag();
  emit(pack(kLayouts[index], fields, c).frame, value & 15u);
}

}  // namespace

int main() {
  print(CmdMode{ModeRequest::Abort}, 0);
  print(CmdPath{255, PathSwitch::SegmentEnd}, 1);
  print(CmdParam{7, 2.5f}, 2);
  print(CmdFreshness{FreshnessKind::Sync, Stream::Cmd, 70}, 6);
  print_seal(ids::kCmdSeal, 70);  // the sync's value: the decoder takes it from there
  print(CmdAck{AckResult::ValueOutOfRange, CommandKind::Param, 9, 7, -1.25f}, 3);
  print(Sync{4000000000u}, 4);
  print(ActCommand{1500.0f, -1234.0f, 0.35f, -0.6f}, 5);
  print(NavPosition{123.456f, -7.89f, true}, 6);
  print(NavDepth{42.5f, true}, 7);
  print(NavAttitude{0.1234f, -0.5f, 3.1416f, true}, 8);
  print(NavBodyVelocity{1.8f, -0.02f, 0.0f, true}, 9);
  print(NavBodyRates{0.0123f, -0.0001f, 0.5f, false}, 10);
  print(NavGroundVelocity{0.25f, -1.5f, 0.001f, true}, 11);
  print(NavOrigin{105.0f, -3.0f, true}, 12);
  print(NavFreshness{FreshnessKind::Request, Stream::Node, 4294967295u}, 12);
  print_seal(ids::kNavSeal, 100);  // no sync: rebuilt from the 8 bits the seal carries
  print(NodeStatus{NodeMode::Run, 0x05, 1234, 56789, 3}, 12);
  print(NodeRxErrors{1, 2, 65535}, 13);
  print(NodeRxContent{4, 5, 6}, 14);
  print(NodeRxSequence{7, 8, 40000}, 15);
  print(NodeAbort{AbortReason::NavigationLost, AscentPhase::OpenLoop}, 13);
  print(NodeHealth{3, 1, 250, 7, 65535}, 14);
  print(NodeAuth{3, 65535, 2}, 5);
  print(TlmTracking{1.234f, -0.456f, 0.0123f}, 14);
  print(TlmAdaptive{1.5f, 0.25f, 1.2345f}, 15);
  print(TlmSteering{-0.1234567f, 0.0352f}, 0);
  print(TlmGuidance{1234567.8f, 20.5f, true}, 1);
  print(TlmHeading{-1.5708f, 0.25f, 3.1416f}, 2);
  print(TlmControl{525.4f, -0.0587f, 1.8f, true, true, false, true}, 3);
  print(NodeFreshness{FreshnessKind::Sync, Stream::Node, 0x12345}, 5);
  print_seal(ids::kNodeSeal, 0x12345);
  return failures == 0 ? 0 : 1;
}
