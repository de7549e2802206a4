# Host simulator: everything that is not the vehicle. Eigen, CLI11, toml++, JSON live here.
foreach(part plant uncertainty io maneuver mission campaign cli tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
