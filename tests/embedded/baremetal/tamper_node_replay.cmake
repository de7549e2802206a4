# cmake -DSOURCE=<node_replay_m4.txt> -DOUT=<copy> -DWHAT=mode|command -DTOOL=<auv-node-replay>
#       -DNAV=<nav.bin> -DTOLERANCE=<file> -DEXPECT=<regex> -P tamper_node_replay.cmake
# A copy of the target's node replay output with tick 1000 changed: its mode (RUN -> FAILSAFE),
# or its ACT_COMMAND frame replaced by tick 2000's; then the comparison of the copy must
# fail, saying EXPECT (m4_node_replay_compare_catches_*): it tells another run from the
# same one.
foreach(var SOURCE OUT WHAT TOOL NAV TOLERANCE EXPECT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "tamper_node_replay.cmake: -D${var}=... is required")
  endif()
endforeach()
file(STRINGS ${SOURCE} lines)
set(donor "")
foreach(line IN LISTS lines)
  if(line MATCHES "^NODE 2000 [0-9]+ ([0-9a-f]+)$")
    set(donor ${CMAKE_MATCH_1})
  endif()
endforeach()
if(donor STREQUAL "")
  message(FATAL_ERROR "${SOURCE} has no tick 2000")
endif()
set(out "")
foreach(line IN LISTS lines)
  if(line MATCHES "^NODE 1000 ([0-9]+) ([0-9a-f]+)$")
    if(WHAT STREQUAL "mode")
      set(line "NODE 1000 4 ${CMAKE_MATCH_2}")
    else()
      set(line "NODE 1000 ${CMAKE_MATCH_1} ${donor}")
    endif()
  endif()
  string(APPEND out "${line}\n")
endforeach()
file(WRITE ${OUT} "${out}")

set(COMMAND "${TOOL}|${NAV}|--compare|${OUT}|--tolerance|${TOLERANCE}")
include(${CMAKE_CURRENT_LIST_DIR}/expect_check_failure.cmake)
