// Known-bad image: reads a message's name at run time, which links the message table's
// descriptions (kMessages with its names, comments and doubles); the flight image's check
// (FORBID_SYMBOLS of the descriptions) must name them.
#include <cstddef>

#include "firmware/app/baremetal/startup.hpp"
#include "firmware/protocol/table.hpp"

namespace {
volatile std::size_t g_index = 3;
}

extern "C" int auv_app_main() {
  return static_cast<int>(auv::protocol::kMessages[g_index].name.size());
}
