# deviceBandwidth: measured copy bandwidth (the bandwidth floor of the performance model).
# A kernel source so that the CUDA build times device-to-device cudaMemcpy.
add_executable(deviceBandwidth ${CMAKE_CURRENT_LIST_DIR}/DeviceBandwidth.cpp)
gcsph_mark_kernel_sources(${CMAKE_CURRENT_LIST_DIR}/DeviceBandwidth.cpp)
gcsph_apply_common(deviceBandwidth)
target_link_libraries(deviceBandwidth PRIVATE gcsph::parallel)

# gcsphParallelBenchmark: throughput of reduce, scan, sort and gather (Google Benchmark).
# Run by hand: build/<preset>/tests/benchmarks/gcsphParallelBenchmark [--backend=cpu|cuda]
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    message(FATAL_ERROR "Google Benchmark not found: install libbenchmark-dev, or configure with -DGCSPH_BUILD_BENCHMARKS=OFF")
  endif()
endif()
add_executable(gcsphParallelBenchmark ${CMAKE_CURRENT_LIST_DIR}/ParallelBenchmark.cpp)
gcsph_mark_kernel_sources(${CMAKE_CURRENT_LIST_DIR}/ParallelBenchmark.cpp)
gcsph_apply_common(gcsphParallelBenchmark)
target_link_libraries(gcsphParallelBenchmark PRIVATE gcsph::parallel benchmark::benchmark)
