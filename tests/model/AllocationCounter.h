// Counting heap allocations, for the tests that prove an evaluation allocates nothing.
// The model suite's program replaces the global operator new (AllocationCounter.cpp) with
// one that forwards to malloc and counts the calls a thread makes while it is counting:
// gtest and other threads may allocate at any time, and only the measured call counts.
// One replacement for the whole program, since a program can have only one.
#pragma once

namespace reconsim::test {

void start_counting_allocations();
long stop_counting_allocations();  // the allocations this thread made since the start

// The allocations `f` makes on this thread.
template <class F>
long allocations_during(F&& f) {
  start_counting_allocations();
  f();
  return stop_counting_allocations();
}

}  // namespace reconsim::test
