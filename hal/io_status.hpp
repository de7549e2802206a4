// The outcome of every HAL operation, after libcyphal's media layer: done, not now, failed.
#pragma once

#include <cstdint>

namespace auv::hal {

enum class [[nodiscard]] IoStatus : std::uint8_t{
    kOk = 0,  ///< done
    /// Not done, and nothing is wrong: a transmit queue is full (send) or nothing arrived
    /// before the deadline (receive). Call again later; no fault, no counter beyond the
    /// back end's own.
    kLater,
    /// Not done, and waiting alone will not help: a malformed frame was handed in, the
    /// interface is down, the socket failed. The back end's counters say more.
    kError,
};

}  // namespace auv::hal
