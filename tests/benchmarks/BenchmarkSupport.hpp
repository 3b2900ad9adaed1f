#pragma once
// What every gcsph benchmark shares: the back-end choice (--backend=cpu|cuda|auto, or the
// environment variable GCSPH_BENCH_BACKEND; default cpu), the context lines (back-end,
// device), and the particle set most of them time: a jittered lattice.
#include "parallel/Backend.hpp"
#include "parallel/Vec3.hpp"
#include "sph/PeriodicBox.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace gcsph::bench {

// n^3 particles (n = round(cbrt(target))) on a lattice of spacing delta0 = 1/n in the unit
// box, each moved by a uniform jitter of +-0.2 delta0 per axis, in lattice (x fastest)
// order, which is close to the sorted-by-cell order of a time loop. x is periodic, y and z
// are open, so both kinds of axis are walked.
template <class Real>
std::vector<Vec3<Real>> jitteredLattice(long target, double& delta0, sph::PeriodicBox<Real>& box)
{
  const int n = static_cast<int>(std::lround(std::cbrt(static_cast<double>(target))));
  delta0 = 1.0 / n;
  box.lower = Vec3<Real>{0, 0, 0};
  box.length = Vec3<Real>{1, 1, 1};
  box.periodic[0] = true;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> jitter(-0.2 * delta0, 0.2 * delta0);
  std::vector<Vec3<Real>> x;
  x.reserve(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3d p{(i + 0.5) * delta0 + jitter(rng), (j + 0.5) * delta0 + jitter(rng),
                      (k + 0.5) * delta0 + jitter(rng)};
        x.push_back(box.wrap(p.cast<Real>()));
      }
  return x;
}

// The main of a benchmark: takes --backend=... out of argv, then registers (with the
// back-end) and runs the benchmarks. Returns the process exit code.
inline int benchmarkMain(int argc, char** argv, const char* name,
                         const std::function<void(parallel::Backend)>& registerBenchmarks)
{
  std::string backend = "cpu";
  if (const char* env = std::getenv("GCSPH_BENCH_BACKEND")) backend = env;
  int kept = 1;
  for (int a = 1; a < argc; ++a) {
    if (std::strncmp(argv[a], "--backend=", 10) == 0)
      backend = argv[a] + 10;
    else
      argv[kept++] = argv[a];
  }
  argc = kept;
  parallel::Backend b = parallel::Backend::cpu;
  try {
    b = parallel::parseBackend(backend);
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << '\n';
    return 1;
  }
  registerBenchmarks(b);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("backend", std::string(parallel::backendName(b)));
  benchmark::AddCustomContext("device", parallel::describeDevice(b));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace gcsph::bench
