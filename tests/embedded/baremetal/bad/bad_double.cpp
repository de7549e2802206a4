// Known-bad image: double arithmetic and a double comparison, which the M4F's
// single-precision FPU leaves to libgcc (__adddf3, __aeabi_dcmpgt); the flight image's check
// (FORBID_DOUBLE) must name them and the function that calls them.
#include "firmware/app/baremetal/startup.hpp"

namespace {
volatile double g_speed_mps = 1.25;
}

extern "C" int auv_app_main() {
  const double doubled = g_speed_mps * 2.0;
  return doubled > 2.0 ? 1 : 0;
}
