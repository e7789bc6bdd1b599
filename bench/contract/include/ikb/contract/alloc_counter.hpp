#pragma once
// Counts heap allocations on this thread between start() and stop(), through a replaced global
// malloc family (src/alloc_counter.cpp), in every program that links ikb::contract. For "no heap
// allocation in the control loop": the contract suite, the tests and `ikbench check-solver`.
#include <cstddef>

namespace ikb::contract {

void alloc_counter_start();
// Allocations since start().
std::size_t alloc_counter_stop();

}  // namespace ikb::contract
