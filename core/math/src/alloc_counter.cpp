#include "opspace/math/alloc_counter.hpp"

#include <atomic>

namespace opspace {

namespace {
thread_local std::uint64_t t_count = 0;  // constant-initialised: no TLS constructor to run
std::atomic<bool> g_enabled{false};
}  // namespace

std::uint64_t allocationCount() {
  return t_count;
}
bool allocationCountingEnabled() {
  return g_enabled.load(std::memory_order_relaxed);
}

namespace detail {
void noteAllocation() {
  ++t_count;
}
void enableAllocationCounting() {
  g_enabled.store(true, std::memory_order_relaxed);
}
}  // namespace detail

}  // namespace opspace
