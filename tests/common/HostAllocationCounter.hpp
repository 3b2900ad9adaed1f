#pragma once
// Counts the host memory-space allocations of gcsph (parallel::allocateBytes: every
// DeviceArray and Workspace buffer of the CPU back-end goes through std::aligned_alloc)
// made by the whole test process: HostAllocationCounter.cpp, linked into a test executable,
// interposes aligned_alloc. Test-only; nothing else in the process uses aligned_alloc.
//
//   const long before = test::hostAllocations();
//   solver.step();
//   EXPECT_EQ(test::hostAllocations(), before);   // a warm step allocates no array
namespace gcsph::test {

long hostAllocations();

}  // namespace gcsph::test
