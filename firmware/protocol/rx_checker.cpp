// Receive-side checker: stateless checks, then the counter sequence, then ranges.
#include "firmware/protocol/rx_checker.hpp"

#include <cstddef>

#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/signal_codec.hpp"

namespace auv::protocol {

RxStatus RxChecker::check(const CanFrame& frame) {
  const Integrity integrity = check_integrity(frame);
  if (integrity.status != RxStatus::kOk) {
    count(integrity.status);
    return integrity.status;
  }
  const auto index = static_cast<std::size_t>(integrity.message - kMessages.data());
  Sequence& sequence = sequences_[index];
  const std::uint8_t counter = e2e::counter_of(frame);
  RxStatus status = RxStatus::kOk;
  if (sequence.seen) {
    const std::uint8_t delta = e2e::counter_delta(sequence.last, counter);
    if (delta == 0) {
      status = RxStatus::kRepeatedCounter;
    } else if (delta > 1) {
      status = RxStatus::kSkippedCounter;
    }
  }
  if (status != RxStatus::kRepeatedCounter) {
    sequence.last = counter;
    sequence.seen = true;
  }
  // The CRC vouches for the sender, so a bad value still advances the sequence.
  if (status == RxStatus::kOk) {
    status = check_ranges(*integrity.message, frame);
  }
  count(status);
  return status;
}

void RxChecker::count(RxStatus status) {
  switch (status) {
    case RxStatus::kOk:
      ++counters_.accepted;
      break;
    case RxStatus::kUnknownId:
      ++counters_.unknown_id;
      break;
    case RxStatus::kWrongDlc:
      ++counters_.wrong_dlc;
      break;
    case RxStatus::kBadCrc:
      ++counters_.bad_crc;
      break;
    case RxStatus::kRepeatedCounter:
      ++counters_.repeated_counter;
      break;
    case RxStatus::kSkippedCounter:
      ++counters_.skipped_counter;
      break;
    case RxStatus::kOutOfRange:
      ++counters_.out_of_range;
      break;
  }
}

}  // namespace auv::protocol
