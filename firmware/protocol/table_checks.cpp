// Compile-time proof that the message table is self-consistent. A table edit that breaks a
// rule below fails the build of auv_protocol with the rule's message.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/layout.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/seal.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol {
namespace {

constexpr bool ids_ascending_and_standard() {
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    if (kMessages[i].id > kMaxStandardId) {
      return false;
    }
    if (i > 0 && kMessages[i - 1].id >= kMessages[i].id) {
      return false;
    }
  }
  return true;
}

constexpr bool message_names_unique() {
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    for (std::size_t j = i + 1; j < kMessageCount; ++j) {
      if (kMessages[i].name == kMessages[j].name) {
        return false;
      }
    }
  }
  return true;
}

constexpr bool signal_fits(const Signal& s, std::uint8_t dlc) {
  if (s.length < 1 || s.length > 32 || s.start_bit + s.length > 8 * dlc) {
    return false;
  }
  if (!(s.factor > 0.0) || !(s.min <= s.max) || s.name.empty()) {
    return false;
  }
  if (s.kind == SignalKind::Float32) {
    // in_range checks a float signal for finiteness alone: it must span every finite float.
    constexpr double kFloatMax = static_cast<double>(std::numeric_limits<float>::max());
    return s.length == 32 && s.factor == 1.0 && s.offset == 0.0 && s.min == -kFloatMax &&
           s.max == kFloatMax;
  }
  // The valid raw range must be exactly representable: min and max on the grid of the
  // factor, inside what the bits can hold.
  const double min_steps = (s.min - s.offset) / s.factor;
  const double max_steps = (s.max - s.offset) / s.factor;
  if (raw_min(s) != derived_raw_min(s) || raw_max(s) != derived_raw_max(s)) {
    return false;  // the stored range is not the one the description gives (with_raw_range)
  }
  // The codec scales in integers only: the factor's inverse and the offset in steps whole.
  const IntegerScale scale = integer_scale(s);
  if (!scale.exact || s.steps_per_unit != scale.steps_per_unit ||
      s.offset_steps != scale.offset_steps) {
    return false;
  }
  const double min_error = min_steps - static_cast<double>(raw_min(s));
  const double max_error = max_steps - static_cast<double>(raw_max(s));
  if (min_error > 1e-6 || min_error < -1e-6 || max_error > 1e-6 || max_error < -1e-6) {
    return false;
  }
  return raw_min(s) >= representable_min(s) && raw_max(s) <= representable_max(s);
}

constexpr bool layout_valid(const Message& m) {
  if (m.dlc < 2 || m.dlc > kMaxDlc || m.signals.empty() || m.signals.size() > kMaxSignals) {
    return false;
  }
  if (m.sender == m.receiver || m.name.empty()) {
    return false;
  }
  std::uint64_t used = (std::uint64_t{1} << kPayloadStartBit) - 1u;  // the E2E header
  std::uint8_t previous_start = 0;
  for (const Signal& s : m.signals) {
    if (!signal_fits(s, m.dlc) || s.start_bit < kPayloadStartBit || s.start_bit < previous_start) {
      return false;
    }
    const std::uint64_t field = ((std::uint64_t{1} << s.length) - 1u) << s.start_bit;
    if ((used & field) != 0) {
      return false;
    }
    used |= field;
    previous_start = s.start_bit;
    for (const Signal& other : m.signals) {
      if (&other != &s && other.name == s.name) {
        return false;
      }
    }
    for (const ValueName& v : s.values) {
      if (v.raw < raw_min(s) || v.raw > raw_max(s) || v.name.empty()) {
        return false;
      }
    }
  }
  // The last byte must carry something, or the DLC is longer than it needs to be.
  return (used >> (8u * (m.dlc - 1u))) != 0;
}

constexpr bool all_layouts_valid() {
  for (const Message& m : kMessages) {
    if (!layout_valid(m)) {
      return false;
    }
  }
  for (const Signal& s : kHeaderSignals) {
    if (!signal_fits(s, 2)) {
      return false;
    }
  }
  return true;
}

