# The 6-DOF NPS AUV II plant (Eigen, double precision).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
file(GLOB plant_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(auv_plant STATIC ${plant_sources})
target_include_directories(auv_plant PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_plant PUBLIC Eigen3::Eigen)
target_compile_options(auv_plant PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
