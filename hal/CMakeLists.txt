# Hardware abstraction: interfaces and their back ends (linux, loopback, baremetal).
file(GLOB hal_parts LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(part IN LISTS hal_parts)
  if(EXISTS ${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
