// Run-time heap gate for host and qemu tests: counts every global operator new and every
// malloc/calloc/realloc made from statically linked code (the core), so a test can assert
// that a call under test allocates nothing. The link-time gate is tests/core's symbol check.
#pragma once

#include <cstddef>

namespace stride::test {

/// Allocations (operator new + malloc family) since the process started.
std::size_t allocation_count();

/// Counts the allocations made while it lives.
class AllocationScope {
 public:
  AllocationScope() : start_(allocation_count()) {}
  std::size_t allocations() const { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace stride::test

/// Asserts that `statement` performs no heap allocation.
#define STRIDE_EXPECT_NO_ALLOCATION(statement)                                         \
  do {                                                                                 \
    const ::stride::test::AllocationScope stride_allocation_scope_;                    \
    statement;                                                                         \
    EXPECT_EQ(stride_allocation_scope_.allocations(), 0u) << "allocated: " #statement; \
  } while (false)
