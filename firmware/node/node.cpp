// The node on the float core: node_impl.hpp's definitions instantiated for core::Autopilot.
#include "firmware/node/node.hpp"

#include "firmware/node/node_impl.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

template class BasicNode<core::Autopilot>;

}  // namespace auv::node::inline AUV_CORE_VARIANT
