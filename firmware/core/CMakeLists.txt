# firmware/core: maths, RBF network, guidance, the three controllers, the autopilot step.
# Depends on nothing but <cstdint>, <cmath>, <array>-level headers.
#
# One static library per part so that each part builds and tests on its own:
#   auv_core_math       maths facade, RBF network         (firmware/core/*.cpp)
#   auv_core_guidance   paths, LOS / ILOS, reference model (firmware/core/guidance/)
#   auv_core_control    speed, diving, steering, baseline  (firmware/core/control/)
#   auv_core_autopilot  the autopilot step                 (firmware/core/autopilot/)
#   auv_core            all of them
# Sources are collected by glob so that each law can live in its own file.

# auv_core_part(<target> <dir> <deps...>)
function(auv_core_part target dir)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} PUBLIC ${ARGN})
    auv_firmware_target(${target})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} INTERFACE ${ARGN})
  endif()
endfunction()

auv_core_part(auv_core_math ${CMAKE_CURRENT_SOURCE_DIR})
auv_core_part(auv_core_guidance ${CMAKE_CURRENT_SOURCE_DIR}/guidance auv_core_math)
auv_core_part(auv_core_control ${CMAKE_CURRENT_SOURCE_DIR}/control auv_core_math)
auv_core_part(auv_core_autopilot ${CMAKE_CURRENT_SOURCE_DIR}/autopilot
  auv_core_guidance auv_core_control auv_core_math)

add_library(auv_core INTERFACE)
target_link_libraries(auv_core INTERFACE auv_core_autopilot auv_core_guidance auv_core_control
  auv_core_math)

# Q-format fixed-point numbers and their maths (firmware/core/fixed/, docs/fixed-point.md):
# no Real, one build for every variant of the core.
add_library(auv_core_fixed STATIC fixed/q_math_kernels.cpp)
target_include_directories(auv_core_fixed PUBLIC ${PROJECT_SOURCE_DIR})
auv_firmware_target(auv_core_fixed)
