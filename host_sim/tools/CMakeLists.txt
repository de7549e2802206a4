# Host tools. auv-dbc: the DBC of the CAN message set, generated from firmware/protocol.
add_executable(auv-dbc auv_dbc.cpp dbc_writer.cpp)
target_link_libraries(auv-dbc PRIVATE auv_protocol)
target_include_directories(auv-dbc PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(auv-dbc PRIVATE -Wall -Wextra)
