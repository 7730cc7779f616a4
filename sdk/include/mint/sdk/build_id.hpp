#pragma once
// A string that identifies the ABI-relevant settings of the translation unit that includes it.
// The loader compares a plugin's build id with the host's and refuses a mismatch.
#include <Eigen/Core>
#include <spdlog/version.h>

#define MINT_STR2_(x) #x
#define MINT_STR_(x) MINT_STR2_(x)

#if defined(__clang__)
#define MINT_COMPILER_ID_ "clang-" MINT_STR_(__clang_major__)
#elif defined(__GNUC__)
#define MINT_COMPILER_ID_ "gcc-" MINT_STR_(__GNUC__)
#else
#define MINT_COMPILER_ID_ "unknown-compiler"
#endif

#if defined(_GLIBCXX_USE_CXX11_ABI)
#define MINT_CXXABI_ID_ "cxx11abi-" MINT_STR_(_GLIBCXX_USE_CXX11_ABI)
#else
#define MINT_CXXABI_ID_ "cxxabi-other"
#endif

#define MINT_SDK_BUILD_ID                                                                                \
  MINT_COMPILER_ID_                                                                                      \
  ";" MINT_CXXABI_ID_                                                                                    \
  ";eigen-" MINT_STR_(EIGEN_WORLD_VERSION) "." MINT_STR_(EIGEN_MAJOR_VERSION) ";eigen-align-" MINT_STR_( \
      EIGEN_MAX_STATIC_ALIGN_BYTES) ";spdlog-" MINT_STR_(SPDLOG_VER_MAJOR) "." MINT_STR_(SPDLOG_VER_MINOR)
