// Receive-side checker: stateless checks, then the counter sequence, then ranges.
#include "firmware/protocol/rx_checker.hpp"

#include <cstddef>

#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/signal_codec.hpp"

namespace auv::protocol {

RxStatus RxChecker::check(const CanFrame& frame) {
  const Integrity integrity = check_integrity(frame);
  if (integrity.status != RxStatus::Ok) {
    count(integrity.status);
    return integrity.status;
  }
  const auto index = static_cast<std::size_t>(integrity.message - kMessages.data());
  Sequence& sequence = sequences_[index];
  const std::uint8_t counter = e2e::counter_of(frame);
  RxStatus status = RxStatus::Ok;
  if (sequence.seen) {
    const std::uint8_t delta = e2e::counter_delta(sequence.last, counter);
    if (delta == 0) {
      status = RxStatus::RepeatedCounter;
    } else if (delta > 1) {
      status = RxStatus::SkippedCounter;
    }
  }
  if (status != RxStatus::RepeatedCounter) {
    sequence.last = counter;
    sequence.seen = true;
  }
  // The CRC vouches for the sender, so a bad value still advances the sequence.
  if (status == RxStatus::Ok) {
    status = check_ranges(*integrity.message, frame);
  }
  count(status);
  return status;
}

void RxChecker::count(RxStatus status) {
  switch (status) {
    case RxStatus::Ok:
      ++counters_.accepted;
      break;
    case RxStatus::UnknownId:
      ++counters_.unknown_id;
      break;
    case RxStatus::WrongDlc:
      ++counters_.wrong_dlc;
      break;
    case RxStatus::BadCrc:
      ++counters_.bad_crc;
      break;
    case RxStatus::RepeatedCounter:
      ++counters_.repeated_counter;
      break;
    case RxStatus::SkippedCounter:
      ++counters_.skipped_counter;
      break;
    case RxStatus::OutOfRange:
      ++counters_.out_of_range;
      break;
  }
}

}  // namespace auv::protocol
