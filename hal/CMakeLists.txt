# Hardware abstraction: interfaces (this folder, header-only: auv_hal) and their back ends
# in subfolders (linux: SocketCAN and the POSIX clock; loopback: in-memory bus and manual
# clock). A program links the back ends it uses; the node sees only the interfaces.
add_library(auv_hal INTERFACE)
target_include_directories(auv_hal INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(auv_hal INTERFACE cxx_std_20)
# UBSan's vptr check needs the typeinfo of every polymorphic class, and the back ends are
# firmware libraries built without RTTI. In a sanitizer build, code that uses the HAL
# (tests, the simulator) leaves out that one check; the rest of UBSan stays on.
if(CMAKE_CXX_FLAGS MATCHES "sanitize=[^ ]*undefined")
  target_compile_options(auv_hal INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-fno-sanitize=vptr>)
endif()

file(GLOB hal_parts LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(part IN LISTS hal_parts)
  if(EXISTS ${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
