# Toolchain: the vehicle computer, aarch64 Linux (Debian's g++-aarch64-linux-gnu).
#
# No sysroot: Debian multiarch puts arm64 libraries (libcpputest-dev:arm64, libbenchmark-dev,
# libtomlplusplus-dev) in /usr/lib/aarch64-linux-gnu and the C library in
# /usr/aarch64-linux-gnu. Header-only, architecture-independent packages (Eigen, CLI11,
# nlohmann-json) are shared with the host. Tests run through qemu-aarch64 (qemu-user-static);
# -L names where the target's dynamic loader and libc live.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(AUV_AARCH64_TRIPLE aarch64-linux-gnu)
set(CMAKE_C_COMPILER ${AUV_AARCH64_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${AUV_AARCH64_TRIPLE}-g++)

# Every executable (add_test(COMMAND <target>), try_run) runs under user-mode QEMU.
find_program(AUV_QEMU_AARCH64 NAMES qemu-aarch64-static qemu-aarch64 REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR ${AUV_QEMU_AARCH64} -L /usr/${AUV_AARCH64_TRIPLE})

# pkg-config (CppUTest, see cmake/AuvTesting.cmake) must see the arm64 .pc files only.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${AUV_AARCH64_TRIPLE}/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")

# Programs come from the host; libraries and headers from the arm64 multiarch paths. The
# multiarch library directory is searched because CMAKE_LIBRARY_ARCHITECTURE is set from
# the compiler (aarch64-linux-gnu).
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
