// Counts heap allocations made by the calling thread, so that a test can prove a hot path
// allocates nothing:
//   fsmc::test::AllocationCounter counter;
//   hot_path();
//   EXPECT_EQ(counter.allocations(), 0);
// The replacement operator new lives in allocation_counter.cpp, linked into the core tests.
#pragma once

#include <cstddef>

namespace fsmc::test {

//! Number of calls to the global operator new made by this thread since the program started.
std::size_t allocations_so_far() noexcept;

class AllocationCounter {
public:
  AllocationCounter() noexcept : start_(allocations_so_far()) {}
  [[nodiscard]] std::size_t allocations() const noexcept { return allocations_so_far() - start_; }

private:
  std::size_t start_;
};

}  // namespace fsmc::test
