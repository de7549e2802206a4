# cmake -DQEMU=<qemu-system-arm> -DIMAGE=<auv_replay_m4.elf> -DNAV=<nav.bin>
#       -DHOST_TOOL=<auv-nav-replay> -DTOLERANCE=<file> -DOUT=<target output>
#       [-DMACHINE=mps2-an385] -P run_replay_compare.cmake
# Runs the replay image on the emulated Cortex-M4 (mps2-an386, semihosting; MACHINE
# mps2-an385 for the Cortex-M3), keeps what it prints in OUT, and has the host build of the
# same code compare it within TOLERANCE.
foreach(var QEMU IMAGE NAV HOST_TOOL TOLERANCE OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_replay_compare.cmake: -D${var}=... is required")
  endif()
endforeach()

if(NOT DEFINED MACHINE)
  set(MACHINE mps2-an386)
endif()

# Semihosting console output goes to QEMU's stderr; there is no UART output.
execute_process(
  COMMAND ${QEMU} -M ${MACHINE} -nographic -monitor none -serial none
    -kernel ${IMAGE}
    -semihosting-config enable=on,target=native,arg=replay,arg=${NAV}
  OUTPUT_VARIABLE qemu_stdout ERROR_FILE ${OUT}
  RESULT_VARIABLE qemu_status TIMEOUT 120)
if(NOT qemu_status EQUAL 0)
  file(STRINGS ${OUT} last REGEX "FAILED|fault")
  message(FATAL_ERROR "the replay on the emulated ${MACHINE} failed (${qemu_status}): ${last}")
endif()

execute_process(COMMAND ${HOST_TOOL} ${NAV} --compare ${OUT} --tolerance ${TOLERANCE}
  RESULT_VARIABLE compare_status)
if(NOT compare_status EQUAL 0)
  message(FATAL_ERROR "the ${MACHINE} outputs differ from the host's beyond ${TOLERANCE} (target output: ${OUT})")
endif()
