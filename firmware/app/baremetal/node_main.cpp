// The flight image with the node runtime: the node (modes, commands, navigation
// watchdog, failsafe, telemetry) on its own 10 Hz clock (RealtimeTickSource), behind the
// bare-metal hal back ends: SysTick as the clock, the CAN controller's receive interrupt
// feeding the bus. It boots on the paper spiral and waits in IDLE for CMD_MODE RUN. The bus
// key comes from the image's key page (bus_key.hpp): without one the node never starts.
// The freshness values live in the image's two freshness pages (.auv_freshness in mps2.ld,
// hal/flash/flash_freshness_store.hpp), here written with plain stores (QEMU's "flash" is
// RAM); a vehicle's port drives its flash controller behind the same FlashPage. A rotated
// bus key (docs/security.md, "Keys") lives in two pages of its own (.auv_rotated_key,
// hal/flash/flash_key_store.hpp) and, once there, is the key the node boots with.
#include <cstddef>
#include <cstdint>

#include "firmware/app/baremetal/bus_key.hpp"
#include "firmware/app/baremetal/startup.hpp"
#include "firmware/node/node.hpp"
#include "firmware/node/path_store.hpp"
#include "firmware/node/tick_source.hpp"
#include "hal/baremetal/irq_can_bus.hpp"
#include "hal/baremetal/memory_flash_page.hpp"
#include "hal/baremetal/systick_clock.hpp"
#include "hal/flash/flash_freshness_store.hpp"
#include "hal/flash/flash_key_store.hpp"

namespace {

// MPS2 AN386: 25 MHz core clock.
constexpr std::uint32_t kCoreClock_hz = 25'000'000u;

auv::hal::SysTickClock clock;
auv::hal::IrqCanBus bus(clock);
extern "C" std::uint8_t auv_freshness_start[];    // mps2.ld: two 4 KiB pages
extern "C" std::uint8_t auv_rotated_key_start[];  // mps2.ld: two 4 KiB pages
constexpr std::size_t kFreshnessPageBytes = 4096;
constexpr std::size_t kKeyPageBytes = 4096;
auv::hal::MemoryFlashPage rotated_a(auv_rotated_key_start, kKeyPageBytes);
auv::hal::MemoryFlashPage rotated_b(auv_rotated_key_start + kKeyPageBytes, kKeyPageBytes);
auv::hal::FlashKeyStore rotated(rotated_a, rotated_b);

/// The key the node boots with: the last rotated one, else the provisioned one (id 0).
struct BootKey {
  auv::crypto::Aes128Key bytes{};
  std::uint8_t id = 0;
};
BootKey boot_key() {
  BootKey k;
  if (!rotated.load(k.bytes, k.id)) {
    k.bytes = auv::app::provisioned_bus_key();
    k.id = 0;
  }
  return k;
}
BootKey first_key = boot_key();  // wiped once the ring holds it (auv_app_main)
auv::protocol::KeyRing keys(first_key.bytes, first_key.id, rotated);
auv::hal::MemoryFlashPage freshness_a(auv_freshness_start, kFreshnessPageBytes);
auv::hal::MemoryFlashPage freshness_b(auv_freshness_start + kFreshnessPageBytes,
                                      kFreshnessPageBytes);
auv::hal::FlashFreshnessStore freshness(freshness_a, freshness_b);
auv::node::Node node(bus, clock, keys, freshness);
auv::node::RealtimeTickSource ticks(node, bus, clock);

// The controller's receive FIFO output registers, as a bxCAN's (STM32F4 CAN1 FIFO 0).
struct RxFifoMailbox {
  volatile std::uint32_t identifier;
  volatile std::uint32_t length;
  volatile std::uint32_t data_low;
  volatile std::uint32_t data_high;
};
constexpr std::uintptr_t kRxFifoAddress = 0x400065B0u;
constexpr std::uint32_t kStandardIdShift = 21;

}  // namespace

extern "C" void auv_systick_handler() noexcept {
  clock.on_interrupt();
}

// CAN receive interrupt (external interrupt 0). The MPS2 has no CAN controller, so on it
// this never runs; the image still links and sizes the whole receive path.
extern "C" void auv_can_rx_handler() noexcept {
  const auto& fifo = *reinterpret_cast<const RxFifoMailbox*>(kRxFifoAddress);
  auv::protocol::CanFrame frame;
  frame.id = fifo.identifier >> kStandardIdShift;
  frame.dlc = static_cast<std::uint8_t>(fifo.length & 0xFu);
  const std::uint32_t low = fifo.data_low;
  const std::uint32_t high = fifo.data_high;
  for (std::size_t i = 0; i < 4; ++i) {
    frame.data[i] = static_cast<std::uint8_t>(low >> (8 * i));
    frame.data[i + 4] = static_cast<std::uint8_t>(high >> (8 * i));
  }
  bus.on_receive_interrupt(frame);
}

extern "C" int auv_app_main() {
  if (!auv::app::is_provisioned(auv::app::provisioned_bus_key())) {
    auv_default_handler();  // no key: no node (scripts/provision-key writes one)
  }
  volatile std::uint8_t* copy = first_key.bytes.data();  // the ring holds the key now
  for (std::size_t i = 0; i < first_key.bytes.size(); ++i) {
    copy[i] = 0;
  }
  clock.start(kCoreClock_hz);
  if (bus.set_filters(auv::node::kNodeFilters) != auv::hal::IoStatus::kOk) {
    auv_default_handler();
  }
  auv::node::NodeConfig config;
  config.path_id = auv::node::path_id::kPaperSpiral;
  if (node.boot(config) != auv::node::BootResult::kOk) {
    auv_default_handler();  // a configuration the autopilot refuses is a build error
  }
  ticks.start();
  for (;;) {
    (void)ticks.run_one();
  }
}
