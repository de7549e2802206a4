// The few C++ runtime hooks a freestanding image needs, defined here so that none of
// libstdc++'s versions (which pull in exception and I/O machinery) is linked.
#include "firmware/app/baremetal/startup.hpp"

extern "C" {

// A pure virtual call is a programming error: stop.
void __cxa_pure_virtual() {
  auv_default_handler();
}

// Destructors of objects with static storage are never registered: the firmware never
// exits, so there is no atexit list (and no heap for one).
int __aeabi_atexit(void* /*object*/, void (* /*destructor*/)(void*), void* /*dso*/) {
  return 0;
}
void* __dso_handle = nullptr;
}
