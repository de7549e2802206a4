// ARM semihosting (the debugger's or QEMU's host services) for test images: console
// output, reading a host file, the command line, and exit with a status. Never used by
// the flight image: on a board without a debugger a semihosting call faults.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace auv::baremetal::semihosting {

/// Writes a NUL-terminated string to the host console.
void write(const char* text);

/// Opens a host file for binary reading; returns a handle >= 0, or -1.
[[nodiscard]] int open_for_reading(const char* path);
/// Reads up to buffer.size() bytes; returns the number read (0 at the end, -1 on error).
[[nodiscard]] int read(int handle, std::span<std::uint8_t> buffer);
void close(int handle);

/// The command line the host passed (QEMU: -semihosting-config ...,arg=A,arg=B gives
/// "A B"), NUL-terminated in `buffer`; false when there is none or it does not fit.
[[nodiscard]] bool command_line(std::span<char> buffer);

/// Ends the program: the host (QEMU) exits with status 0 when `success`, 1 otherwise.
[[noreturn]] void exit(bool success);

}  // namespace auv::baremetal::semihosting
