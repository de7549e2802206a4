# Unit tests (CppUTest, in CTest), closed-loop tests, benchmarks, fuzz targets.
# Each subfolder owns its CMakeLists.txt.
include(AuvTesting)
file(GLOB test_parts LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(part IN LISTS test_parts)
  if(EXISTS ${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
