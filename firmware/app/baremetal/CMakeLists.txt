# Cortex-M4F images for the MPS2 AN386 (QEMU mps2-an386), built by the cortex-m4f preset:
#   auv_fw_m4.elf      the flight image: node + core + protocol on hal/baremetal; budgets,
#                      no double precision (the FPU is single precision; issue 12)
#   auv_replay_m4.elf  the replay: NavSample log in (semihosting), actuator commands out
# Both must pass the image check (cmake/AuvImageChecks.cmake): no heap, no exceptions, no
# unwinding tables, within the budgets. docs/embedded.md explains the numbers.
include(AuvImageChecks)

set(AUV_M4F_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)

# Budgets of the flight image (docs/embedded.md: an STM32F4-class vehicle MCU).
set(AUV_FW_FLASH_BUDGET_BYTES 262144 CACHE STRING "Flight image flash budget [bytes]")
set(AUV_FW_RAM_BUDGET_BYTES 32768 CACHE STRING "Flight image static RAM (.data + .bss) budget [bytes]")
set(AUV_FW_STACK_BUDGET_BYTES 8192 CACHE STRING "Main stack reserved by the linker script [bytes]")

# Start-up code and C++ runtime hooks: objects, so that the vector table is always linked.
add_library(auv_m4_startup OBJECT startup.cpp runtime_stubs.cpp)
target_include_directories(auv_m4_startup PUBLIC ${PROJECT_SOURCE_DIR})
auv_firmware_target(auv_m4_startup)

add_library(auv_m4_semihosting OBJECT semihosting.cpp)
target_include_directories(auv_m4_semihosting PUBLIC ${PROJECT_SOURCE_DIR})
auv_firmware_target(auv_m4_semihosting)

# auv_m4_image(<target> SOURCES <files...> LIBS <targets...> [LENIENT]): one linked .elf
# with a map. LENIENT (the known-bad test images only): without the firmware warning and
# no-exception rules, and with newlib's system stubs so that a heap can link at all.
function(auv_m4_image target)
  cmake_parse_arguments(I "LENIENT" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${target} ${I_SOURCES} $<TARGET_OBJECTS:auv_m4_startup>)
  set_target_properties(${target} PROPERTIES SUFFIX .elf LINK_DEPENDS ${AUV_M4F_LINKER_SCRIPT})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${I_LIBS})
  target_link_options(${target} PRIVATE -T ${AUV_M4F_LINKER_SCRIPT}
    -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map)
  if(I_LENIENT)
    target_link_options(${target} PRIVATE --specs=nosys.specs -Wl,--defsym=end=auv_bss_end)
  else()
    auv_firmware_target(${target})
  endif()
endfunction()

# The message table's descriptions (names, comments, doubles: firmware/protocol/table.hpp):
# for the DBC and the host's tools; a node's run time reads layout.hpp's layouts, and the
# flight image may not define them (15.6 KB of flash when it did).
set(AUV_TABLE_DESCRIPTION_SYMBOLS "^auv::protocol::kMessages" "^auv::protocol::table_detail::"
  "^auv::protocol::kHeaderSignals" "^auv::protocol::k[A-Za-z]*Names$")
# ... and their texts, which the compiler may place without a symbol: one message's comment.
set(AUV_TABLE_DESCRIPTION_TEXT "Horizontal position relative to NAV_ORIGIN, NED")

# The flight image: the node runtime on the bare-metal hal back ends. hal/ is configured
# after firmware/, so auv_hal_baremetal is linked by name.
auv_m4_image(auv_fw_m4 SOURCES node_main.cpp bus_key.cpp
  LIBS auv_node auv_hal_baremetal auv_hal_flash auv_hal_loopback auv_core auv_protocol)
auv_check_firmware_image(auv_fw_m4
  FLASH_BUDGET ${AUV_FW_FLASH_BUDGET_BYTES}
  RAM_BUDGET ${AUV_FW_RAM_BUDGET_BYTES}
  STACK_BUDGET ${AUV_FW_STACK_BUDGET_BYTES}
  CALLGRAPH_TARGETS auv_fw_m4 auv_m4_startup auv_core_math auv_core_guidance auv_core_control
                    auv_core_autopilot auv_protocol auv_crypto auv_node auv_hal_baremetal
                    auv_hal_flash auv_hal_loopback
  REPORT ${CMAKE_BINARY_DIR}/auv_fw_m4.size.txt
  FORBID_DOUBLE
  FORBID_SYMBOLS ${AUV_TABLE_DESCRIPTION_SYMBOLS}
  FORBID_TEXT ${AUV_TABLE_DESCRIPTION_TEXT})

# The Cortex-M3 flight image (cortex-m3 preset; issue 12): the same node_main.cpp, the node
# and the core in their fixed-point build (auv_node_fx, auv_core_fx), for a vehicle
# computer without an FPU. Its check adds FORBID_SOFT_FLOAT: not one soft-float helper.
if(AUV_FIXED_CORE_M3_IMAGES)
  auv_m4_image(auv_fw_m3 SOURCES node_main.cpp bus_key.cpp
    LIBS auv_node_fx auv_hal_baremetal auv_hal_flash auv_hal_loopback auv_core_fx auv_protocol)
  auv_check_firmware_image(auv_fw_m3
    FLASH_BUDGET ${AUV_FW_FLASH_BUDGET_BYTES}
    RAM_BUDGET ${AUV_FW_RAM_BUDGET_BYTES}
    STACK_BUDGET ${AUV_FW_STACK_BUDGET_BYTES}
    EXCEPTION_FRAME_BYTES 32
    CALLGRAPH_TARGETS auv_fw_m3 auv_m4_startup auv_core_fx_math auv_core_fx_guidance
                      auv_core_fx_control auv_core_fx_autopilot auv_core_fixed auv_protocol
                      auv_crypto auv_node_fx auv_hal_baremetal auv_hal_flash auv_hal_loopback
    REPORT ${CMAKE_BINARY_DIR}/auv_fw_m3.size.txt
    FORBID_SOFT_FLOAT
    FORBID_SYMBOLS ${AUV_TABLE_DESCRIPTION_SYMBOLS}
    FORBID_TEXT ${AUV_TABLE_DESCRIPTION_TEXT})
endif()

auv_m4_image(auv_replay_m4 SOURCES replay_main.cpp $<TARGET_OBJECTS:auv_m4_semihosting>
  LIBS auv_core)
auv_check_firmware_image(auv_replay_m4
  FLASH_BUDGET ${AUV_FW_FLASH_BUDGET_BYTES}
  RAM_BUDGET ${AUV_FW_RAM_BUDGET_BYTES}
  STACK_BUDGET ${AUV_FW_STACK_BUDGET_BYTES}
  CALLGRAPH_TARGETS auv_replay_m4 auv_m4_startup auv_m4_semihosting auv_core_math
                    auv_core_guidance auv_core_control auv_core_autopilot
  REPORT ${CMAKE_BINARY_DIR}/auv_replay_m4.size.txt)

# The image-check and QEMU replay tests (only where testing is on, see cmake/AuvBareMetalTesting.cmake).
if(CMAKE_TESTING_ENABLED)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/embedded/baremetal
    ${CMAKE_BINARY_DIR}/tests/embedded/baremetal)
endif()
