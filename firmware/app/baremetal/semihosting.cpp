// ARM semihosting calls: operation number in r0, a pointer to the argument block in r1,
// BKPT 0xAB on M-profile; the result comes back in r0 (ARM "Semihosting for AArch32 and
// AArch64", version 2).
#include "firmware/app/baremetal/semihosting.hpp"

namespace auv::baremetal::semihosting {
namespace {

enum Operation : std::uint32_t {
  kSysOpen = 0x01,
  kSysClose = 0x02,
  kSysWrite0 = 0x04,
  kSysRead = 0x06,
  kSysGetCmdline = 0x15,
  kSysExit = 0x18,
};

// SYS_OPEN modes are fopen's, numbered: 1 = "rb".
constexpr std::uint32_t kModeReadBinary = 1;
// SYS_EXIT reasons (AArch32: the reason itself is the argument).
constexpr std::uint32_t kApplicationExit = 0x20026;
constexpr std::uint32_t kRunTimeErrorUnknown = 0x20023;

std::int32_t call(Operation operation, const void* argument) {
  register std::uint32_t r0 __asm("r0") = operation;
  register const void* r1 __asm("r1") = argument;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return static_cast<std::int32_t>(r0);
}

std::uint32_t word(const void* pointer) {
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(pointer));
}

std::size_t length(const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') {
    ++n;
  }
  return n;
}

}  // namespace

void write(const char* text) {
  (void)call(kSysWrite0, text);
}

int open_for_reading(const char* path) {
  const std::uint32_t block[3] = {word(path), kModeReadBinary,
                                  static_cast<std::uint32_t>(length(path))};
  return call(kSysOpen, block);
}

int read(int handle, std::span<std::uint8_t> buffer) {
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(handle), word(buffer.data()),
                                  static_cast<std::uint32_t>(buffer.size())};
  // The call returns the number of bytes NOT read.
  const std::int32_t not_read = call(kSysRead, block);
  if (not_read < 0 || static_cast<std::size_t>(not_read) > buffer.size()) {
    return -1;
  }
  return static_cast<int>(buffer.size() - static_cast<std::size_t>(not_read));
}

void close(int handle) {
  const std::uint32_t block[1] = {static_cast<std::uint32_t>(handle)};
  (void)call(kSysClose, block);
}

bool command_line(std::span<char> buffer) {
  if (buffer.empty()) {
    return false;
  }
  // In: buffer and its size; out: the size used (without the NUL).
  std::uint32_t block[2] = {word(buffer.data()), static_cast<std::uint32_t>(buffer.size())};
  return call(kSysGetCmdline, block) == 0;
}

void exit(bool success) {
  const std::uint32_t reason = success ? kApplicationExit : kRunTimeErrorUnknown;
  (void)call(kSysExit, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(reason)));
  for (;;) {
  }
}

}  // namespace auv::baremetal::semihosting
