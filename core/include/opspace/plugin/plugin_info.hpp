// What every plugin library exports (through Boost.DLL aliases), and the ABI tag the host checks.
#pragma once

#include <Eigen/Core>

#include "opspace/plugin/parameters.hpp"

/// Bumped on any change of the Strategy / NullSpacePotential / StrategyInput layouts.
/// 2: Strategy::decide (the re-anchor decided before compute); StrategyOutput::restart_trajectory
/// removed.
#ifndef OPSPACE_INTERFACE_VERSION
#define OPSPACE_INTERFACE_VERSION 2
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
#define OPSPACE_ABI_TAG                                                                      \
  OPSPACE_ABI_COMPILER "/eigen-" OPSPACE_STR(EIGEN_WORLD_VERSION) "." OPSPACE_STR(          \
      EIGEN_MAJOR_VERSION) "." OPSPACE_STR(EIGEN_MINOR_VERSION) "/" OPSPACE_ABI_NDEBUG "/" \
      OPSPACE_ABI_ARCH "-" OPSPACE_ABI_SIMD "/align-" OPSPACE_STR(EIGEN_MAX_ALIGN_BYTES)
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
};

/// The host's own interface version and ABI tag.
int hostInterfaceVersion();
const char* hostAbiTag();

}  // namespace opspace
