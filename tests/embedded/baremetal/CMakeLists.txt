# Cortex-M4 tests (cortex-m4f preset; added by firmware/app/baremetal/CMakeLists.txt):
#   m4_replay_matches_host        the recorded paper mission through the autopilot on QEMU
#                                 mps2-an386, compared with the host build of the same core
#   m4_node_replay_matches_host   ... through the node (sealed NAV groups on a loopback bus,
#                                 lockstep), its ACT_COMMAND frames against the host's
#   m4_image_check_rejects_*      the image check fails on known-bad images, for the reason
#                                 (_double, _table: the flight image's FORBID_DOUBLE and
#                                 FORBID_SYMBOLS of the table's descriptions)
#   m4_build_fails_on_heap_image  ... and so does the build that carries the check
#   m4_provision_key              scripts/provision-key writes the key page, refuses bad keys
#   m4_ (m3_) rx_bench_verifies_nav_groups  the receive path on the target (below)
include(ExternalProject)

set(AUV_NAV_LOG ${PROJECT_SOURCE_DIR}/tests/embedded/data/paper_spiral_nav.bin)

# ---- replay on the emulated target vs the host -----------------------------------------
find_program(AUV_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)

# The host half, with the host compiler (this build's toolchain is the cross one).
find_program(AUV_HOST_CXX NAMES c++ g++ REQUIRED NO_CMAKE_FIND_ROOT_PATH)
set(host_replay_dir ${CMAKE_BINARY_DIR}/host-replay)
ExternalProject_Add(auv_host_replay
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/tests/embedded/host_replay
  BINARY_DIR ${host_replay_dir}
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${AUV_HOST_CXX}
             "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG"
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  BUILD_BYPRODUCTS ${host_replay_dir}/auv-nav-replay ${host_replay_dir}/auv-node-replay
                   ${host_replay_dir}/auv-node-replay-fx)

add_test(NAME m4_replay_matches_host
  COMMAND ${CMAKE_COMMAND}
    -DQEMU=${AUV_QEMU_SYSTEM_ARM}
    -DIMAGE=$<TARGET_FILE:auv_replay_m4>
    -DNAV=${AUV_NAV_LOG}
    -DHOST_TOOL=${host_replay_dir}/auv-nav-replay
    -DTOLERANCE=${CMAKE_CURRENT_SOURCE_DIR}/replay_tolerance.txt
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replay_m4.txt
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_replay_compare.cmake)
set_tests_properties(m4_replay_matches_host PROPERTIES TIMEOUT 180)

# The paper mission through the node on the target (issue 12): the bench side of the
# lockstep harness sends the recorded navigation as sealed NAV groups on a loopback bus,
# the node verifies them, steps and commands. A test image, not a flight image: the bench
# side (its sequencer, key and bus) shares the RAM, so its RAM budget is the 128 KiB
# region's; the node's code is the flight image's, with its no-double check.
auv_m4_image(auv_node_replay_m4
  SOURCES node_replay_main.cpp $<TARGET_OBJECTS:auv_m4_semihosting>
  LIBS auv_node auv_hal_loopback auv_core auv_protocol)
auv_check_firmware_image(auv_node_replay_m4
  FLASH_BUDGET ${AUV_FW_FLASH_BUDGET_BYTES}
  RAM_BUDGET 131072
  STACK_BUDGET ${AUV_FW_STACK_BUDGET_BYTES}
  CALLGRAPH_TARGETS auv_node_replay_m4 auv_m4_startup auv_m4_semihosting auv_core_math
                    auv_core_guidance auv_core_control auv_core_autopilot auv_protocol
                    auv_crypto auv_node auv_hal_loopback
  FORBID_DOUBLE)
