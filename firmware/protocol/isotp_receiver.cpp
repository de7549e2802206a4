// ISO-TP receiver.
#include "firmware/protocol/isotp_receiver.hpp"

namespace auv::protocol::isotp {

bool ReceiverCore::configure(const ReceiverConfig& config) {
  if (config.rx_id > kMaxStandardId || config.tx_id > kMaxStandardId ||
      config.rx_id == config.tx_id || config.timeout_us == 0) {
    return false;
  }
  config_ = config;
  configured_ = true;
  reset();
  return true;
}

void ReceiverCore::reset() {
  receiving_ = false;
  complete_ = false;
  length_ = 0;
  received_ = 0;
  next_sequence_ = 1;
  in_block_ = 0;
}

CanFrame ReceiverCore::continue_frame() const {
  return flow_control_frame(config_.tx_id, FlowStatus::kContinue, config_.block_size,
                            config_.st_min_raw);
}

RxResult ReceiverCore::on_frame(const CanFrame& frame, std::uint64_t now_us) {
  if (!configured_ || frame.id != config_.rx_id) {
    return {};
  }
  RxResult ignored;
  ignored.outcome = RxOutcome::kIgnored;
  if (frame.dlc != kMaxDlc) {
    return ignored;
  }
  switch (frame_type(frame)) {
    case FrameType::kSingle:
      return on_single(frame);
    case FrameType::kFirst:
      return on_first(frame, now_us);
    case FrameType::kConsecutive:
      return on_consecutive(frame, now_us);
    case FrameType::kFlowControl:
    case FrameType::kOther:
      break;
  }
  return ignored;
}

RxResult ReceiverCore::on_single(const CanFrame& frame) {
  RxResult result;
  const std::size_t length = frame.data[0] & 0x0Fu;
  if (length == 0 || length > kSingleFrameMaxBytes) {
    result.outcome = RxOutcome::kIgnored;
    return result;
  }
  result.interrupted = receiving_;
  reset();
  if (length > buffer_.size()) {
    result.outcome = RxOutcome::kOverflow;  // no flow control answers a single frame
    return result;
  }
  for (std::size_t i = 0; i < length; ++i) {
    buffer_[i] = frame.data[1 + i];
  }
  length_ = length;
  received_ = length;
  complete_ = true;
  result.outcome = RxOutcome::kComplete;
  return result;
}

RxResult ReceiverCore::on_first(const CanFrame& frame, std::uint64_t now_us) {
  RxResult result;
  const std::size_t length = (std::size_t{frame.data[0] & 0x0Fu} << 8) | frame.data[1];
  // 0 is the escape to a 32-bit length (ISO 15765-2:2016), beyond any buffer here.
  if (length != 0 && length <= kSingleFrameMaxBytes) {
    result.outcome = RxOutcome::kIgnored;  // a single frame's message: not a valid first frame
    return result;
  }
  result.interrupted = receiving_;
  reset();
  result.send_flow_control = true;
  if (length == 0 || length > buffer_.size()) {
    result.outcome = RxOutcome::kOverflow;
    result.flow_control = flow_control_frame(config_.tx_id, FlowStatus::kOverflow, 0, 0);
    return result;
  }
  for (std::size_t i = 0; i < kFirstFrameDataBytes; ++i) {
    buffer_[i] = frame.data[2 + i];
  }
  length_ = length;
  received_ = kFirstFrameDataBytes;
  receiving_ = true;
  last_frame_us_ = now_us;
  result.outcome = RxOutcome::kInProgress;
  result.flow_control = continue_frame();
  return result;
}

RxResult ReceiverCore::on_consecutive(const CanFrame& frame, std::uint64_t now_us) {
  RxResult result;
  if (!receiving_) {
    result.outcome = RxOutcome::kIgnored;
    return result;
  }
  if (now_us - last_frame_us_ > config_.timeout_us) {
    reset();
    result.outcome = RxOutcome::kTimeout;
    return result;
  }
  if ((frame.data[0] & 0x0Fu) != next_sequence_) {
    reset();
    result.outcome = RxOutcome::kSequenceError;
    return result;
  }
  const std::size_t left = length_ - received_;
  const std::size_t take = left < kConsecutiveFrameDataBytes ? left : kConsecutiveFrameDataBytes;
  for (std::size_t i = 0; i < take; ++i) {
    buffer_[received_ + i] = frame.data[1 + i];
  }
  received_ += take;
  next_sequence_ = static_cast<std::uint8_t>((next_sequence_ + 1u) & 0x0Fu);
  last_frame_us_ = now_us;
  if (received_ == length_) {
    receiving_ = false;
    complete_ = true;
    result.outcome = RxOutcome::kComplete;
    return result;
  }
  result.outcome = RxOutcome::kInProgress;
  ++in_block_;
  if (config_.block_size != 0 && in_block_ == config_.block_size) {
    in_block_ = 0;
    result.send_flow_control = true;
    result.flow_control = continue_frame();
  }
  return result;
}

RxOutcome ReceiverCore::poll(std::uint64_t now_us) {
  if (!receiving_) {
    return RxOutcome::kNotForUs;
  }
  if (now_us - last_frame_us_ > config_.timeout_us) {
    reset();
    return RxOutcome::kTimeout;
  }
  return RxOutcome::kInProgress;
}

}  // namespace auv::protocol::isotp
