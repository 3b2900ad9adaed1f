# SumByKey (parallel/SumByKey.hpp): per-key sums in one sorted pass, on every back-end
# (a kernel source: with CUDA built its CUDA cases run the device path and compare it with
# the CPU on the same input).
gcsph_add_test(parallelSumByKeyTest
  KERNEL_SOURCES ${CMAKE_CURRENT_LIST_DIR}/SumByKeyTest.cpp
  DEPENDS gcsph::parallel)
