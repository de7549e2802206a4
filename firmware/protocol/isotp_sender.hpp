// ISO-TP sender (isotp.hpp): a message copied into a static buffer, then its frames one
// at a time as the receiver's flow control and STmin allow, N_Bs timed while waiting for a
// flow control.
//
//   Sender<2048> tx;
//   tx.configure({.tx_id = 0x6A0, .rx_id = 0x6A8});
//   tx.start(bytes, now_us);
//   ... on every frame received: tx.on_frame(frame, now_us);
//   ... whenever the bus is free: CanFrame f; while (tx.next(now_us, f) == TxStep::kFrame) send(f);
//
// The receiver's answers: continue (with its BS and STmin), wait (N_Bs starts again; more
// than max_waits in a row end the transfer), overflow (the transfer ends). A flow control
// with a status the standard does not define ends it too; one that comes while none is
// awaited, or is not padded to 8 bytes, is ignored.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/isotp.hpp"

namespace auv::protocol::isotp {

struct SenderConfig {
  std::uint32_t tx_id = 0;  ///< our frames (standard id)
  std::uint32_t rx_id = 0;  ///< the receiver's flow control (standard id, != tx_id)
  std::uint32_t timeout_us = kDefaultTimeoutUs;  ///< N_Bs > 0
  std::uint8_t max_waits = 10;                   ///< N_WFTmax
};

enum class TxStep : std::uint8_t {
  kIdle,     ///< nothing to send
  kFrame,    ///< the frame given is to be sent now
  kWaiting,  ///< for a flow control or for STmin: call again later
  kDone,     ///< the last frame went out (once; then kIdle)
  kFailed,   ///< the transfer ended without its last frame: see error() (once; then kIdle)
};

enum class TxError : std::uint8_t {
  kNone,
  kTooLong,         ///< start(): longer than the buffer, or empty
  kBusy,            ///< start(): a transfer is running
  kTimeout,         ///< N_Bs passed without a flow control
  kOverflow,        ///< the receiver has no room for the message
  kTooManyWaits,    ///< more than max_waits wait answers in a row
  kBadFlowControl,  ///< a flow status the standard does not define
  kNotConfigured,
};

/// The sender over a caller's buffer; Sender<N> below owns one.
class SenderCore {
 public:
  explicit SenderCore(std::span<std::uint8_t> buffer) : buffer_(buffer) {}

  /// False (and the previous configuration kept) for ids beyond 11 bits, equal ids or a
  /// zero timeout.
  [[nodiscard]] bool configure(const SenderConfig& config);

  /// Copies message and begins its transfer.
  [[nodiscard]] TxError start(std::span<const std::uint8_t> message, std::uint64_t now_us);
  /// The same for a message in two parts (a header before a stored body), sent as one.
  [[nodiscard]] TxError start(std::span<const std::uint8_t> head,
                              std::span<const std::uint8_t> tail, std::uint64_t now_us);

  /// The same for a message the caller writes in place: compose(buffer) fills the sender's
  /// buffer and returns the message's length (0, or more than the buffer: kTooLong).
  template <class Compose>
  [[nodiscard]] TxError start_composed(Compose&& compose, std::uint64_t now_us) {
    if (!configured_) {
      return TxError::kNotConfigured;
    }
    if (busy()) {
      return TxError::kBusy;
    }
    const std::size_t length = compose(buffer_);
    return begin(length, now_us);
  }

  /// The next thing to do (see TxStep); out is written only for kFrame.
  [[nodiscard]] TxStep next(std::uint64_t now_us, CanFrame& out);

  /// A frame from the bus: the receiver's flow control acts, anything else is ignored.
  void on_frame(const CanFrame& frame, std::uint64_t now_us);

  [[nodiscard]] bool busy() const { return state_ != State::kIdle; }
  [[nodiscard]] TxError error() const { return error_; }
  [[nodiscard]] std::size_t capacity() const { return buffer_.size(); }

  /// Ends any transfer without a word to the receiver (its N_Cr ends it there).
  void reset();

 private:
  enum class State : std::uint8_t { kIdle, kSingle, kFirst, kAwaitFlow, kSending, kDone, kFailed };

  /// Begins sending buffer_[0, length), already in place.
  [[nodiscard]] TxError begin(std::size_t length, std::uint64_t now_us);
  [[nodiscard]] CanFrame consecutive_frame();
  void fail(TxError error);

  std::span<std::uint8_t> buffer_;
  SenderConfig config_{};
  bool configured_ = false;
  State state_ = State::kIdle;
  TxError error_ = TxError::kNone;
  std::size_t length_ = 0;
  std::size_t sent_ = 0;  ///< message bytes in frames handed out
  std::uint8_t sequence_ = 1;
  std::uint8_t block_size_ = 0;  ///< the receiver's BS, 0 = the rest of the message
  std::uint8_t in_block_ = 0;    ///< consecutive frames since the last flow control
  std::uint8_t waits_ = 0;       ///< wait answers in a row
  std::uint32_t st_min_us_ = 0;
  std::uint64_t deadline_us_ = 0;    ///< N_Bs while awaiting flow control
  std::uint64_t next_frame_us_ = 0;  ///< STmin while sending
};

namespace detail {
template <std::size_t kCapacity>
struct SenderStorage {
  std::array<std::uint8_t, kCapacity> bytes{};
};
}  // namespace detail

/// A sender of messages up to kCapacity bytes (<= kMaxMessageBytes).
template <std::size_t kCapacity>
class Sender : private detail::SenderStorage<kCapacity>, public SenderCore {
  static_assert(kCapacity >= 1 && kCapacity <= kMaxMessageBytes);

 public:
  Sender() : SenderCore(std::span<std::uint8_t>(this->bytes)) {}
  Sender(const Sender&) = delete;
  Sender& operator=(const Sender&) = delete;
};

}  // namespace auv::protocol::isotp
