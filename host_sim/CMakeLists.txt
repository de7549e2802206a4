# Host simulator: everything that is not the vehicle. Eigen, CLI11, toml++, JSON live here.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
