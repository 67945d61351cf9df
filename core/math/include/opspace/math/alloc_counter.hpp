// Heap-allocation counting, for the "no allocation per cycle" checks (Pinocchio's habit).
// Counting is active only in programs that link the opspace_alloc_counter library, which
// replaces the global operator new; elsewhere allocationCount() stays 0 and
// allocationCountingEnabled() is false.
#pragma once

#include <cstdint>

namespace opspace {

/// Calls of operator new (any form) so far on the calling thread: a run's log thread
/// (runner/src/run_log_thread.hpp) allocates beside the loop's counted sections, not in them.
std::uint64_t allocationCount();
/// True when the replacement operator new is linked in.
bool allocationCountingEnabled();

namespace detail {
void noteAllocation();
void enableAllocationCounting();
}  // namespace detail

}  // namespace opspace
