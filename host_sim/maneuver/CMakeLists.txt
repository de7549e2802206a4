# Open-loop manoeuvres.
add_library(auv_maneuver STATIC maneuver.cpp)
target_include_directories(auv_maneuver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_maneuver PUBLIC auv_plant)
target_compile_options(auv_maneuver PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
