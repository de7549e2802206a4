// Cortex-M3 start-up for the fixed-point core's images (QEMU mps2-an385): vector table,
// reset handler (.data copied, .bss zeroed, constructors run), default fault handlers.
// No FPU to switch on: nothing here or in the core touches a floating-point register.
#include <cstdint>

extern "C" {
// Symbols of the linker script (mps2_an385.ld).
extern std::uint32_t auv_stack_top;
extern std::uint32_t auv_data_start;
extern std::uint32_t auv_data_end;
extern const std::uint32_t auv_data_load;
extern std::uint32_t auv_bss_start;
extern std::uint32_t auv_bss_end;
using InitFunction = void (*)();
extern const InitFunction auv_init_array_start[];
extern const InitFunction auv_init_array_end[];

/// The image's program (fixed_replay_main.cpp, ...).
int auv_app_main();
}

namespace {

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

[[noreturn]] void auv_reset_handler() {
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

// A pure virtual call is a programming error: stop. Destructors of statics are never
// registered (the program never returns), so there is no atexit list.
void __cxa_pure_virtual() {
  halt();
}
int __aeabi_atexit(void* /*object*/, void (* /*destructor*/)(void*), void* /*dso*/) {
  return 0;
}
void* __dso_handle = nullptr;

}  // extern "C"

namespace {

union Vector {
  void (*handler)();
  const void* stack_top;
};

// The 16 system vectors; no external interrupt is enabled by these images.
// clang-format off
[[gnu::section(".isr_vector"), gnu::used]]
const Vector vector_table[16] = {
    {.stack_top = &auv_stack_top},
    {auv_reset_handler},
    {auv_nmi_handler},
    {auv_hard_fault_handler},
    {auv_mem_manage_handler},
    {auv_bus_fault_handler},
    {auv_usage_fault_handler},
    {nullptr}, {nullptr}, {nullptr}, {nullptr},  // reserved
    {auv_default_handler},  // SVC
    {auv_default_handler},  // debug monitor
    {nullptr},              // reserved
    {auv_default_handler},  // PendSV
    {auv_default_handler},  // SysTick
};
// clang-format on

}  // namespace
