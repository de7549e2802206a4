// The node on the fixed-point core (issue 12): the same node (node.hpp) with
// core::FixedCoreAutopilot in the float core's place, so that the Q15.16 core flies behind
// the node's modes, watchdog, supervision, mission window and output stage, over any bus.
// The node itself stays float code here (its codec and parameters; docs/fixed-point.md).
#pragma once

#include "firmware/core/fixed/fixed_core_autopilot.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/node/node.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

using FixedCoreNode = BasicNode<core::FixedCoreAutopilot>;
extern template class BasicNode<core::FixedCoreAutopilot>;

}  // namespace auv::node::inline AUV_CORE_VARIANT
