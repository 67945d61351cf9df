// The entry point of the module opspace_sweep_merge.so: mergeSweep (merge.cpp), through which the
// program reaches it (src/merge_proxy.cpp) only for `opspace sweep merge|local`.
#pragma once

#include "opspace/sweep/merge.hpp"

namespace opspace::sweep {

using MergeSweepEntry = void (*)(const SweepMeta&, MergeSummary&);
inline constexpr const char* kMergeSweepEntry = "opspace_merge_sweep";

}  // namespace opspace::sweep
