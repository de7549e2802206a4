// Known-bad image: compiled with exceptions and throws. The image check must reject it
// (exception machinery, personality routine, unwinding tables).
#include "firmware/app/baremetal/startup.hpp"

namespace {
int parse(int v) {
  if (v < 0) {
    throw v;
  }
  return v;
}
}  // namespace

extern "C" int auv_app_main() {
  volatile int input = -1;
  try {
    return parse(input);
  } catch (int e) {
    return e;
  }
}
