// Contracts: a hook for programming errors, kept apart from bad data.
//
// Bad data (a frame that fails its CRC, a mission that does not join, a NaN from the INS) is
// the vehicle's daily life: it is refused with a status or a reason code, counted, and the
// node flies on. A broken contract is a bug in this code (an index past what a view holds, a
// state a function's caller promised it would not be in): AUV_EXPECTS(condition) reports it
// to the installed handler, and the code after it still takes a defined, safe path (the
// check never replaces the defensive code; it makes the bug visible).
//
// The default handler only counts: on the vehicle a broken contract must not stop the node
// at depth. The host's tests install one that prints the site and aborts
// (tests/support/cpputest_main.cpp), so a violation anywhere in a test fails it. No heap, no
// exceptions, no I/O here; the site's file name and line are kept as string literals.
#pragma once

#include <cstdint>

namespace auv::contract {

struct Violation {
  const char* condition = "";  ///< the expression, as written
  const char* file = "";       ///< the source file's name
  int line = 0;
};

/// Called once per broken contract; it may return (the code then goes on its safe path).
using Handler = void (*)(const Violation&);

/// Installs handler (nullptr: the default, which only counts) and returns the one before.
Handler set_handler(Handler handler);

/// Reports a broken contract: counts it, then calls the handler.
void violated(const Violation& violation);

/// Broken contracts since start (every handler's; wraps at 2^32).
[[nodiscard]] std::uint32_t violation_count();

}  // namespace auv::contract

#if defined(__FILE_NAME__)
#define AUV_CONTRACT_FILE __FILE_NAME__
#else
#define AUV_CONTRACT_FILE __FILE__
#endif

/// A precondition or invariant of this code (never a check of input data): reports a
/// violation to the handler when condition is false. Evaluates condition once.
#define AUV_EXPECTS(condition)                                                          \
  (static_cast<bool>(condition) ? static_cast<void>(0)                                  \
                                : ::auv::contract::violated(::auv::contract::Violation{ \
                                      #condition, AUV_CONTRACT_FILE, static_cast<int>(__LINE__)}))
