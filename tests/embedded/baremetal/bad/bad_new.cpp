// Known-bad image: uses operator new / delete. The image check must reject it.
#include "firmware/app/baremetal/startup.hpp"

extern "C" int auv_app_main() {
  int* volatile p = new int(3);
  const int v = *p;
  delete p;
  return v;
}
