# tomlplusplus for the static HIL build (tests/hil/run passes -Dtomlplusplus_DIR here).
# Debian ships toml++ compiled only as a shared library (libtomlplusplus.so, TOML_HEADER_ONLY=0),
# which a -static link cannot use; the same headers work header-only, so the target the
# simulator links against becomes an interface target with the parser inlined.
if(NOT TARGET tomlplusplus::tomlplusplus)
  find_path(AUV_TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)
  add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
  set_target_properties(tomlplusplus::tomlplusplus PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${AUV_TOMLPP_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "TOML_HEADER_ONLY=1")
  target_compile_features(tomlplusplus::tomlplusplus INTERFACE cxx_std_17)
endif()
set(tomlplusplus_FOUND TRUE)
