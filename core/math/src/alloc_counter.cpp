#include "opspace/math/alloc_counter.hpp"

#include <atomic>

namespace opspace {

namespace {
std::atomic<std::uint64_t> g_count{0};
std::atomic<bool> g_enabled{false};
}  // namespace

std::uint64_t allocationCount() {
  return g_count.load(std::memory_order_relaxed);
}
bool allocationCountingEnabled() {
  return g_enabled.load(std::memory_order_relaxed);
}

namespace detail {
void noteAllocation() {
  g_count.fetch_add(1, std::memory_order_relaxed);
}
void enableAllocationCounting() {
  g_enabled.store(true, std::memory_order_relaxed);
}
}  // namespace detail

}  // namespace opspace
