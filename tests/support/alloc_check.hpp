// Whether this test program counts heap allocations. It does when it links opspace_alloc_counter,
// except in the sanitizer build, which leaves the counting operator new out so that ASan keeps
// its own (OPSPACE_NO_REPLACE_NEW, core/CMakeLists.txt). There the count stays 0: the allocation
// checks hold vacuously and only the code they call is checked, by the sanitizers.
#pragma once

#include "opspace/math/alloc_counter.hpp"

namespace opspace::test {

#ifdef OPSPACE_NO_REPLACE_NEW
inline constexpr bool kCountsAllocations = false;
#else
inline constexpr bool kCountsAllocations = true;
#endif

}  // namespace opspace::test
