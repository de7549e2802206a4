# auv_check_firmware_image(<image target>
#     FLASH_BUDGET <bytes> RAM_BUDGET <bytes> STACK_BUDGET <bytes>
#     CALLGRAPH_TARGETS <targets whose objects are linked into the image...>
#     REPORT <file> [FORBID_SOFT_FLOAT] [FORBID_DOUBLE] [FORBID_SYMBOLS <regex...>]
#     [FORBID_TEXT <text...>]
#     [EXCLUDE_FROM_ALL])
#
# After <image target> links, cmake/check_firmware_image.py checks it: no heap (malloc,
# free, operator new/delete, sbrk), no exception machinery (__cxa_throw,
# __cxa_allocate_exception, personality routines, _Unwind_*), no RTTI, no unwinding tables
# (.ARM.exidx, .ARM.extab, .eh_frame, .gcc_except_table with content), flash and static
# RAM (.data + .bss) within budget, and the worst stack (call graph of -fcallgraph-info=su
# over -fstack-usage frames) within the reserved stack. It prints the size report and
# writes it to REPORT. FORBID_SOFT_FLOAT fails on any float done in software (the
# Cortex-M3), FORBID_DOUBLE on any double-precision helper (a node image on the M4F),
# FORBID_SYMBOLS on any defined symbol whose demangled name matches one of the patterns,
# FORBID_TEXT on any of the texts in the image's loaded bytes. A failed check fails the build; the check target stays out of date
# (its stamp is written only on success), so the next build fails again. EXCLUDE_FROM_ALL
# leaves the check out of the default build (for the known-bad images of the tests).
# The system interpreter first (Debian's python3; the script needs only its standard
# library), not a per-user one that may depend on its shell setup.
find_program(AUV_PYTHON3 NAMES python3 HINTS /usr/bin REQUIRED)
set(AUV_IMAGE_CHECK_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/check_firmware_image.py)

# Arguments of check_firmware_image.py shared by the build rule and the tests.
function(auv_image_check_command out_var target)
  cmake_parse_arguments(C "FORBID_SOFT_FLOAT;FORBID_DOUBLE"
    "FLASH_BUDGET;RAM_BUDGET;STACK_BUDGET;REPORT;EXCEPTION_FRAME_BYTES"
    "CALLGRAPH_TARGETS;FORBID_SYMBOLS;FORBID_TEXT"
    ${ARGN})
  set(cmd ${AUV_PYTHON3} ${AUV_IMAGE_CHECK_SCRIPT}
    --image $<TARGET_FILE:${target}>
    --nm ${CMAKE_NM} --readelf ${CMAKE_READELF} --objdump ${CMAKE_OBJDUMP}
    --flash-budget ${C_FLASH_BUDGET} --ram-budget ${C_RAM_BUDGET}
    --stack-budget ${C_STACK_BUDGET})
  foreach(t IN LISTS C_CALLGRAPH_TARGETS)
    list(APPEND cmd --callgraph-dir $<TARGET_PROPERTY:${t},BINARY_DIR>/CMakeFiles/${t}.dir)
  endforeach()
  if(C_REPORT)
    list(APPEND cmd --report ${C_REPORT})
  endif()
  if(C_FORBID_SOFT_FLOAT)
    list(APPEND cmd --forbid-soft-float)
  endif()
  if(C_FORBID_DOUBLE)
    list(APPEND cmd --forbid-double)
  endif()
  foreach(rule IN LISTS C_FORBID_SYMBOLS)
    list(APPEND cmd --forbid-symbol ${rule})
  endforeach()
  foreach(text IN LISTS C_FORBID_TEXT)
    list(APPEND cmd --forbid-text ${text})
  endforeach()
  if(C_EXCEPTION_FRAME_BYTES)
    list(APPEND cmd --exception-frame-bytes ${C_EXCEPTION_FRAME_BYTES})
  endif()
  set(${out_var} ${cmd} PARENT_SCOPE)
endfunction()

function(auv_check_firmware_image target)
  cmake_parse_arguments(X "EXCLUDE_FROM_ALL" "" "" ${ARGN})
  auv_image_check_command(cmd ${target} ${X_UNPARSED_ARGUMENTS})
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${target}.check.stamp)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${cmd}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${target} ${AUV_IMAGE_CHECK_SCRIPT}
    COMMENT "Image check of ${target}: heap, exceptions, unwinding tables, budgets, stack"
    VERBATIM)
  if(X_EXCLUDE_FROM_ALL)
    add_custom_target(${target}_check DEPENDS ${stamp})
  else()
    add_custom_target(${target}_check ALL DEPENDS ${stamp})
  endif()
endfunction()
