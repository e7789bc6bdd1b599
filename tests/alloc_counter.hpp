#pragma once
// Counts heap allocations on this thread between start() and stop(), through the interposed malloc
// family (or, under AddressSanitizer, its allocation hook; alloc_counter.cpp).
// For "no heap allocation in the control loop" tests.
#include <cstddef>

namespace ikb::test {

void alloc_counter_start();
// Allocations since start().
std::size_t alloc_counter_stop();

}  // namespace ikb::test
