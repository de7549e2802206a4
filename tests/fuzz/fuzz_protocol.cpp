// libFuzzer target: random frames into every typed decoder and one receive checker.
//
// Input: a sequence of 12-byte records, each one frame:
//   [0..1] id, little-endian, 16 bits (so foreign ids above 0x7FF occur)
//   [2]    dlc code 0..255 (codes above 8 occur)
//   [3]    flags: bit 0 = write the correct E2E CRC, so the fuzzer gets past the CRC into
//          the counter, range, holding and scaling paths; bit 1 = instead, a well-formed
//          sender's frame: the table message at id low byte % count, its DLC, the data
//          bytes with a correct E2E header from the sender's counter, joining the sender's
//          open group; a seal then seals the sender's open group with the test bus key's
//          tag and the stream's freshness value (so groups commit, through the tag path)
//   [4..11] data bytes
// Properties checked on every frame (abort() on violation, which libFuzzer reports):
//   - both receivers (the node's, the simulator's) agree with the stateless checks (plus
//     holding, seals and freshness), and their counters add up with the frames they hold;
//   - a seal not made with the key never releases anything;
//   - whatever a seal releases is well formed, of that seal's group, in member order; a
//     seal the sender made releases exactly the frames it sealed;
//   - a frame the checker accepts, decode<M> of its type accepts too, and vice versa for
//     the stateless checks; decode<M> of every other type says kUnknownId;
//   - a decoded message re-encodes without saturation, and decoding that again gives the
//     same values (the codec is a projection onto the wire grid).
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/seal.hpp"
#include "firmware/protocol/signal_codec.hpp"
#include "firmware/protocol/table.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/support/bus_key.hpp"

namespace {

using namespace auv::protocol;

void require_at(bool condition, const char* what, int line) {
  if (!condition) {
    std::fprintf(stderr, "property violated (fuzz_protocol.cpp:%d): %s\n", line, what);
    std::abort();
  }
}
#define require(condition) require_at((condition), #condition, __LINE__)

/// The bits of every field of a message, in table order (a float as its bit pattern, so
/// that -0.0f and 0.0f differ).
template <class M>
RawFields field_bits(const M& message) {
  RawFields bits{};
  std::size_t i = 0;
  M::visit(message, [&](const auto& field) {
    using T = std::remove_cvref_t<decltype(field)>;
    if constexpr (std::is_same_v<T, float>) {
      bits[i++] = std::bit_cast<std::uint32_t>(field);
    } else {  // bool, enum, integer
      bits[i++] = static_cast<std::uint64_t>(field);
    }
  });
  return bits;
}

template <class M>
void exercise(const CanFrame& frame, RxStatus stateless) {
  const Decoded<M> decoded = decode<M>(frame);
  if (frame.id != M::kId) {
    require(decoded.status == RxStatus::kUnknownId);
    return;
  }
  require(decoded.status == stateless);
  if (!decoded.ok()) {
    return;
  }
  const Encoded again = encode(decoded.message, decoded.counter);
  require(!again.saturated());
  require(again.frame.id == frame.id && again.frame.dlc == frame.dlc);
  const Decoded<M> twice = decode<M>(again.frame);
  require(twice.ok() && twice.counter == decoded.counter);
  require(field_bits(decoded.message) == field_bits(twice.message));
}

template <class... Ms>
void exercise_all(const CanFrame& frame, RxStatus stateless) {
  (exercise<Ms>(frame, stateless), ...);
}

bool same_frame(const CanFrame& a, const CanFrame& b) {
  return a.id == b.id && a.dlc == b.dlc && std::memcmp(a.data.data(), b.data.data(), a.dlc) == 0;
}

/// A well-formed sender whose payloads are the fuzzer's: the streams' freshness values and
/// open groups, sealed with the test bus key (so the tag path runs, not only the refusals).
struct Sender {
  std::array<std::uint32_t, seal::kStreamCount> next{1, 1, 1};  // per stream, from 1
  std::array<CanFrame, kMessageCount> last{};
  std::array<bool, kMessageCount> open{};

