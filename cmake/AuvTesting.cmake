# CppUTest through pkg-config: Debian's CppUTestConfig.cmake points at /usr/lib/include,
# which does not exist, so find_package(CppUTest) cannot be used.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)

# auv_add_unit_test(NAME <name> SOURCES <files...> LIBS <targets...>)
# One CppUTest executable, registered in CTest under the same name.
function(auv_add_unit_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/tests/support/cpputest_main.cpp)
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} auv_contract PkgConfig::CPPUTEST)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
endfunction()