/// Every message belongs to one seal of the same sender; every seal has 1..16 members, is
/// 8 bytes of `freshness` (4 bits at 12), `members` (16 bits at 16, valid 1..2^n - 1) and
/// `tag` (32 bits at 32); the seals are the three streams, in Stream's order.
constexpr bool groups_valid() {
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    const Message& m = kMessages[i];
    if (seal::is_seal(m)) {
      const std::size_t n = seal::member_count(i);
      if (n < 1 || n > seal::kMaxMembers || m.dlc != 8 || m.signals.size() != 3) {
        return false;
      }
      const Signal& freshness = m.signals[0];
      const Signal& members = m.signals[1];
      const Signal& tag = m.signals[2];
      if (freshness.name != "freshness" || freshness.start_bit != 12 || freshness.length != 4 ||
          members.name != "members" || members.start_bit != 16 || members.length != 16 ||
          members.min != 1.0 || members.max != static_cast<double>((1u << n) - 1u) ||
          tag.name != "tag" || tag.start_bit != 32 || tag.length != 32) {
        return false;
      }
      continue;
    }
    // By index, not pointer: GCC's ASan build refuses to compare addresses of globals in a
    // constant expression.
    const std::size_t sealer = message_index(m.sealed_by);
    if (sealer >= kMessageCount || !seal::is_seal(kMessages[sealer]) ||
        kMessages[sealer].sender != m.sender) {
      return false;
    }
  }
  return seal::kStreamSeals[static_cast<std::size_t>(Stream::Cmd)] == ids::kCmdSeal &&
         seal::kStreamSeals[static_cast<std::size_t>(Stream::Nav)] == ids::kNavSeal &&
         seal::kStreamSeals[static_cast<std::size_t>(Stream::Node)] == ids::kNodeSeal &&
         seal::freshness_member(message_index(ids::kCmdSeal)) ==
             message_index(ids::kCmdFreshness) &&
         seal::freshness_member(message_index(ids::kNavSeal)) ==
             message_index(ids::kNavFreshness) &&
         seal::freshness_member(message_index(ids::kNodeSeal)) ==
             message_index(ids::kNodeFreshness);
}

// NAV_POSITION's north and east ranges are what kNavPositionLimit_m says (messages.hpp).
constexpr bool nav_position_limit_matches() {
  const Message& m = kMessages[message_index(ids::kNavPosition)];
  int found = 0;
  for (const Signal& s : m.signals) {
    if (s.name == "north_m" || s.name == "east_m") {
      // Within a millimetre: the limit is a float, the table's range a double.
      const double d = s.max - static_cast<double>(kNavPositionLimit_m);
      found += d < 1e-3 && d > -1e-3 && s.min == -s.max ? 1 : 0;
    }
  }
  return found == 2;
}

// The run-time layouts (layout.hpp) say what the descriptions say, message for message.
constexpr bool run_time_layouts_match() {
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    const Message& m = kMessages[i];
    const MessageLayout& l = kLayouts[i];
    if (l.id != m.id || kMessageIds[i] != m.id || l.dlc != m.dlc || l.sealed_by != m.sealed_by ||
        l.sender != m.sender || l.receiver != m.receiver || l.signal_count != m.signals.size()) {
      return false;
    }
    const std::span<const SignalLayout> signals = signals_of(l);
    for (std::size_t k = 0; k < m.signals.size(); ++k) {
      const Signal& s = m.signals[k];
      const SignalLayout& t = signals[k];
      if (t.start_bit != s.start_bit || t.length != s.length || t.kind != s.kind ||
          t.raw_min != s.valid_raw_min || t.raw_max != s.valid_raw_max ||
          t.steps_per_unit != s.steps_per_unit || t.offset_steps != s.offset_steps) {
        return false;
      }
    }
    if (find_layout(m.id) != &l || seal::is_seal(l) != seal::is_seal(m)) {
      return false;
    }
  }
  return find_layout(0x7FF) == nullptr;
}

static_assert(ids_ascending_and_standard(), "ids must be 11-bit and listed in ascending order");
static_assert(message_names_unique(), "message names must be unique");
static_assert(all_layouts_valid(),
              "every signal must fit its DLC after the E2E header, without overlap, with a "
              "range that is on its grid and representable, and a unique name");
static_assert(nav_position_limit_matches(),
              "kNavPositionLimit_m must be NAV_POSITION's north_m and east_m range (+-)");
static_assert(run_time_layouts_match(),
              "layout.hpp's layouts must carry the table's ids, lengths, seals and signals");
static_assert(groups_valid(),
              "every message must name a seal of its own sender; a seal has 1..16 members and "
              "the freshness/members/tag layout; one *_FRESHNESS member per stream");

}  // namespace
}  // namespace auv::protocol
