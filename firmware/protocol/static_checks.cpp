// Compile-time check that every typed message matches its table entry, so a struct that
// drifts from the table fails the library build rather than the first user's.
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/messages.hpp"

namespace auv::protocol {
namespace {

template <class... Ms>
constexpr bool all_match() {
  return (fields_match_table<Ms>() && ...);
}

static_assert(
    all_match<CmdMode, CmdPath, CmdParam, CmdSeal, CmdFreshness, CmdAck, Sync, ActCommand,
              NavPosition, NavDepth, NavAttitude, NavBodyVelocity, NavBodyRates, NavGroundVelocity,
              NavSeal, NavOrigin, NavFreshness, NodeStatus, NodeRxErrors, NodeRxContent,
              NodeRxSequence, NodeAbort, NodeHealth, NodeFreshness, NodeAuth, TlmTracking,
              TlmAdaptive, TlmSteering, TlmGuidance, TlmHeading, TlmControl, NodeSeal>(),
    "a message struct does not match its table entry");

// Every table entry has a struct: 32 structs above, 32 entries.
static_assert(kMessageCount == 32, "a table message has no typed struct above");

}  // namespace
}  // namespace auv::protocol
