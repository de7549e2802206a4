# Host tools. auv-dbc: the DBC of the CAN message set, generated from firmware/protocol.
add_executable(auv-dbc auv_dbc.cpp dbc_writer.cpp)
target_link_libraries(auv-dbc PRIVATE auv_protocol)
target_include_directories(auv-dbc PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(auv-dbc PRIVATE -Wall -Wextra)

# Strangers on the bus: the in-process StrangerBus of tests/mission with its strangers
# (bus_garbage.hpp: garbage; replay_attack.hpp: recordings played back and forgeries), and
# can-garbage and can-attack, which put the same on a SocketCAN interface (the HIL test).
add_library(auv_strangers STATIC stranger_bus.cpp bus_garbage.cpp replay_attack.cpp)
target_include_directories(auv_strangers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(auv_strangers PUBLIC auv_protocol auv_hal)
target_compile_options(auv_strangers PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
add_executable(can-garbage can_garbage.cpp)
target_link_libraries(can-garbage PRIVATE auv_strangers auv_hal_linux)
target_compile_options(can-garbage PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
add_executable(can-attack can_attack.cpp)
target_link_libraries(can-attack PRIVATE auv_strangers auv_hal_linux)
target_compile_options(can-attack PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
