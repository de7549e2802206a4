// What the start-up code (startup.cpp) expects of an image, and the handlers it provides.
#pragma once

extern "C" {

/// The image's entry point, called after .data, .bss and constructors are set up. The
/// flight image never returns; a test image may (the core then halts).
int auv_app_main();

/// Handlers: weak aliases of auv_default_handler (which halts); an image may replace them.
void auv_hard_fault_handler() noexcept;
void auv_systick_handler() noexcept;
void auv_default_handler() noexcept;
}
