# deviceBandwidth: measured copy bandwidth (the bandwidth floor of the performance model).
# A kernel source so that the CUDA build times device-to-device cudaMemcpy.
gcsph_add_benchmark(deviceBandwidth KERNEL_SOURCES DeviceBandwidth.cpp DEPENDS gcsph::parallel)
# gcsphParallelBenchmark: throughput of reduce, scan, sort and gather (Google Benchmark).
# Run by hand: build/<preset>/tests/benchmarks/gcsphParallelBenchmark [--backend=cpu|cuda]
gcsph_add_benchmark(gcsphParallelBenchmark KERNEL_SOURCES ParallelBenchmark.cpp DEPENDS gcsph::parallel)
