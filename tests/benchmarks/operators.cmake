# gcsphOperatorBenchmark: correction, gradient and Laplacian passes, cell walk against CSR.
# A kernel source: it instantiates the pass templates for the chosen back-end.
gcsph_add_benchmark(gcsphOperatorBenchmark KERNEL_SOURCES OperatorBenchmark.cpp DEPENDS gcsph::sph)
