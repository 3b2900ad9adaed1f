// Neighbour-list build throughput: cell list (keys, stable sort by cell, cell ranges),
// the caller's reorder of the positions, and the CSR list (count, scan, fill), at 10^5
// and 10^6 particles on a jittered lattice of spacing delta0, support 2.4 and 3 delta0,
// float and double, with 1, 2 or 3 cells per support radius (CellGrid::reach: the culled
// walk's candidates against its cell-range overhead), the list in rows (CSR) or slices
// (sliced ELL, CsrNeighbourView.hpp). Counters: particles/s and pairs/s (ordered pairs, i.e. each pair twice).
//
// Back-end: --backend=cpu|cuda|auto on the command line, or GCSPH_BENCH_BACKEND (default
// cpu; BenchmarkSupport.hpp). Run by hand: build/<preset>/tests/benchmarks/gcsphNeighbourBenchmark.
// The particles are sorted once before timing: a time loop re-sorts particles that are
// already nearly in cell order, which is the case measured here.
#include "BenchmarkSupport.hpp"
#include "parallel/Algorithms.hpp"
#include "parallel/Backend.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "sph/NeighbourSearch.hpp"

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

using namespace gcsph;

// state.range(0): particles; state.range(1): support radius in tenths of delta0;
// state.range(2): 0 cells only, 1 also the list in rows, 2 in slices; state.range(3): cells
// per support radius.
template <class Real>
void neighbourBuild(benchmark::State& state, parallel::Backend backend)
{
  const parallel::Exec exec{backend};
  double delta0 = 0;
  sph::PeriodicBox<Real> box;
  const auto host = bench::jitteredLattice<Real>(state.range(0), delta0, box);
  const Real radius = static_cast<Real>(delta0 * static_cast<double>(state.range(1)) / 10.0);
  const bool withCsr = state.range(2) != 0;
  const sph::NeighbourListLayout layout =
      state.range(2) == 2 ? sph::NeighbourListLayout::slices : sph::NeighbourListLayout::rows;
  sph::NeighbourSearch<Real> search(exec, box, radius, Real(0), static_cast<int>(state.range(3)), layout);
  parallel::DeviceArray<Vec3<Real>> x(exec.backend, host);
  parallel::DeviceArray<Vec3<Real>> sorted(exec, x.size());
  auto step = [&] {
    const auto perm = search.sort(x.cview());
    parallel::gather(exec, x.cview(), perm, sorted.view());
    x.swap(sorted);
    if (withCsr) search.buildCsr(x.cview());
    parallel::synchronize(exec);
  };
  step();  // sorted order and warm arrays
  if (withCsr) step();
  for (auto _ : state) step();
  const double n = static_cast<double>(x.size());
  state.counters["particles"] = n;
  state.counters["particles/s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  if (withCsr) {
    const double pairs = static_cast<double>(search.csrList().pairCount());
    state.counters["pairs/particle"] = pairs / n;
    state.counters["pairs/s"] = benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  }
  state.SetLabel(std::string(parallel::backendName(exec.backend)) + (!withCsr ? " cells" : layout == sph::NeighbourListLayout::slices ? " cells+csr slices" : " cells+csr rows") + ", " +
                 std::to_string(state.range(3)) + " cells/R");
}

void arguments(benchmark::internal::Benchmark* b)
{
  for (long n : {100000L, 1000000L})
    for (long support : {24L, 30L})
      for (long csr : {0L, 1L, 2L})
        for (long reach : {1L, 2L, 3L})
          if (csr >= 1 || reach < 3) b->Args({n, support, csr, reach});
  b->ArgNames({"N", "R/delta0*10", "csr", "cells/R"})->Unit(benchmark::kMillisecond)->UseRealTime();
}


}  // namespace

int main(int argc, char** argv)
{
  return gcsph::bench::benchmarkMain(argc, argv, "gcsphNeighbourBenchmark", [](gcsph::parallel::Backend b) {
    benchmark::RegisterBenchmark("neighbourBuild<float>", neighbourBuild<float>, b)->Apply(arguments);
    benchmark::RegisterBenchmark("neighbourBuild<double>", neighbourBuild<double>, b)->Apply(arguments);
  });
}
