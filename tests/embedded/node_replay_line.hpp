// One line of the node replay per tick, written alike by the Cortex-M4F image and the host
// (node_replay_main.cpp, host_replay/node_replay_host.cpp), so that equal runs give equal
// text:
//
//   NODE <tick> <mode> <the ACT_COMMAND frame's 8 data bytes in hex>
//
// The frame as the node put it on the bus: E2E header, the four commands' raw steps.
#pragma once

#include <cstdint>

#include "firmware/app/baremetal/replay_line.hpp"
#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/enums.hpp"

namespace auv::test {

inline void format_node_line(baremetal::LineBuilder& line, std::uint32_t tick,
                             protocol::NodeMode mode, const protocol::CanFrame& act) {
  constexpr char kHex[] = "0123456789abcdef";
  line.text("NODE ");
  line.unsigned_decimal(tick);
  line.text(" ");
  line.unsigned_decimal(static_cast<std::uint32_t>(mode));
  line.text(" ");
  char byte_text[3] = {0, 0, 0};
  for (std::uint8_t i = 0; i < act.dlc && i < act.data.size(); ++i) {
    byte_text[0] = kHex[act.data[i] >> 4];
    byte_text[1] = kHex[act.data[i] & 0xFu];
    line.text(byte_text);
  }
  line.text("\n");
}

}  // namespace auv::test
