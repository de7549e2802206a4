# The fixed-point core (issue 6, docs/fixed-point.md).
#   float_digest   bit-exact digest of the float core on the recorded paper mission: the
#                  fixed-point work must leave it unchanged (run by hand, see the doc)
set(AUV_FIXED_NAV_LOG ${PROJECT_SOURCE_DIR}/tests/embedded/data/paper_spiral_nav.bin)

add_executable(float_digest float_digest.cpp)
target_link_libraries(float_digest PRIVATE auv_core)
target_include_directories(float_digest PRIVATE ${PROJECT_SOURCE_DIR})

# Q-format arithmetic and maths against 128-bit and float references (worst errors printed).
auv_add_unit_test(NAME fixed_math_tests SOURCES test_q_format.cpp test_q_math.cpp
  LIBS auv_core_fixed)

# The fixed-point core against the float core (open loop on the recorded mission), both
# builds in one program.
auv_add_unit_test(NAME fixed_core_tests SOURCES test_fixed_core.cpp
  LIBS auv_core_fixed_autopilot auv_core)
target_compile_definitions(fixed_core_tests PRIVATE AUV_FIXED_NAV_LOG="${AUV_FIXED_NAV_LOG}")

# The node's fixed build (firmware/node/node_real.hpp: its integer conversions), compiled
# with AUV_CORE_FIXED through auv_node_fx.
auv_add_unit_test(NAME fixed_node_tests SOURCES test_node_real.cpp LIBS auv_node_fx)

# Instructions per fixed-point autopilot step (callgrind_fixed.sh, beside the float one of
# tests/bench; never in CTest).
add_executable(fixed_instructions fixed_instructions.cpp)
target_link_libraries(fixed_instructions PRIVATE auv_core_fx)
target_include_directories(fixed_instructions PRIVATE ${PROJECT_SOURCE_DIR})
