# Compile rules for everything under firmware/ (and the hal/ interfaces it uses):
# strict warnings as errors, no exceptions, no RTTI. Host-side code does not use this.
function(auv_firmware_target target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wconversion -Wdouble-promotion -Wshadow -Wswitch-enum
    -Werror
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
endfunction()
