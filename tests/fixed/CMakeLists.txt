# The fixed-point core (issue 6, docs/fixed-point.md).

# Q-format arithmetic and maths against 128-bit and float references (worst errors printed).
auv_add_unit_test(NAME fixed_math_tests SOURCES test_q_format.cpp test_q_math.cpp
  LIBS auv_core_fixed)