  /// A member frame joins its group; a seal seals its open group (members = 0 if empty).
  CanFrame make(std::size_t index, const std::uint8_t* bytes) {
    const Message& m = kMessages[index];
    CanFrame f{m.id, m.dlc, {}};
    std::memcpy(f.data.data(), bytes, f.data.size());
    const std::size_t group = seal::kPlaces[index].seal_index;
    const std::size_t stream = seal::stream_of(group);
    const std::uint32_t value = next[stream];
    const auto counter = static_cast<std::uint8_t>(value & e2e::kCounterMask);
    if (!seal::is_seal(m)) {
      e2e::protect(f, counter);
      last[index] = f;
      open[index] = true;
      return f;
    }
    std::uint64_t members = 0;
    for (std::size_t i = 0; i < kMessageCount; ++i) {
      if (i != index && seal::kPlaces[i].seal_index == index && open[i]) {
        members |= std::uint64_t{1} << seal::kPlaces[i].position;
      }
    }
    std::uint64_t word = bits::insert(bits::load(f), 12, 4, (value >> 4) & 0xFu);
    word = bits::insert(word, 16, 16, members);
    bits::store(word, f);
    e2e::protect(f, counter);
    seal::Digest digest(auv::test::test_bus_key(), value, f);
    for (std::size_t i = 0; i < kMessageCount; ++i) {
      if (i != index && seal::kPlaces[i].seal_index == index && open[i]) {
        digest.add(last[i]);
      }
    }
    word = bits::insert(word, 32, 32, digest.tag());
    bits::store(word, f);
    e2e::protect(f, counter);
    ++next[stream];
    return f;
  }
  /// The frames the last seal of index covered, in member order (then closes the group).
  std::size_t sealed(std::size_t index, std::array<CanFrame, seal::largest_group()>& out) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < kMessageCount; ++i) {
      if (i != index && seal::kPlaces[i].seal_index == index && open[i]) {
        out[n++] = last[i];
        open[i] = false;
      }
    }
    return n;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kRecord = 12;
  // The node's receiver (CMD and NAV streams) and the simulator's (NODE): every frame goes
  // to both, and the properties hold for each.
  auv::hal::RamFreshnessStore node_store;
  auv::hal::RamFreshnessStore sim_store;
  RxChecker node_checker(auv::test::test_bus_key(), node_store, Node::Autopilot);
  RxChecker sim_checker(auv::test::test_bus_key(), sim_store, Node::Sim);
  Sender sender;
  std::uint32_t frames = 0;
  for (std::size_t at = 0; at + kRecord <= size; at += kRecord) {
    const std::uint8_t* record = data + at;
    CanFrame frame;
    frame.id = static_cast<std::uint32_t>(record[0] | (record[1] << 8));
    frame.dlc = record[2];
    std::memcpy(frame.data.data(), record + 4, frame.data.size());
    const bool from_sender = (record[3] & 0x02) != 0;
    const std::size_t sender_index = record[0] % kMessageCount;
    if (from_sender) {
      frame = sender.make(sender_index, record + 4);
    } else if ((record[3] & 0x01) != 0 && frame.id <= kMaxStandardId && frame.dlc >= 1 &&
               frame.dlc <= kMaxDlc) {
      frame.data[0] = e2e::compute_crc(frame);
    }

    const RxStatus stateless = verify(frame);
    ++frames;
    const Message* spec = find_message(frame.id);
    std::array<CanFrame, seal::largest_group()> sealed{};
    const bool sender_sealed = from_sender && seal::is_seal(kMessages[sender_index]);
    const std::size_t n = sender_sealed ? sender.sealed(sender_index, sealed) : 0;
    for (const bool at_node : {true, false}) {
      RxChecker* checker = at_node ? &node_checker : &sim_checker;
      const RxStatus checked = checker->check(frame);
      // The checker adds holding, seals and freshness to the stateless checks.
      if (stateless != RxStatus::kOk) {
        require(checked == stateless);
      } else if (seal::is_seal(*spec)) {
        require(checked == RxStatus::kOk || checked == RxStatus::kBadSeal ||
                checked == RxStatus::kRepeatedCounter || checked == RxStatus::kSkippedCounter);
      } else {
        // A member of a stream this side does not receive is never held.
        const Message& seal_spec = kMessages[seal::kPlaces[message_index(frame.id)].seal_index];
        const bool received = seal_spec.receiver == (at_node ? Node::Autopilot : Node::Sim);
        require(checked == RxStatus::kPending || checked == RxStatus::kRepeatedCounter ||
                (checked == RxStatus::kSkippedCounter && !received));
      }
      const RxCounters& c = checker->counters();
      require(c.accepted + c.rejected() + checker->held() == frames);
      // Only a seal releases frames: its group's, in member order, each well formed.
      require(checker->committed().empty() || checked == RxStatus::kOk);
      std::size_t previous = 0;
      for (const CommittedFrame& committed : checker->committed()) {
        const CanFrame& f = committed.frame();
        const std::size_t index = message_index(f.id);
        require(index < kMessageCount && !seal::is_seal(kMessages[index]));
        require(seal::kPlaces[index].seal_index == message_index(frame.id));
        require(verify(f) == RxStatus::kOk);
        require(&committed == checker->committed().data() ||
                seal::kPlaces[index].position > previous);
        previous = seal::kPlaces[index].position;
      }
      // A seal the fuzzer did not make through the sender (without the key's tag) never
      // releases anything; one the sender made releases exactly what it sealed.
      require(checked != RxStatus::kOk || sender_sealed);
      if (sender_sealed && checked == RxStatus::kOk) {
        require(checker->committed().size() == n);
        for (std::size_t i = 0; i < n; ++i) {
          require(same_frame(checker->committed()[i], sealed[i]));
        }
      }
    }

    exercise_all<CmdMode, CmdPath, CmdParam, CmdSeal, CmdFreshness, CmdAck, Sync, ActCommand,
                 NavPosition, NavDepth, NavAttitude, NavBodyVelocity, NavBodyRates,
                 NavGroundVelocity, NavSeal, NavOrigin, NavFreshness, NodeStatus, NodeRxErrors,
                 NodeRxContent, NodeRxSequence, NodeAbort, NodeHealth, NodeFreshness, NodeAuth,
                 TlmTracking, TlmAdaptive, TlmSteering, TlmGuidance, TlmHeading, TlmControl,
                 NodeSeal>(frame, stateless);
  }
  return 0;
}
