// The contract hook's state: the handler and the count.
#include "firmware/contract/contract.hpp"

#include <atomic>

namespace auv::contract {
namespace {

// Atomics: the host runs campaign draws on several threads; on a Cortex-M3/M4 a 32-bit
// atomic is lock-free (LDREX/STREX), no library call.
std::atomic<Handler> g_handler{nullptr};
std::atomic<std::uint32_t> g_count{0};

}  // namespace

Handler set_handler(Handler handler) {
  return g_handler.exchange(handler);
}

void violated(const Violation& violation) {
  g_count.fetch_add(1u, std::memory_order_relaxed);
  const Handler handler = g_handler.load();
  if (handler != nullptr) {
    handler(violation);
  }
}

std::uint32_t violation_count() {
  return g_count.load(std::memory_order_relaxed);
}

}  // namespace auv::contract
