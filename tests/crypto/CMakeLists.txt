# Tests of firmware/crypto: the published vectors (FIPS 197, RFC 4493, RFC 3394) and, on the
# host, a cross-check against OpenSSL's libcrypto for random keys and messages. libssl-dev is
# required on the host (scripts/lib/common.sh installs it); a cross build, which has no
# target OpenSSL, runs the vectors only.
set(crypto_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/test_crypto_vectors.cpp)
set(crypto_test_libs auv_crypto)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBCRYPTO IMPORTED_TARGET libcrypto)
if(LIBCRYPTO_FOUND)
  list(APPEND crypto_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/test_openssl_crosscheck.cpp)
  list(APPEND crypto_test_libs PkgConfig::LIBCRYPTO)
elseif(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "libcrypto (Debian: libssl-dev) not found: the crypto cross-check needs it")
endif()
auv_add_unit_test(NAME crypto_tests SOURCES ${crypto_test_sources} LIBS ${crypto_test_libs})
