// ISO-TP receiver (isotp.hpp): one message at a time into a static buffer, flow control
// after the first frame and after every block, the consecutive frames' sequence checked,
// N_Cr timed from the last frame taken.
//
//   Receiver<2048> rx;
//   rx.configure({.rx_id = 0x6A0, .tx_id = 0x6A8});
//   const RxResult r = rx.on_frame(frame, now_us);
//   if (r.send_flow_control) send(r.flow_control);
//   if (r.outcome == RxOutcome::kComplete) use(rx.message());  // before the next frame
//   ... every tick: if (rx.poll(now_us) == RxOutcome::kTimeout) count it;
//
// What ISO 15765-2 prescribes, and this follows: a new single or first frame during a
// transfer drops the transfer and starts on the new message; a consecutive frame out of
// sequence drops the transfer; a first frame too long for the buffer is answered with an
// overflow flow control; consecutive frames with no transfer are ignored. Frames of the
// receive id that are not padded to 8 bytes, have a length the type cannot carry (a single
// frame of 0 or more than 7 bytes, a first frame of fewer than 8) or are not ISO-TP are
// ignored and change nothing. Anyone on the bus can drop a transfer this way (a first frame
// or a wrong consecutive frame); what arrives complete is vouched for by the message's own
// check (a CRC, and on an authenticated path its MAC), not by this layer.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/isotp.hpp"

namespace auv::protocol::isotp {

struct ReceiverConfig {
  std::uint32_t rx_id = 0;      ///< the sender's frames (standard id)
  std::uint32_t tx_id = 0;      ///< our flow control frames (standard id, != rx_id)
  std::uint8_t block_size = 0;  ///< consecutive frames per flow control, 0 = all
  std::uint8_t st_min_raw = 0;  ///< STmin byte asked of the sender (isotp.hpp)
  std::uint32_t timeout_us = kDefaultTimeoutUs;  ///< N_Cr > 0
};

enum class RxOutcome : std::uint8_t {
  kNotForUs,       ///< another id: nothing changed
  kInProgress,     ///< a frame of the message being received, taken
  kComplete,       ///< message() holds a whole message
  kIgnored,        ///< of our id but unusable now (see the banner): nothing changed
  kSequenceError,  ///< a consecutive frame out of order: the transfer is dropped
  kOverflow,       ///< a first frame longer than the buffer: refused with an overflow
  kTimeout,        ///< N_Cr passed without the next consecutive frame: the transfer is dropped
};

struct RxResult {
  RxOutcome outcome = RxOutcome::kNotForUs;
  bool interrupted = false;  ///< a new single or first frame dropped a transfer in progress
  bool send_flow_control = false;
  CanFrame flow_control{};
};

/// The receiver over a caller's buffer; Receiver<N> below owns one.
class ReceiverCore {
 public:
  explicit ReceiverCore(std::span<std::uint8_t> buffer) : buffer_(buffer) {}

  /// False (and the previous configuration kept) for ids beyond 11 bits, equal ids or a
  /// zero timeout.
  [[nodiscard]] bool configure(const ReceiverConfig& config);

  [[nodiscard]] RxResult on_frame(const CanFrame& frame, std::uint64_t now_us);

  /// kTimeout once when a transfer's N_Cr has passed (the transfer is then dropped);
  /// kInProgress while one runs; kNotForUs otherwise.
  [[nodiscard]] RxOutcome poll(std::uint64_t now_us);

  /// The last message completed; empty when none is, or once a new transfer began.
  [[nodiscard]] std::span<const std::uint8_t> message() const {
    return complete_ ? std::span<const std::uint8_t>(buffer_.data(), length_)
                     : std::span<const std::uint8_t>{};
  }
  [[nodiscard]] bool receiving() const { return receiving_; }
  [[nodiscard]] std::size_t capacity() const { return buffer_.size(); }
  [[nodiscard]] const ReceiverConfig& config() const { return config_; }

  /// Drops any transfer and message.
  void reset();

 private:
  RxResult on_single(const CanFrame& frame);
  RxResult on_first(const CanFrame& frame, std::uint64_t now_us);
  RxResult on_consecutive(const CanFrame& frame, std::uint64_t now_us);
  [[nodiscard]] CanFrame continue_frame() const;

  std::span<std::uint8_t> buffer_;
  ReceiverConfig config_{};
  bool configured_ = false;
  bool receiving_ = false;
  bool complete_ = false;
  std::size_t length_ = 0;    ///< announced length of the message
  std::size_t received_ = 0;  ///< bytes in the buffer so far
  std::uint8_t next_sequence_ = 1;
  std::uint8_t in_block_ = 0;  ///< consecutive frames since the last flow control
  std::uint64_t last_frame_us_ = 0;
};

namespace detail {
template <std::size_t kCapacity>
struct ReceiverStorage {
  std::array<std::uint8_t, kCapacity> bytes{};
};
}  // namespace detail

/// A receiver of messages up to kCapacity bytes (<= kMaxMessageBytes).
template <std::size_t kCapacity>
class Receiver : private detail::ReceiverStorage<kCapacity>, public ReceiverCore {
  static_assert(kCapacity >= 1 && kCapacity <= kMaxMessageBytes);

 public:
  Receiver() : ReceiverCore(std::span<std::uint8_t>(this->bytes)) {}
  Receiver(const Receiver&) = delete;
  Receiver& operator=(const Receiver&) = delete;
};

}  // namespace auv::protocol::isotp
