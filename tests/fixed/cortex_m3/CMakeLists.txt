# The fixed-point core on a Cortex-M3 without FPU (issue 6, docs/fixed-point.md), built by
# the cortex-m3 preset (toolchain/arm-none-eabi-cortex-m3.cmake sets AUV_FIXED_CORE_M3_IMAGES;
# added by firmware/core/CMakeLists.txt):
#   auv_fixed_core_m3.elf   the fixed-point core replaying the recorded mission (semihosting).
#                           Its image check adds FORBID_SOFT_FLOAT: the build fails when a
#                           soft-float helper (__aeabi_f*, __aeabi_d*, __addsf3, ...) or a
#                           float libm function is linked
#   bad_float_core_m3.elf   the float core for the same CPU: known bad, its check must fail
# Tests (CTest, cortex-m3 preset):
#   m3_fixed_replay_matches_host        QEMU mps2-an385 prints exactly the host's lines
#   m3_image_check_rejects_float_core   the check refuses the float core, naming the helpers
#   m3_build_fails_on_float_core        ... and so does the build step that carries it
include(AuvImageChecks)

# The bare-metal images' linker script and start-up, shared with the Cortex-M4F's.
set(AUV_M3_LINKER_SCRIPT ${PROJECT_SOURCE_DIR}/firmware/app/baremetal/mps2.ld)
# An STM32F1/F2-class MCU: 256 KiB flash, 32 KiB static RAM, 8 KiB stack; the Cortex-M3
# exception entry stacks 8 words (no FPU state).
set(AUV_M3_CHECK_ARGS FLASH_BUDGET 262144 RAM_BUDGET 32768 STACK_BUDGET 8192
  EXCEPTION_FRAME_BYTES 32 FORBID_SOFT_FLOAT)

add_library(auv_m3_startup OBJECT ${PROJECT_SOURCE_DIR}/firmware/app/baremetal/startup.cpp
  ${PROJECT_SOURCE_DIR}/firmware/app/baremetal/runtime_stubs.cpp)
target_include_directories(auv_m3_startup PUBLIC ${PROJECT_SOURCE_DIR})
auv_firmware_target(auv_m3_startup)

add_library(auv_m3_semihosting OBJECT ${PROJECT_SOURCE_DIR}/firmware/app/baremetal/semihosting.cpp)
target_include_directories(auv_m3_semihosting PUBLIC ${PROJECT_SOURCE_DIR})
auv_firmware_target(auv_m3_semihosting)

# auv_m3_image(<target> SOURCES <files...> LIBS <targets...>): one linked .elf with a map.
function(auv_m3_image target)
  cmake_parse_arguments(I "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${target} ${I_SOURCES} $<TARGET_OBJECTS:auv_m3_startup>)
  set_target_properties(${target} PROPERTIES SUFFIX .elf LINK_DEPENDS ${AUV_M3_LINKER_SCRIPT})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${I_LIBS})
  target_link_options(${target} PRIVATE -T ${AUV_M3_LINKER_SCRIPT}
    -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map)
  auv_firmware_target(${target})
endfunction()

auv_m3_image(auv_fixed_core_m3 SOURCES fixed_replay_main.cpp
  $<TARGET_OBJECTS:auv_m3_semihosting> LIBS auv_core_fx)
auv_check_firmware_image(auv_fixed_core_m3 ${AUV_M3_CHECK_ARGS}
  CALLGRAPH_TARGETS auv_fixed_core_m3 auv_m3_startup auv_m3_semihosting auv_core_fx_math
                    auv_core_fx_guidance auv_core_fx_control auv_core_fx_autopilot auv_core_fixed
  REPORT ${CMAKE_BINARY_DIR}/auv_fixed_core_m3.size.txt)

auv_m3_image(bad_float_core_m3 SOURCES float_core_main.cpp LIBS auv_core)
set(bad_callgraph bad_float_core_m3 auv_m3_startup auv_core_math auv_core_guidance
  auv_core_control auv_core_autopilot)
