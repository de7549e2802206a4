// The interrupt-fed CAN bus. Memory barriers order the ring slot against its index: the
// producer writes the slot before publishing head_, the consumer reads it before
// returning it through tail_.
#include "hal/baremetal/irq_can_bus.hpp"

namespace auv::hal {
namespace {

// A transmit mailbox as a bxCAN's (identifier, length, two data words); TXRQ requests
// the transmission. The stand-in controller takes each frame at once.
struct TxMailbox {
  volatile std::uint32_t identifier;
  volatile std::uint32_t length;
  volatile std::uint32_t data_low;
  volatile std::uint32_t data_high;
};
constexpr std::uintptr_t kTxMailboxAddress = 0x40006580u;
constexpr std::uint32_t kStandardIdShift = 21;
constexpr std::uint32_t kTransmitRequest = 1u;

void barrier() {
  __asm volatile("dmb" ::: "memory");
}

std::uint32_t word(const CanFrame& f, std::size_t first) {
  std::uint32_t w = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    w |= static_cast<std::uint32_t>(f.data[first + i]) << (8 * i);
  }
  return w;
}

}  // namespace

IoStatus IrqCanBus::send(const CanFrame& frame) {
  if (frame.id > protocol::kMaxStandardId || frame.dlc > protocol::kMaxDlc) {
    ++counters_.tx_errors;
    return IoStatus::kError;
  }
  auto& mailbox = *reinterpret_cast<TxMailbox*>(kTxMailboxAddress);
  mailbox.length = frame.dlc;
  mailbox.data_low = word(frame, 0);
  mailbox.data_high = word(frame, 4);
  mailbox.identifier = (frame.id << kStandardIdShift) | kTransmitRequest;
  ++counters_.tx_frames;
  return IoStatus::kOk;
}

IoStatus IrqCanBus::receive(CanFrame& frame, Micros deadline_us) {
  for (;;) {
    const std::uint32_t tail = tail_;
    if (tail != head_) {
      barrier();
      frame = rx_[tail % kRxCapacity];
      barrier();
      tail_ = tail + 1u;
      ++counters_.rx_frames;
      return IoStatus::kOk;
    }
    if (clock_.now_us() >= deadline_us) {
      return IoStatus::kLater;
    }
    __asm volatile("wfi");  // a received frame or the next clock tick wakes us
  }
}

IoStatus IrqCanBus::set_filters(std::span<const CanFilter> filters) {
  if (filters.size() > kMaxCanFilters) {
    return IoStatus::kError;
  }
  // A real controller's filter banks are set with its interrupt masked; here the filters
  // are read by the interrupt, so they change before any frame is expected (boot).
  for (std::size_t i = 0; i < filters.size(); ++i) {
    filters_[i] = filters[i];
  }
  filter_count_ = filters.size();
  return IoStatus::kOk;
}

bool IrqCanBus::accepts(std::uint32_t id) const {
  if (filter_count_ == 0) {
    return true;
  }
  for (std::size_t i = 0; i < filter_count_; ++i) {
    if (filter_accepts(filters_[i], id)) {
      return true;
    }
  }
  return false;
}

void IrqCanBus::on_receive_interrupt(const CanFrame& frame) {
  if (frame.id > protocol::kMaxStandardId || frame.dlc > protocol::kMaxDlc) {
    ++counters_.rx_errors;
    return;
  }
  if (!accepts(frame.id)) {
    return;
  }
  const std::uint32_t head = head_;
  if (head - tail_ >= kRxCapacity) {
    ++counters_.rx_overflows;
    return;
  }
  rx_[head % kRxCapacity] = frame;
  barrier();
  head_ = head + 1u;
}

}  // namespace auv::hal
