# Neighbour-list build throughput (particles/s, pairs/s) at 10^5 and 10^6 particles,
# support 2.4 and 3 delta0, float and double, cell list alone and with the CSR list.
# Run by hand: build/<preset>/tests/benchmarks/gcsphNeighbourBenchmark [--backend=cpu|cuda]
# (or GCSPH_BENCH_BACKEND). The source launches no kernels itself (the library does), so
# it is an ordinary C++ source on both presets.
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    message(FATAL_ERROR "Google Benchmark not found: install libbenchmark-dev, or configure with -DGCSPH_BUILD_BENCHMARKS=OFF")
  endif()
endif()
add_executable(gcsphNeighbourBenchmark ${CMAKE_CURRENT_LIST_DIR}/NeighbourBenchmark.cpp)
gcsph_apply_common(gcsphNeighbourBenchmark)
target_link_libraries(gcsphNeighbourBenchmark PRIVATE gcsph::sph gcsph::parallel gcsph::core benchmark::benchmark)
