// CppUTest glue for protocol types (found by argument-dependent lookup).
#pragma once

#include <CppUTest/SimpleString.h>

#include <string>

#include "firmware/protocol/status.hpp"

namespace auv::protocol {
inline SimpleString StringFrom(RxStatus status) {
  return SimpleString(std::string(to_string(status)).c_str());
}
}  // namespace auv::protocol
