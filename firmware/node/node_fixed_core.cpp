// The node on the fixed-point core: node_impl.hpp's definitions instantiated for
// core::FixedCoreAutopilot.
#include "firmware/node/node_fixed_core.hpp"

#include "firmware/node/node_impl.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

template class BasicNode<core::FixedCoreAutopilot>;

}  // namespace auv::node::inline AUV_CORE_VARIANT
