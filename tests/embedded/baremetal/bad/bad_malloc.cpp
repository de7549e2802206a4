// Known-bad image: allocates from the heap. The image check must reject it.
#include <cstdlib>

#include "firmware/app/baremetal/startup.hpp"

extern "C" int auv_app_main() {
  void* volatile p = std::malloc(32);
  std::free(p);
  return 0;
}
