// Throughput of the SPH passes over a neighbour view: (ii) the correction pass (B and
// Bhat, 57 accumulators: Binv 6, T 18, S 18, first term of Chat 15), (iii) a corrected
// scalar gradient pass and (iv) a corrected scalar Laplacian pass, at 10^5 and 10^6
// particles on a jittered lattice sorted by cell, support 2.4 and 3 delta0, float and
// double, by cell walk against the stored list in its two layouts (rows: CSR; slices:
// sliced ELL, CsrNeighbourView.hpp).
// Counters: pairs/s (ordered pairs visited, each pair twice) and particles/s. The list
// build itself is gcsphNeighbourBenchmark's.
// Back-end: --backend=cpu|cuda|auto or GCSPH_BENCH_BACKEND (BenchmarkSupport.hpp).
#include "BenchmarkSupport.hpp"
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/ParallelFor.hpp"
#include "sph/CorrectedGradient.hpp"
#include "sph/CorrectedLaplacian.hpp"
#include "sph/CorrectionTensors.hpp"
#include "sph/NeighbourSearch.hpp"
#include "sph/QuinticKernel.hpp"

namespace {

using namespace gcsph;

enum class Pass { correction = 0, gradient = 1, laplacian = 2 };
const char* passName(Pass p)
{
  return p == Pass::correction ? "correction" : p == Pass::gradient ? "gradient" : "laplacian";
}

template <class Real>
struct Sine {
  parallel::Span<const Vec3<Real>> x;
  parallel::Span<Real> f;
  GCSPH_HD void operator()(Index i) const { f[i] = std::sin(Real(6) * x[i].x) * std::cos(Real(5) * x[i].y) + x[i].z; }
};

// state.range(0): particles; range(1): support radius in tenths of delta0; range(2): pass;
// range(3): 0 = cell walk, 1 = stored list in rows (CSR), 2 = in slices (sliced ELL).
template <class Real>
void operatorPass(benchmark::State& state, parallel::Backend backend)
{
  const parallel::Exec exec{backend};
  double delta0 = 0;
  sph::PeriodicBox<Real> box;
  const auto host = bench::jitteredLattice<Real>(state.range(0), delta0, box);
  const Real radius = static_cast<Real>(delta0 * static_cast<double>(state.range(1)) / 10.0);
  const Pass pass = static_cast<Pass>(state.range(2));
  const bool csr = state.range(3) != 0;
  const sph::NeighbourListLayout layout =
      state.range(3) == 2 ? sph::NeighbourListLayout::slices : sph::NeighbourListLayout::rows;
  const sph::QuinticKernel<Real> kernel(radius / sph::QuinticKernel<Real>::kappa);

  sph::NeighbourSearch<Real> search(exec, box, radius, Real(0), sph::defaultCellsPerSupport, layout);
  parallel::DeviceArray<Vec3<Real>> x(exec.backend, host), sorted(exec, static_cast<Index>(host.size()));
  parallel::gather(exec, x.cview(), search.sort(x.cview()), sorted.view());
  x.swap(sorted);
  search.buildCsr(x.cview());
  const Index n = x.size();
  const sph::ParticleRange all = sph::ParticleRange::all(n);

  parallel::DeviceArray<Real> volume(exec, n), f(exec, n), lap(exec, n);
  parallel::fill(exec, volume.view(), static_cast<Real>(delta0 * delta0 * delta0));
  parallel::parallelFor(exec, n, Sine<Real>{x.cview(), f.view()});
  parallel::DeviceArray<sph::SymTensor3<Real>> b(exec, n), bhat(exec, n);
  parallel::DeviceArray<std::int32_t> flags(exec, n);
  parallel::DeviceArray<Vec3<Real>> grad(exec, n);
  const sph::CorrectionOutput<Real> out{b.view(), bhat.view(), flags.view()};
  const sph::OperatorFields<Real> fields{volume.cview(), b.cview(), bhat.cview()};

  auto run = [&](const auto& nv) {
    switch (pass) {
      case Pass::correction:
        sph::computeCorrectionTensors<Real>(exec, kernel, nv, volume.cview(), all, out, search.workspace());
        break;
      case Pass::gradient: sph::correctedGradient<Real>(exec, kernel, nv, fields, f.cview(), all, grad.view()); break;
      case Pass::laplacian:
        sph::correctedLaplacian<Real>(exec, kernel, nv, fields, f.cview(), grad.cview(), all, lap.view());
        break;
    }
    parallel::synchronize(exec);
  };
  auto loop = [&](const auto& nv) {
    // Inputs of the timed pass: B and Bhat, and the gradient for the Laplacian.
    sph::computeCorrectionTensors<Real>(exec, kernel, nv, volume.cview(), all, out, search.workspace());
    sph::correctedGradient<Real>(exec, kernel, nv, fields, f.cview(), all, grad.view());
    run(nv);  // warm-up
    for (auto _ : state) run(nv);
  };
  if (csr)
    loop(search.csr(x.cview()));
  else
    loop(search.cellWalk(x.cview()));

  const double pairs = static_cast<double>(search.csrList().pairCount());
  state.counters["pairs/particle"] = pairs / n;
  state.counters["pairs/s"] = benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["particles/s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(std::string(parallel::backendName(backend)) + " " + passName(pass) +
                 (!csr ? " cellwalk" : layout == sph::NeighbourListLayout::slices ? " csr slices" : " csr rows"));
}

void arguments(benchmark::internal::Benchmark* b)
{
  for (long n : {100000L, 1000000L})
    for (long support : {24L, 30L})
      for (long pass : {0L, 1L, 2L})
        for (long csr : {1L, 2L, 0L}) b->Args({n, support, pass, csr});
  b->ArgNames({"N", "R/delta0*10", "pass", "csr"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

int main(int argc, char** argv)
{
  return bench::benchmarkMain(argc, argv, "gcsphOperatorBenchmark", [](parallel::Backend b) {
    benchmark::RegisterBenchmark("operatorPass<float>", operatorPass<float>, b)->Apply(arguments);
    benchmark::RegisterBenchmark("operatorPass<double>", operatorPass<double>, b)->Apply(arguments);
  });
}
