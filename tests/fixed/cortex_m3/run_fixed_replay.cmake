# cmake -DQEMU=<qemu-system-arm> -DIMAGE=<auv_fixed_core_m3.elf> -DNAV=<nav.bin>
#       -DHOST_TOOL=<auv-fixed-replay> -DOUT=<target output> -P run_fixed_replay.cmake
# Runs the fixed-point core's replay on the emulated Cortex-M3 (mps2-an385, semihosting),
# keeps what it prints in OUT, and has the host build of the same core compare it line for
# line: integer arithmetic on both, so the tolerance is zero.
foreach(var QEMU IMAGE NAV HOST_TOOL OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fixed_replay.cmake: -D${var}=... is required")
  endif()
endforeach()

# Semihosting console output goes to QEMU's stderr; there is no UART output.
execute_process(
  COMMAND ${QEMU} -M mps2-an385 -nographic -monitor none -serial none
    -kernel ${IMAGE}
    -semihosting-config enable=on,target=native,arg=replay,arg=${NAV}
  OUTPUT_VARIABLE qemu_stdout ERROR_FILE ${OUT}
  RESULT_VARIABLE qemu_status TIMEOUT 240)
if(NOT qemu_status EQUAL 0)
  file(STRINGS ${OUT} last REGEX "FAILED|fault")
  message(FATAL_ERROR "the replay on the emulated Cortex-M3 failed (${qemu_status}): ${last}")
endif()

execute_process(COMMAND ${HOST_TOOL} ${NAV} --compare ${OUT} RESULT_VARIABLE compare_status)
if(NOT compare_status EQUAL 0)
  message(FATAL_ERROR "the Cortex-M3 outputs differ from the host's (target output: ${OUT})")
endif()
