// ISO-TP sender.
#include "firmware/protocol/isotp_sender.hpp"

namespace auv::protocol::isotp {

bool SenderCore::configure(const SenderConfig& config) {
  if (config.tx_id > kMaxStandardId || config.rx_id > kMaxStandardId ||
      config.tx_id == config.rx_id || config.timeout_us == 0) {
    return false;
  }
  config_ = config;
  configured_ = true;
  reset();
  return true;
}

void SenderCore::reset() {
  state_ = State::kIdle;
  length_ = 0;
  sent_ = 0;
  sequence_ = 1;
  block_size_ = 0;
  in_block_ = 0;
  waits_ = 0;
}

TxError SenderCore::start(std::span<const std::uint8_t> message, std::uint64_t now_us) {
  return start(message, {}, now_us);
}

TxError SenderCore::start(std::span<const std::uint8_t> head, std::span<const std::uint8_t> tail,
                          std::uint64_t now_us) {
  if (!configured_) {
    return TxError::kNotConfigured;
  }
  if (busy()) {
    return TxError::kBusy;
  }
  const std::size_t length = head.size() + tail.size();
  if (length == 0 || length > buffer_.size()) {
    return TxError::kTooLong;
  }
  for (std::size_t i = 0; i < head.size(); ++i) {
    buffer_[i] = head[i];
  }
  for (std::size_t i = 0; i < tail.size(); ++i) {
    buffer_[head.size() + i] = tail[i];
  }
  return begin(length, now_us);
}

TxError SenderCore::begin(std::size_t length, std::uint64_t now_us) {
  if (length == 0 || length > buffer_.size()) {
    return TxError::kTooLong;
  }
  reset();
  error_ = TxError::kNone;
  length_ = length;
  state_ = length_ <= kSingleFrameMaxBytes ? State::kSingle : State::kFirst;
  next_frame_us_ = now_us;
  return TxError::kNone;
}

void SenderCore::fail(TxError error) {
  error_ = error;
  state_ = State::kFailed;
}

CanFrame SenderCore::consecutive_frame() {
  CanFrame frame = padded_frame(config_.tx_id, static_cast<std::uint8_t>(0x20u | sequence_));
  const std::size_t left = length_ - sent_;
  const std::size_t take = left < kConsecutiveFrameDataBytes ? left : kConsecutiveFrameDataBytes;
  for (std::size_t i = 0; i < take; ++i) {
    frame.data[1 + i] = buffer_[sent_ + i];
  }
  sent_ += take;
  sequence_ = static_cast<std::uint8_t>((sequence_ + 1u) & 0x0Fu);
  return frame;
}

TxStep SenderCore::next(std::uint64_t now_us, CanFrame& out) {
  switch (state_) {
    case State::kIdle:
      return TxStep::kIdle;
    case State::kDone:
      reset();
      return TxStep::kDone;
    case State::kFailed:
      reset();
      return TxStep::kFailed;
    case State::kSingle: {
      out = padded_frame(config_.tx_id, static_cast<std::uint8_t>(length_));
      for (std::size_t i = 0; i < length_; ++i) {
        out.data[1 + i] = buffer_[i];
      }
      sent_ = length_;
      state_ = State::kDone;
      return TxStep::kFrame;
    }
    case State::kFirst: {
      out = padded_frame(config_.tx_id, static_cast<std::uint8_t>(0x10u | (length_ >> 8)));
      out.data[1] = static_cast<std::uint8_t>(length_ & 0xFFu);
      for (std::size_t i = 0; i < kFirstFrameDataBytes; ++i) {
        out.data[2 + i] = buffer_[i];
      }
      sent_ = kFirstFrameDataBytes;
      state_ = State::kAwaitFlow;
      deadline_us_ = now_us + config_.timeout_us;
      return TxStep::kFrame;
    }
    case State::kAwaitFlow:
      if (now_us > deadline_us_) {
        error_ = TxError::kTimeout;
        reset();
        return TxStep::kFailed;
      }
      return TxStep::kWaiting;
    case State::kSending: {
      if (now_us < next_frame_us_) {
        return TxStep::kWaiting;
      }
      out = consecutive_frame();
      next_frame_us_ = now_us + st_min_us_;
      if (sent_ == length_) {
        state_ = State::kDone;
        return TxStep::kFrame;
      }
      ++in_block_;
      if (block_size_ != 0 && in_block_ == block_size_) {
        in_block_ = 0;
        state_ = State::kAwaitFlow;
        deadline_us_ = now_us + config_.timeout_us;
      }
      return TxStep::kFrame;
    }
  }
  return TxStep::kIdle;
}

void SenderCore::on_frame(const CanFrame& frame, std::uint64_t now_us) {
  if (state_ != State::kAwaitFlow || frame.id != config_.rx_id || frame.dlc != kMaxDlc ||
      frame_type(frame) != FrameType::kFlowControl) {
    return;
  }
  switch (frame.data[0] & 0x0Fu) {
    case std::uint8_t(FlowStatus::kContinue):
      block_size_ = frame.data[1];
      st_min_us_ = st_min_us(frame.data[2]);
      in_block_ = 0;
      waits_ = 0;
      state_ = State::kSending;
      next_frame_us_ = now_us;  // the first frame of a block goes at once
      return;
    case std::uint8_t(FlowStatus::kWait):
      if (++waits_ > config_.max_waits) {
        fail(TxError::kTooManyWaits);
        return;
      }
      deadline_us_ = now_us + config_.timeout_us;
      return;
    case std::uint8_t(FlowStatus::kOverflow):
      fail(TxError::kOverflow);
      return;
    default:
      fail(TxError::kBadFlowControl);
      return;
  }
}

}  // namespace auv::protocol::isotp
