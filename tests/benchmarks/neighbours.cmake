# gcsphNeighbourBenchmark: neighbour-list build throughput (particles/s, pairs/s) at 10^5
# and 10^6 particles, support 2.4 and 3 delta0, float and double, cell list alone and with
# the CSR list. Run by hand: gcsphNeighbourBenchmark [--backend=cpu|cuda] (or
# GCSPH_BENCH_BACKEND). It launches no kernels itself (the library does): a plain source.
gcsph_add_benchmark(gcsphNeighbourBenchmark SOURCES NeighbourBenchmark.cpp DEPENDS gcsph::sph)