# auv_node_replay_tests(<prefix> <machine> <image> <host tool> <tolerance file> <bound>):
# <prefix>_node_replay_matches_host runs the image under QEMU and has the host's build of
# the same node compare its lines; <prefix>_node_replay_compare_catches_mode / _command feed
# the comparison the target's output with tick 1000 tampered and require it to fail.
function(auv_node_replay_tests prefix machine image tool tolerance bound)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/node_replay_${prefix}.txt)
  add_test(NAME ${prefix}_node_replay_matches_host
    COMMAND ${CMAKE_COMMAND} -DQEMU=${AUV_QEMU_SYSTEM_ARM} -DMACHINE=${machine}
      -DIMAGE=$<TARGET_FILE:${image}> -DNAV=${AUV_NAV_LOG} -DHOST_TOOL=${tool}
      -DTOLERANCE=${tolerance} -DOUT=${out}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_replay_compare.cmake)
  set_tests_properties(${prefix}_node_replay_matches_host PROPERTIES TIMEOUT 300
    FIXTURES_SETUP node_replay_${prefix}_output)
  foreach(what mode command)
    if(what STREQUAL "mode")
      set(expect "1 with a different mode")
    else()
      set(expect "at tick 1000, 1 ticks differ .bound ${bound}.: FAIL")
    endif()
    add_test(NAME ${prefix}_node_replay_compare_catches_${what}
      COMMAND ${CMAKE_COMMAND} -DSOURCE=${out}
        -DOUT=${CMAKE_CURRENT_BINARY_DIR}/node_replay_${prefix}_${what}.txt -DWHAT=${what}
        -DTOOL=${tool} -DNAV=${AUV_NAV_LOG} -DTOLERANCE=${tolerance}
        "-DEXPECT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/tamper_node_replay.cmake)
    set_tests_properties(${prefix}_node_replay_compare_catches_${what} PROPERTIES
      FIXTURES_REQUIRED node_replay_${prefix}_output)
  endforeach()
endfunction()

auv_node_replay_tests(m4 mps2-an386 auv_node_replay_m4 ${host_replay_dir}/auv-node-replay
  ${CMAKE_CURRENT_SOURCE_DIR}/node_replay_tolerance.txt 1)

# ... and on the Cortex-M3, the node and the core in their fixed-point build (issue 12): the
# host's fixed build (auv-node-replay-fx) must print exactly the same lines (integer
# arithmetic throughout: no bound).
if(AUV_FIXED_CORE_M3_IMAGES)
  auv_m4_image(auv_node_replay_m3
    SOURCES node_replay_main.cpp $<TARGET_OBJECTS:auv_m4_semihosting>
    LIBS auv_node_fx auv_hal_loopback auv_core_fx auv_protocol)
  auv_check_firmware_image(auv_node_replay_m3
    FLASH_BUDGET ${AUV_FW_FLASH_BUDGET_BYTES}
    RAM_BUDGET 131072
    STACK_BUDGET ${AUV_FW_STACK_BUDGET_BYTES}
    EXCEPTION_FRAME_BYTES 32
    CALLGRAPH_TARGETS auv_node_replay_m3 auv_m4_startup auv_m4_semihosting auv_core_fx_math
                      auv_core_fx_guidance auv_core_fx_control auv_core_fx_autopilot
                      auv_core_fixed auv_protocol auv_crypto auv_node_fx auv_hal_loopback
    FORBID_SOFT_FLOAT)
  auv_node_replay_tests(m3 mps2-an385 auv_node_replay_m3 ${host_replay_dir}/auv-node-replay-fx
    ${CMAKE_CURRENT_SOURCE_DIR}/node_replay_tolerance_fixed.txt 0)
endif()

# ---- the image check can fail ------------------------------------------------------------
set(check_args
  FLASH_BUDGET ${AUV_FW_FLASH_BUDGET_BYTES}
  RAM_BUDGET ${AUV_FW_RAM_BUDGET_BYTES}
  STACK_BUDGET ${AUV_FW_STACK_BUDGET_BYTES})

# auv_bad_image(<name> <source> <expected message regex> [CHECK <check options...>]
#               [compile options...])
function(auv_bad_image name source expect)
  cmake_parse_arguments(B "" "" "CHECK" ${ARGN})
  set(target bad_${name}_m4)
  auv_m4_image(${target} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bad/${source} LENIENT)
  if(B_UNPARSED_ARGUMENTS)
    target_compile_options(${target} PRIVATE ${B_UNPARSED_ARGUMENTS})
  endif()
  auv_image_check_command(cmd ${target} ${check_args}
    CALLGRAPH_TARGETS ${target} auv_m4_startup ${B_CHECK})
  list(JOIN cmd "|" cmd_joined)
  add_test(NAME m4_image_check_rejects_${name}
    COMMAND ${CMAKE_COMMAND} "-DEXPECT=${expect}" "-DCOMMAND=${cmd_joined}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check_failure.cmake)
endfunction()

auv_bad_image(malloc bad_malloc.cpp "forbidden symbols linked: .*malloc .heap allocation")
auv_bad_image(new bad_new.cpp "operator new")
auv_bad_image(throw bad_throw.cpp "__cxa_throw.*unwinding table" -fexceptions -funwind-tables)
auv_bad_image(ram bad_ram.cpp "static RAM [0-9]+ B exceeds the budget")
auv_bad_image(flash bad_flash.cpp "flash [0-9]+ B exceeds the budget")
auv_bad_image(stack bad_stack.cpp "recursion .*worst-case stack [0-9]+ B exceeds")
auv_bad_image(table bad_table.cpp
  "symbols this image must not define .*auv::protocol::kMessages"
  CHECK FORBID_SYMBOLS ${AUV_TABLE_DESCRIPTION_SYMBOLS} FORBID_TEXT ${AUV_TABLE_DESCRIPTION_TEXT})
auv_bad_image(table_text bad_table.cpp
  "text this image must not hold: 'Horizontal position relative to NAV_ORIGIN, NED'"
  CHECK FORBID_TEXT ${AUV_TABLE_DESCRIPTION_TEXT})
auv_bad_image(double bad_double.cpp
  "double-precision helpers linked .*__aeabi_dcmpgt .called from auv_app_main" CHECK FORBID_DOUBLE)

# The same check as a build step fails the build (the heap image's check target is not
# part of the default build; this test asks for it).
auv_check_firmware_image(bad_malloc_m4 ${check_args}
  CALLGRAPH_TARGETS bad_malloc_m4 auv_m4_startup EXCLUDE_FROM_ALL)
add_test(NAME m4_build_fails_on_heap_image
  COMMAND ${CMAKE_COMMAND} "-DEXPECT=Image check of bad_malloc_m4.*forbidden symbols linked"
    "-DCOMMAND=${CMAKE_COMMAND}|--build|${CMAKE_BINARY_DIR}|--target|bad_malloc_m4_check"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check_failure.cmake)
set_tests_properties(m4_build_fails_on_heap_image PROPERTIES RESOURCE_LOCK build_tree)

# ---- the bus key's page ---------------------------------------------------------------
add_test(NAME m4_provision_key
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/provision_key_test.sh
    ${PROJECT_SOURCE_DIR}/scripts/provision-key $<TARGET_FILE:auv_fw_m4>)

# ---- the receive path on the target: NAV groups sealed and verified (issue 13 part 2) ---
# tests/bench/baremetal/rx_bench_main.cpp: the target's CMAC against RFC 4493, 64 NAV groups
# sealed and every one verified by the receive checker, with SysTick counts under -icount
# (tests/bench/rx_bench_qemu.sh turns them into instructions per frame). Built for the
# preset's CPU: the Cortex-M3 runs on mps2-an385, the Cortex-M4F on mps2-an386.
auv_m4_image(auv_rx_bench SOURCES ${PROJECT_SOURCE_DIR}/tests/bench/baremetal/rx_bench_main.cpp
  $<TARGET_OBJECTS:auv_m4_semihosting> LIBS auv_protocol auv_hal_loopback)
# The receive and send paths link no floating point done in software: no soft-float helper
# at all on the Cortex-M3 (the integer codec; what an FPU-less node image needs), no double
# on the M4F.
if(AUV_FIXED_CORE_M3_IMAGES)
  set(auv_rx_bench_machine mps2-an385)
  set(auv_rx_bench_test m3_rx_bench_verifies_nav_groups)
  set(auv_rx_bench_float_check FORBID_SOFT_FLOAT EXCEPTION_FRAME_BYTES 32)
else()
  set(auv_rx_bench_machine mps2-an386)
  set(auv_rx_bench_test m4_rx_bench_verifies_nav_groups)
  set(auv_rx_bench_float_check FORBID_DOUBLE)
endif()
auv_check_firmware_image(auv_rx_bench ${check_args}
  CALLGRAPH_TARGETS auv_rx_bench auv_m4_startup auv_m4_semihosting auv_protocol auv_crypto
                    auv_hal_loopback
  ${auv_rx_bench_float_check})
add_test(NAME ${auv_rx_bench_test}
  COMMAND ${AUV_QEMU_SYSTEM_ARM} -M ${auv_rx_bench_machine} -icount shift=6 -nographic
    -monitor none -serial none -kernel $<TARGET_FILE:auv_rx_bench>
    -semihosting-config enable=on,target=native)
set_tests_properties(${auv_rx_bench_test} PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "frames_verified ticks [0-9]+ count 578"
  FAIL_REGULAR_EXPRESSION "BENCH FAILED")

# ---- constant time on the Cortex-M3: no multiply in the code that handles the key and data
if(AUV_FIXED_CORE_M3_IMAGES)
  set(auv_no_multiply_args -DOBJDUMP=${CMAKE_OBJDUMP} -DARCHIVE=$<TARGET_FILE:auv_crypto>)
  add_test(NAME m3_crypto_has_no_multiply_on_secrets
    COMMAND ${CMAKE_COMMAND} ${auv_no_multiply_args}
      -DMEMBERS=aes128.cpp.obj,aes128_bitsliced.cpp.obj,cmac.cpp.obj
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_multiply.cmake)
  # The check can fail: the key wrap multiplies its public block counter (n x j).
  add_test(NAME m3_crypto_multiply_check_finds_one
    COMMAND ${CMAKE_COMMAND} ${auv_no_multiply_args} -DMEMBERS=key_wrap.cpp.obj
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_multiply.cmake)
  set_tests_properties(m3_crypto_multiply_check_finds_one PROPERTIES WILL_FAIL ON)
endif()
