# firmware/contract: the hook for programming errors (AUV_EXPECTS), apart from bad data.
add_library(auv_contract STATIC contract.cpp)
target_include_directories(auv_contract PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(auv_contract PUBLIC cxx_std_20)
auv_firmware_target(auv_contract)
