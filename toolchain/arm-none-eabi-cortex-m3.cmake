# Toolchain: bare-metal Cortex-M3, no FPU (Debian's gcc-arm-none-eabi with newlib and
# libstdc++), for the fixed-point core (docs/fixed-point.md).
#
# Soft-float ABI: a float operation would become a call into libgcc's soft-float helpers
# (__aeabi_fmul, __addsf3, ...); the fixed-point core image is checked to link none of them
# (tests/fixed/cortex_m3). The other flags are those of the Cortex-M4F toolchain: no
# exceptions, no RTTI, no unwind tables, no thread-safe statics, no FMA contraction, a .su
# and .ci file beside every object for the stack report.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# The compiler checks cannot link a bare-metal executable without a linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(AUV_M3_CPU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
set(AUV_M3_COMMON_FLAGS
  "${AUV_M3_CPU_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off -fno-unwind-tables -fno-asynchronous-unwind-tables -fstack-usage -fcallgraph-info=su")
set(CMAKE_C_FLAGS_INIT "${AUV_M3_COMMON_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT
  "${AUV_M3_COMMON_FLAGS} -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${AUV_M3_CPU_FLAGS}")
# newlib-nano for the few libc pieces the compiler calls (memcpy, memset); our own startup
# code; unused sections dropped. Linker scripts come per image.
set(CMAKE_EXE_LINKER_FLAGS_INIT
  "${AUV_M3_CPU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

# The fixed-point core's Cortex-M3 images and their checks (tests/fixed/cortex_m3).
set(AUV_FIXED_CORE_M3_IMAGES ON)

# Binutils for the image checks (cmake/AuvImageChecks.cmake).
set(CMAKE_NM arm-none-eabi-nm)
set(CMAKE_OBJDUMP arm-none-eabi-objdump)
set(CMAKE_READELF arm-none-eabi-readelf)
set(CMAKE_SIZE arm-none-eabi-size)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
