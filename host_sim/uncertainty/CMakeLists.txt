# The uncertain bench: keyed random numbers, model error, navigation errors, actuator faults
# (docs/uncertainty.md). Host only; the firmware never sees any of it.
add_library(auv_uncertainty STATIC keyed_random.cpp perturbations.cpp model_error.cpp
  navigation_errors.cpp actuator_faults.cpp)
target_include_directories(auv_uncertainty PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_uncertainty PUBLIC auv_plant)
target_compile_options(auv_uncertainty PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
