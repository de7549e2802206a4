# libFuzzer targets. They need clang (-fsanitize=fuzzer), so a g++ build skips them;
# tests/fuzz/run configures build/fuzz with clang and runs them for a bounded time.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(auv_fuzz_default ON)
else()
  set(auv_fuzz_default OFF)
endif()
option(AUV_BUILD_FUZZ "Build the libFuzzer targets (clang only)" ${auv_fuzz_default})

if(NOT AUV_BUILD_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "tests/fuzz: skipped, libFuzzer needs clang (compiler is ${CMAKE_CXX_COMPILER_ID})")
  return()
endif()

# protocol_fuzz: random frames into the decoders and the receive checker.
add_executable(protocol_fuzz fuzz_protocol.cpp)
target_link_libraries(protocol_fuzz PRIVATE auv_protocol auv_hal_loopback)
target_include_directories(protocol_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(protocol_fuzz PRIVATE -g -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all)
target_link_options(protocol_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# isotp_fuzz: random frames into the ISO-TP receiver and the sender's flow-control input.
add_executable(isotp_fuzz fuzz_isotp.cpp)
target_link_libraries(isotp_fuzz PRIVATE auv_protocol)
target_include_directories(isotp_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(isotp_fuzz PRIVATE -g -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all)
target_link_options(isotp_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# node_fuzz: random frames into the node's input side (commands, navigation, SYNC),
# interleaved with ticks; checks its outputs.
add_executable(node_fuzz fuzz_node.cpp)
target_link_libraries(node_fuzz PRIVATE auv_node auv_hal_loopback)
target_include_directories(node_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
# -fno-sanitize=vptr: the firmware classes have no RTTI (see hal/CMakeLists.txt).
target_compile_options(node_fuzz PRIVATE -g -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all -fno-sanitize=vptr)
target_link_options(node_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
