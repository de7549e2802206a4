# firmware/core: maths, RBF network, guidance, the three controllers, the autopilot step.
# Depends on nothing but <cstdint>, <cmath>, <array>-level headers, and firmware/contract
# (AUV_EXPECTS: the places where a refusal would be a bug of this code, not bad data).
#
# One static library per part so that each part builds and tests on its own:
#   auv_core_math       maths facade, RBF network         (firmware/core/*.cpp)
#   auv_core_guidance   paths, LOS / ILOS, reference model (firmware/core/guidance/)
#   auv_core_control    speed, diving, steering, baseline  (firmware/core/control/)
#   auv_core_autopilot  the autopilot step                 (firmware/core/autopilot/)
#   auv_core            all of them
# Sources are collected by glob so that each law can live in its own file.
#
# The fixed-point build (docs/fixed-point.md): the same sources once more with AUV_CORE_FIXED,
# so Real is a Q15.16 number and every declaration lives in auv::core::fx instead of
# auv::core::fl (real.hpp, variant.hpp); one program may link both.
#   auv_core_fixed      Q formats and their maths (firmware/core/fixed/), no Real, one build
#   auv_core_fx_math ... auv_core_fx_autopilot, auv_core_fx   the parts and all of them

# auv_core_part(<target> <dir> [FIXED] <deps...>)
function(auv_core_part target dir)
  cmake_parse_arguments(P "FIXED" "" "" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} PUBLIC ${P_UNPARSED_ARGUMENTS})
    auv_firmware_target(${target})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} INTERFACE ${P_UNPARSED_ARGUMENTS})
  endif()
  if(P_FIXED)
    # Public: whoever includes the core headers through this target sees the fixed build.
    if(sources)
      target_compile_definitions(${target} PUBLIC AUV_CORE_FIXED)
      target_link_libraries(${target} PUBLIC auv_core_fixed)
    else()
      target_compile_definitions(${target} INTERFACE AUV_CORE_FIXED)
      target_link_libraries(${target} INTERFACE auv_core_fixed)
    endif()
  endif()
endfunction()

add_library(auv_core_fixed STATIC fixed/q_math_kernels.cpp)
target_include_directories(auv_core_fixed PUBLIC ${PROJECT_SOURCE_DIR})
auv_firmware_target(auv_core_fixed)

auv_core_part(auv_core_math ${CMAKE_CURRENT_SOURCE_DIR} auv_contract)
auv_core_part(auv_core_guidance ${CMAKE_CURRENT_SOURCE_DIR}/guidance auv_core_math)
auv_core_part(auv_core_control ${CMAKE_CURRENT_SOURCE_DIR}/control auv_core_math)
auv_core_part(auv_core_autopilot ${CMAKE_CURRENT_SOURCE_DIR}/autopilot
  auv_core_guidance auv_core_control auv_core_math)

add_library(auv_core INTERFACE)
target_link_libraries(auv_core INTERFACE auv_core_autopilot auv_core_guidance auv_core_control
  auv_core_math)

auv_core_part(auv_core_fx_math ${CMAKE_CURRENT_SOURCE_DIR} FIXED auv_contract)
auv_core_part(auv_core_fx_guidance ${CMAKE_CURRENT_SOURCE_DIR}/guidance FIXED auv_core_fx_math)
auv_core_part(auv_core_fx_control ${CMAKE_CURRENT_SOURCE_DIR}/control FIXED auv_core_fx_math)
auv_core_part(auv_core_fx_autopilot ${CMAKE_CURRENT_SOURCE_DIR}/autopilot FIXED
  auv_core_fx_guidance auv_core_fx_control auv_core_fx_math)

add_library(auv_core_fx INTERFACE)
target_link_libraries(auv_core_fx INTERFACE auv_core_fx_autopilot auv_core_fx_guidance
  auv_core_fx_control auv_core_fx_math auv_core_fixed)

# The fixed-point core for float programs (fixed/fixed_core_autopilot.hpp, host side):
# the bridge compiled for fixed point, the wrapper for float, linked into one library.
# LINK_ONLY keeps AUV_CORE_FIXED away from the wrapper's float source.
add_library(auv_core_fx_bridge OBJECT fixed/fixed_core_bridge.cpp)
target_link_libraries(auv_core_fx_bridge PUBLIC auv_core_fx)
auv_firmware_target(auv_core_fx_bridge)
add_library(auv_core_fixed_autopilot STATIC fixed/fixed_core_autopilot.cpp
  $<TARGET_OBJECTS:auv_core_fx_bridge>)
target_include_directories(auv_core_fixed_autopilot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_core_fixed_autopilot PUBLIC auv_core PRIVATE $<LINK_ONLY:auv_core_fx>)
auv_firmware_target(auv_core_fixed_autopilot)

# The fixed-point core's Cortex-M3 images and checks (cortex-m3 preset).
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND AUV_FIXED_CORE_M3_IMAGES)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fixed/cortex_m3
    ${CMAKE_BINARY_DIR}/tests/fixed/cortex_m3)
endif()
