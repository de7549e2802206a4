# firmware/crypto: AES-128, AES-128-CMAC and AES key wrap for the bus authentication (issue
# 13 part 2). Constant time, no heap; depends on nothing but the C++ standard library.
add_library(auv_crypto STATIC aes128.cpp aes128_bitsliced.cpp cmac.cpp key_wrap.cpp)
target_include_directories(auv_crypto PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(auv_crypto PUBLIC cxx_std_20)
auv_firmware_target(auv_crypto)
