// Throughput of the primitives of libraries/parallel at particle counts of a run (2^20 and
// 2^23): reduceSum of doubles, exclusiveScan of Index counts, stableSortByKey of random
// 32-bit keys and of nearly sorted 18-bit cell keys (a time loop's re-sort), and gather of
// Vec3d (a field's reorder). Counters: items/s and bytes/s (bytes each primitive must at
// least read and write), to set against deviceBandwidth's measured copy bandwidth.
//
// Back-end: --backend=cpu|cuda|auto on the command line, or GCSPH_BENCH_BACKEND
// (default cpu). Run by hand: build/<preset>/tests/benchmarks/gcsphParallelBenchmark.
// A kernel source: reduceSum is a template whose CUDA path needs nvcc.
#include "BenchmarkSupport.hpp"
#include "parallel/Algorithms.hpp"
#include "parallel/Backend.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "parallel/Vec3.hpp"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace gcsph;
using parallel::Backend;
using parallel::DeviceArray;
using parallel::Exec;

void setRates(benchmark::State& state, Index n, double bytesPerItem)
{
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * n);
  state.SetBytesProcessed(static_cast<std::int64_t>(static_cast<double>(state.iterations()) * n * bytesPerItem));
}

struct LoadDouble {
  const double* p;
  GCSPH_HD double operator()(Index i) const { return p[i]; }
};

void reduceSumDouble(benchmark::State& state, Backend b)
{
  const Exec exec{b};
  const auto n = static_cast<Index>(state.range(0));
  DeviceArray<double> x(b, std::vector<double>(static_cast<std::size_t>(n), 0.5));
  parallel::Workspace ws(b);
  for (auto _ : state)
    benchmark::DoNotOptimize(parallel::reduceSum<double>(exec, n, LoadDouble{x.data()}, ws));
  setRates(state, n, sizeof(double));
}

void exclusiveScanIndex(benchmark::State& state, Backend b)
{
  const Exec exec{b};
  const auto n = static_cast<Index>(state.range(0));
  std::vector<Index> counts(static_cast<std::size_t>(n));
  std::mt19937 rng(1);
  for (auto& c : counts)
    c = std::uniform_int_distribution<Index>(0, 60)(rng);
  DeviceArray<Index> in(b, counts), out(exec, n);
  parallel::Workspace ws(b);
  for (auto _ : state)
    benchmark::DoNotOptimize(parallel::exclusiveScan(exec, in.cview(), out.view(), ws));
  setRates(state, n, 2 * sizeof(Index));
}

// range(1) = 0: random 32-bit keys; 1: cell keys of 18 bits, sorted, then 5% of the
// particles moved to a neighbouring cell (what a re-sort after a few steps sees).
void stableSortByKey(benchmark::State& state, Backend b)
{
  const Exec exec{b};
  const auto n = static_cast<Index>(state.range(0));
  const bool cells = state.range(1) != 0;
  std::mt19937 rng(2);
  std::vector<std::uint32_t> keys(static_cast<std::size_t>(n));
  if (cells) {
    for (std::size_t i = 0; i < keys.size(); ++i)
      keys[i] = static_cast<std::uint32_t>((i * ((1u << 18) - 1u)) / keys.size());
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (auto& k : keys)
      if (u(rng) < 0.05)
        k = std::min<std::uint32_t>((1u << 18) - 1u, k + (u(rng) < 0.5 ? 1u : 64u));
  } else {
    for (auto& k : keys)
      k = static_cast<std::uint32_t>(rng());
  }
  const int keyBits = cells ? 18 : 32;
  DeviceArray<std::uint32_t> original(b, keys), k(exec, n);
  DeviceArray<Index> v(exec, n);
  parallel::Workspace ws(b);
  for (auto _ : state) {
    k.assign(original); // part of the timing: a sort's input is always fresh keys
    parallel::iota(exec, v.view());
    parallel::stableSortByKey(exec, k.view(), v.view(), ws, keyBits);
    parallel::synchronize(exec);
  }
  setRates(state, n, 2.0 * (sizeof(std::uint32_t) + sizeof(Index)));
  state.SetLabel(cells ? "18-bit cell keys, nearly sorted" : "random 32-bit keys");
}

void gatherVec3d(benchmark::State& state, Backend b)
{
  const Exec exec{b};
  const auto n = static_cast<Index>(state.range(0));
  std::vector<Index> map(static_cast<std::size_t>(n));
  std::iota(map.begin(), map.end(), Index{0});
  // A nearly sorted permutation: swap neighbours within blocks of 64, as a re-sort does.
  std::mt19937 rng(3);
  for (std::size_t i = 0; i + 64 <= map.size(); i += 64)
    std::shuffle(map.begin() + i, map.begin() + i + 64, rng);
  DeviceArray<Vec3d> src(b, std::vector<Vec3d>(static_cast<std::size_t>(n), Vec3d{1, 2, 3})), dst(exec, n);
  DeviceArray<Index> m(b, map);
  for (auto _ : state) {
    parallel::gather(exec, src.cview(), m.cview(), dst.view());
    parallel::synchronize(exec);
  }
  setRates(state, n, 2.0 * sizeof(Vec3d) + sizeof(Index));
}

void sizes(benchmark::internal::Benchmark* bm)
{
  bm->Arg(1 << 20)->Arg(1 << 23)->ArgName("N")->Unit(benchmark::kMillisecond)->UseRealTime();
}
void sortSizes(benchmark::internal::Benchmark* bm)
{
  for (long n : {1L << 20, 1L << 23})
    for (long cells : {0L, 1L})
      bm->Args({n, cells});
  bm->ArgNames({"N", "cells"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

} // namespace

int main(int argc, char** argv)
{
  return gcsph::bench::benchmarkMain(argc, argv, "gcsphParallelBenchmark", [](Backend b) {
    benchmark::RegisterBenchmark("reduceSum<double>", reduceSumDouble, b)->Apply(sizes);
    benchmark::RegisterBenchmark("exclusiveScan<Index>", exclusiveScanIndex, b)->Apply(sizes);
    benchmark::RegisterBenchmark("stableSortByKey", stableSortByKey, b)->Apply(sortSizes);
    benchmark::RegisterBenchmark("gather<Vec3d>", gatherVec3d, b)->Apply(sizes);
  });
}
