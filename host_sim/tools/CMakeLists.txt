# Host tools. auv-dbc: the DBC of the CAN message set, generated from firmware/protocol.
add_executable(auv-dbc auv_dbc.cpp dbc_writer.cpp)
target_link_libraries(auv-dbc PRIVATE auv_protocol)
target_include_directories(auv-dbc PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(auv-dbc PRIVATE -Wall -Wextra)

# Strangers on the bus (bus_garbage.hpp): the in-process GarbageBus of tests/mission, and
# can-garbage, which puts the same garbage on a SocketCAN interface (the HIL test).
add_library(auv_bus_garbage STATIC bus_garbage.cpp)
target_include_directories(auv_bus_garbage PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_bus_garbage PUBLIC auv_protocol auv_hal)
target_compile_options(auv_bus_garbage PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
add_executable(can-garbage can_garbage.cpp)
target_link_libraries(can-garbage PRIVATE auv_bus_garbage auv_hal_linux)
target_compile_options(can-garbage PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
