// What every plugin library exports (through Boost.DLL aliases), and the ABI tag the host checks.
#pragma once

#include <cstddef>  // _GLIBCXX_USE_CXX11_ABI (libstdc++'s c++config.h)

#include <Eigen/Core>

#include "opspace/plugin/parameters.hpp"

/// Bumped on any change of the Strategy / NullSpacePotential / StrategyInput layouts.
/// 2: Strategy::decide (the re-anchor decided before compute); StrategyOutput::restart_trajectory
/// removed. 3: PluginInfo::fingerprint. 4: StrategyInput::safe_hold_kd. 5:
/// PluginInfo::requirements; the PUMA measures out of Data.
#ifndef OPSPACE_INTERFACE_VERSION
#define OPSPACE_INTERFACE_VERSION 5
#endif

#define OPSPACE_STR_(x) #x
#define OPSPACE_STR(x) OPSPACE_STR_(x)

#if defined(__clang__)
#define OPSPACE_ABI_COMPILER "clang-" OPSPACE_STR(__clang_major__)
#elif defined(__GNUC__)
#define OPSPACE_ABI_COMPILER "gcc-" OPSPACE_STR(__GNUC__)
#else
#define OPSPACE_ABI_COMPILER "unknown"
#endif
#ifdef NDEBUG
#define OPSPACE_ABI_NDEBUG "ndebug"
#else
#define OPSPACE_ABI_NDEBUG "debug"
#endif
#if defined(__AVX512F__)
#define OPSPACE_ABI_SIMD "avx512"
#elif defined(__AVX2__)
#define OPSPACE_ABI_SIMD "avx2"
#elif defined(__AVX__)
#define OPSPACE_ABI_SIMD "avx"
#elif defined(__SSE4_2__)
#define OPSPACE_ABI_SIMD "sse4.2"
#else
#define OPSPACE_ABI_SIMD "base"
#endif
#if defined(__x86_64__)
#define OPSPACE_ABI_ARCH "x86_64"
#elif defined(__aarch64__)
#define OPSPACE_ABI_ARCH "aarch64"
#else
#define OPSPACE_ABI_ARCH "other"
#endif

/// Compiler, Eigen version, NDEBUG and architecture flags: a plugin built with another set
/// would disagree with the host on the layout of Eigen types or on assert-dependent classes.
#ifndef OPSPACE_ABI_TAG
#define OPSPACE_ABI_TAG                                                                \
  OPSPACE_ABI_COMPILER "/eigen-" OPSPACE_STR(EIGEN_WORLD_VERSION) "." OPSPACE_STR(     \
      EIGEN_MAJOR_VERSION) "." OPSPACE_STR(EIGEN_MINOR_VERSION) "/" OPSPACE_ABI_NDEBUG \
                                                                "/" OPSPACE_ABI_ARCH   \
                                                                "-" OPSPACE_ABI_SIMD   \
                                                                "/align-" OPSPACE_STR( \
                                                                    EIGEN_MAX_ALIGN_BYTES)
#endif

/// The hash of the SDK headers the code is compiled against (the first 16 hex digits of a
/// SHA-256 over every opspace/*.hpp by path and content), given on the command line by
/// opspace_add_plugin and, for the host, by plugins/CMakeLists.txt (cmake/OpspacePlugin.cmake).
#ifndef OPSPACE_SDK_HEADERS_HASH
#define OPSPACE_SDK_HEADERS_HASH "unknown"
#endif
#if defined(__VERSION__)
#define OPSPACE_FINGERPRINT_COMPILER OPSPACE_ABI_COMPILER " " __VERSION__
#else
#define OPSPACE_FINGERPRINT_COMPILER OPSPACE_ABI_COMPILER
#endif

/// What the ABI tag's sizes and flags miss: a member added or reordered, a virtual function
/// changed (the headers' hash), Eigen's static alignment, libstdc++'s std::string ABI and the
/// exact compiler version. The host refuses a plugin whose fingerprint is not its own.
#ifndef OPSPACE_FINGERPRINT
#define OPSPACE_FINGERPRINT                                                             \
  "sdk-" OPSPACE_SDK_HEADERS_HASH                                                       \
  "/static-align-" OPSPACE_STR(EIGEN_MAX_STATIC_ALIGN_BYTES) "/cxx11-abi-" OPSPACE_STR( \
      _GLIBCXX_USE_CXX11_ABI) "/" OPSPACE_FINGERPRINT_COMPILER
#endif

namespace opspace {

enum class PluginKind { kStrategy, kPotential };

/// The info record every plugin exports as `opspace_plugin_info`. Plain C data: readable before
/// the host trusts anything else in the library.
struct PluginInfo {
  int interface_version;
  const char* abi_tag;
  const char* kind;  ///< "strategy" or "potential"
  const char* name;
  const char* version;
  const char* description;
  const char* fingerprint;  ///< OPSPACE_FINGERPRINT (read once interface_version matches).
  /// What the plugin needs of the robot, ','-separated names of opspace/plugin/requirements.hpp
  /// ("" or null: nothing).
  const char* requirements;
};

/// The host's own interface version, ABI tag and fingerprint.
int hostInterfaceVersion();
const char* hostAbiTag();
const char* hostFingerprint();

}  // namespace opspace
