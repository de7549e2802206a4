// Entry point shared by every CppUTest executable.
#include <CppUTest/CommandLineTestRunner.h>

#include <cstdio>
#include <cstdlib>

#include "firmware/contract/contract.hpp"

namespace {

// A broken contract is a bug in the code under test: fail loudly, wherever it happens
// (firmware/contract/contract.hpp). A test of the hook itself installs its own handler.
void abort_on_violation(const auv::contract::Violation& v) {
  std::fprintf(stderr, "\ncontract violated: %s (%s:%d)\n", v.condition, v.file, v.line);
  std::abort();
}

}  // namespace

int main(int argc, char** argv) {
  (void)auv::contract::set_handler(abort_on_violation);
  return CommandLineTestRunner::RunAllTests(argc, argv);
}