auv_check_firmware_image(bad_float_core_m3 ${AUV_M3_CHECK_ARGS}
  CALLGRAPH_TARGETS ${bad_callgraph} EXCLUDE_FROM_ALL)

if(CMAKE_TESTING_ENABLED)
  include(ExternalProject)
  set(AUV_M3_NAV_LOG ${PROJECT_SOURCE_DIR}/tests/embedded/data/paper_spiral_nav.bin)

  # The host twin, with the host compiler (this build's toolchain is the cross one).
  find_program(AUV_M3_HOST_CXX NAMES c++ g++ REQUIRED NO_CMAKE_FIND_ROOT_PATH)
  set(host_dir ${CMAKE_BINARY_DIR}/fixed-host-replay)
  ExternalProject_Add(auv_fixed_host_replay
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/tests/fixed/host_replay
    BINARY_DIR ${host_dir}
    CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${AUV_M3_HOST_CXX}
               "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG"
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    BUILD_BYPRODUCTS ${host_dir}/auv-fixed-replay)

  find_program(AUV_M3_QEMU qemu-system-arm REQUIRED)
  add_test(NAME m3_fixed_replay_matches_host
    COMMAND ${CMAKE_COMMAND} -DQEMU=${AUV_M3_QEMU} -DIMAGE=$<TARGET_FILE:auv_fixed_core_m3>
      -DNAV=${AUV_M3_NAV_LOG} -DHOST_TOOL=${host_dir}/auv-fixed-replay
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fixed_replay_m3.txt
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fixed_replay.cmake)
  set_tests_properties(m3_fixed_replay_matches_host PROPERTIES TIMEOUT 300)

  set(expect_failure ${PROJECT_SOURCE_DIR}/tests/embedded/baremetal/expect_check_failure.cmake)
  auv_image_check_command(cmd bad_float_core_m3 ${AUV_M3_CHECK_ARGS}
    CALLGRAPH_TARGETS ${bad_callgraph})
  list(JOIN cmd "|" cmd_joined)
  add_test(NAME m3_image_check_rejects_float_core
    COMMAND ${CMAKE_COMMAND}
      "-DEXPECT=soft-float helpers linked \\([0-9]+\\): .*__aeabi_fmul .called from core::fl::"
      "-DCOMMAND=${cmd_joined}" -P ${expect_failure})
  add_test(NAME m3_build_fails_on_float_core
    COMMAND ${CMAKE_COMMAND} "-DEXPECT=Image check of bad_float_core_m3.*soft-float helpers linked"
      "-DCOMMAND=${CMAKE_COMMAND}|--build|${CMAKE_BINARY_DIR}|--target|bad_float_core_m3_check"
      -P ${expect_failure})
  set_tests_properties(m3_build_fails_on_float_core PROPERTIES RESOURCE_LOCK build_tree)
endif()

# Instructions per autopilot step on the Cortex-M3 (step_bench_main.cpp under QEMU -icount,
# m3_bench.sh; docs/fixed-point.md): the fixed-point core, and the float core in soft float
# for comparison (a measurement only: it is the image the check rejects).
auv_m3_image(auv_fixed_bench_m3 SOURCES step_bench_main.cpp
  $<TARGET_OBJECTS:auv_m3_semihosting> LIBS auv_core_fx)
auv_check_firmware_image(auv_fixed_bench_m3 ${AUV_M3_CHECK_ARGS}
  CALLGRAPH_TARGETS auv_fixed_bench_m3 auv_m3_startup auv_m3_semihosting auv_core_fx_math
                    auv_core_fx_guidance auv_core_fx_control auv_core_fx_autopilot auv_core_fixed)
auv_m3_image(auv_float_bench_m3 SOURCES step_bench_main.cpp
  $<TARGET_OBJECTS:auv_m3_semihosting> LIBS auv_core)
