# Hardware abstraction: interfaces (this folder, header-only: auv_hal) and their back ends
# in subfolders (linux: SocketCAN and the POSIX clock; loopback: in-memory bus and manual
# clock). A program links the back ends it uses; the node sees only the interfaces.
add_library(auv_hal INTERFACE)
target_include_directories(auv_hal INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(auv_hal INTERFACE cxx_std_20)

file(GLOB hal_parts LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(part IN LISTS hal_parts)
  if(EXISTS ${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
