// Cortex-M start-up: vector table, reset handler (the FPU on where there is one, .data
// copied, .bss zeroed, constructors run), default fault handlers. Shared by every
// bare-metal image, the Cortex-M4F's (AN386) and the Cortex-M3's (AN385, no FPU: nothing
// touches a floating-point register); each image provides auv_app_main().
#include <cstdint>

#include "firmware/app/baremetal/startup.hpp"

// Symbols of the linker script (mps2.ld).
extern "C" {
extern std::uint32_t auv_stack_top;
extern std::uint32_t auv_data_start;
extern std::uint32_t auv_data_end;
extern const std::uint32_t auv_data_load;
extern std::uint32_t auv_bss_start;
extern std::uint32_t auv_bss_end;
using InitFunction = void (*)();
extern const InitFunction auv_init_array_start[];
extern const InitFunction auv_init_array_end[];
}

namespace {

#if defined(__ARM_FP)
// Coprocessor Access Control Register: CP10 and CP11 (the FPU) full access, bits 20..23.
constexpr std::uintptr_t kCpacrAddress = 0xE000ED88u;
constexpr std::uint32_t kCpacrFpuFullAccess = 0xFu << 20;
#endif

[[noreturn]] void halt() {
  for (;;) {
    __asm volatile("wfi");
  }
}

}  // namespace

extern "C" {

void auv_default_handler() noexcept {
  halt();
}

// Weak so that an image can report faults its own way (the replay exits QEMU).
void auv_nmi_handler() noexcept __attribute__((weak, alias("auv_default_handler")));
void auv_hard_fault_handler() noexcept __attribute__((weak, alias("auv_default_handler")));
void auv_mem_manage_handler() noexcept __attribute__((weak, alias("auv_default_handler")));
void auv_bus_fault_handler() noexcept __attribute__((weak, alias("auv_default_handler")));
void auv_usage_fault_handler() noexcept __attribute__((weak, alias("auv_default_handler")));
void auv_svc_handler() noexcept __attribute__((weak, alias("auv_default_handler")));
void auv_pendsv_handler() noexcept __attribute__((weak, alias("auv_default_handler")));
void auv_systick_handler() noexcept __attribute__((weak, alias("auv_default_handler")));
void auv_can_rx_handler() noexcept __attribute__((weak, alias("auv_default_handler")));

[[noreturn]] void auv_reset_handler() {
#if defined(__ARM_FP)
  // The FPU first: the code below is compiled for hard float and may touch FP registers.
  auto* const cpacr = reinterpret_cast<volatile std::uint32_t*>(kCpacrAddress);
  *cpacr = *cpacr | kCpacrFpuFullAccess;
  __asm volatile("dsb\n\tisb" ::: "memory");
#endif

  const std::uint32_t* load = &auv_data_load;
  for (std::uint32_t* p = &auv_data_start; p < &auv_data_end; ++p, ++load) {
    *p = *load;
  }
  for (std::uint32_t* p = &auv_bss_start; p < &auv_bss_end; ++p) {
    *p = 0u;
  }
  for (const InitFunction* f = auv_init_array_start; f < auv_init_array_end; ++f) {
    (*f)();
  }
  (void)auv_app_main();
  halt();
}

}  // extern "C"

namespace {

// One vector: the initial stack pointer or a handler address.
union Vector {
  void (*handler)();
  const void* stack_top;
};

constexpr int kSystemVectors = 16;
// The AN386 FPGA image has 32 external interrupts; none is enabled, all go to the default.
constexpr int kExternalVectors = 32;

// clang-format off
[[gnu::section(".isr_vector"), gnu::used]]
const Vector vector_table[kSystemVectors + kExternalVectors] = {
    {.stack_top = &auv_stack_top},
    {auv_reset_handler},
    {auv_nmi_handler},
    {auv_hard_fault_handler},
    {auv_mem_manage_handler},
    {auv_bus_fault_handler},
    {auv_usage_fault_handler},
    {nullptr}, {nullptr}, {nullptr}, {nullptr},  // reserved
    {auv_svc_handler},
    {auv_default_handler},  // debug monitor
    {nullptr},              // reserved
    {auv_pendsv_handler},
    {auv_systick_handler},
    // external interrupts 0..31 (0: the CAN receive interrupt, hal/baremetal)
    {auv_can_rx_handler},  {auv_default_handler}, {auv_default_handler}, {auv_default_handler},
    {auv_default_handler}, {auv_default_handler}, {auv_default_handler}, {auv_default_handler},
    {auv_default_handler}, {auv_default_handler}, {auv_default_handler}, {auv_default_handler},
    {auv_default_handler}, {auv_default_handler}, {auv_default_handler}, {auv_default_handler},
    {auv_default_handler}, {auv_default_handler}, {auv_default_handler}, {auv_default_handler},
    {auv_default_handler}, {auv_default_handler}, {auv_default_handler}, {auv_default_handler},
    {auv_default_handler}, {auv_default_handler}, {auv_default_handler}, {auv_default_handler},
    {auv_default_handler}, {auv_default_handler}, {auv_default_handler}, {auv_default_handler},
};
// clang-format on

}  // namespace
