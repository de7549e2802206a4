# Toolchain: bare-metal Cortex-M4F (Debian's gcc-arm-none-eabi with newlib and libstdc++).
#
# Hard-float ABI on the single-precision FPU (fpv4-sp-d16): Real is float, so every law
# runs on the FPU; double would be software-emulated (-Wdouble-promotion keeps it out).
# No exceptions, no RTTI, no unwind tables, no thread-safe statics (no RTOS, one thread),
# and no FMA contraction so that the emulated target computes what the host computes
# (x86-64 without -mfma never contracts); docs/embedded.md gives the measured effect.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# The compiler checks cannot link a bare-metal executable without a linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(AUV_M4F_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
# Sections per function and object, so that --gc-sections drops what the image never calls;
# a .su (frame size) and .ci (call graph) file beside every object for the stack report.
set(AUV_M4F_COMMON_FLAGS
  "${AUV_M4F_CPU_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off -fno-unwind-tables -fno-asynchronous-unwind-tables -fstack-usage -fcallgraph-info=su")
set(CMAKE_C_FLAGS_INIT "${AUV_M4F_COMMON_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT
  "${AUV_M4F_COMMON_FLAGS} -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${AUV_M4F_CPU_FLAGS}")
# newlib-nano for the few libc pieces the compiler calls (memcpy, memset); our own startup
# code (no crt0); unused sections dropped. Linker scripts come per image.
set(CMAKE_EXE_LINKER_FLAGS_INIT
  "${AUV_M4F_CPU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

# Binutils for the image checks (cmake/AuvImageChecks.cmake).
set(CMAKE_NM arm-none-eabi-nm)
set(CMAKE_OBJDUMP arm-none-eabi-objdump)
set(CMAKE_READELF arm-none-eabi-readelf)
set(CMAKE_SIZE arm-none-eabi-size)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
