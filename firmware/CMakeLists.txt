# The vehicle software: no heap, no exceptions, no RTTI, no I/O of its own.
foreach(part contract core protocol crypto node app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
