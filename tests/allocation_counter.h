// Counts heap allocations made while an AllocationCounter is alive, so tests can check
// that f and solver steps allocate nothing (docs/architecture.md: "no per-step allocation").
// The global operator new/delete are replaced in allocation_counter.cpp for the whole
// test binary; they count only while at least one counter is alive, otherwise they
// behave exactly like the standard ones.
#pragma once

namespace solverlab::testing {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  // Allocations (any thread) since this counter was created.
  long count() const;

 private:
  long start_;
};

}  // namespace solverlab::testing
