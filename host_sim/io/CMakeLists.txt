# Host file output: atomic files, CSV.
add_library(auv_sim_io STATIC atomic_file.cpp run_program.cpp)
target_include_directories(auv_sim_io PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(auv_sim_io PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
