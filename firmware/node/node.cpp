// The node on the float core: node_impl.hpp's definitions instantiated for core::Autopilot.
#include "firmware/node/node.hpp"

#include "firmware/core/guidance/los.hpp"
#include "firmware/node/node_impl.hpp"
#include "firmware/node/node_real.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

template class BasicNode<core::Autopilot>;

// Parameter 3's range (node_parameters.hpp, compiled in float) is this build's core's too.
static_assert(real_of(kLookaheadFactorMin) == core::guidance::kLookaheadFactorMin &&
              real_of(kLookaheadFactorMax) == core::guidance::kLookaheadFactorMax);

}  // namespace auv::node::inline AUV_CORE_VARIANT
