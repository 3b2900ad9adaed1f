# Field I/O throughput (MB/s, entries/s) at 10^6 entries: ascii and binary, scalar and
# vector. Run by hand: build/<preset>/tests/benchmarks/gcsphFieldIOBenchmark.
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    message(FATAL_ERROR "Google Benchmark not found: install libbenchmark-dev, or configure with -DGCSPH_BUILD_BENCHMARKS=OFF")
  endif()
endif()
add_executable(gcsphFieldIOBenchmark ${CMAKE_CURRENT_LIST_DIR}/FieldIOBenchmark.cpp)
gcsph_apply_common(gcsphFieldIOBenchmark)
target_link_libraries(gcsphFieldIOBenchmark PRIVATE gcsph::core benchmark::benchmark)
