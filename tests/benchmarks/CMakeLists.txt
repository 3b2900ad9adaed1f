# Benchmarks (Google Benchmark, Debian's libbenchmark-dev). Not timed tests: run by hand or
# by tests/gpu/runOnDevice.sh; results go to RESULTS.md. Each part lives in <part>.cmake.
find_package(benchmark REQUIRED)

# gcsph_add_benchmark(name [SOURCES ...] [KERNEL_SOURCES ...] [DEPENDS ...])
function(gcsph_add_benchmark name)
  cmake_parse_arguments(A "" "" "SOURCES;KERNEL_SOURCES;DEPENDS" ${ARGN})
  list(TRANSFORM A_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  list(TRANSFORM A_KERNEL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  add_executable(${name} ${A_SOURCES} ${A_KERNEL_SOURCES})
  gcsph_mark_kernel_sources(${A_KERNEL_SOURCES})
  gcsph_apply_common(${name})
  target_link_libraries(${name} PRIVATE ${A_DEPENDS} benchmark::benchmark)
endfunction()

file(GLOB gcsphBenchmarkParts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${gcsphBenchmarkParts})
  include(${part})
endforeach()
