# gcsphDictionaryBenchmark: parse throughput of large lists (host only).
gcsph_add_benchmark(gcsphDictionaryBenchmark SOURCES DictionaryBenchmark.cpp DEPENDS gcsph::core gcsph::parallel)
