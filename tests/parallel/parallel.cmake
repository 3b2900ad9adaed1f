# Unit tests of libraries/parallel, one source instantiated per back-end. The kernel test
# sources are compiled by nvcc when CUDA is built, so their CUDA cases run the device
# paths and compare them with the CPU on the same input; HostUnitTest.cpp is a plain C++
# unit on purpose (it checks what a host-only translation unit may and may not call).
gcsph_add_test(parallelTests
  SOURCES HostUnitTest.cpp
  KERNEL_SOURCES DeviceArrayTest.cpp ReduceTest.cpp ScanSortTest.cpp GatherFillAtomicTest.cpp StageTimerTest.cpp
  DEPENDS gcsph::parallel)
