// deviceBandwidth: the measured copy bandwidth of the memory the particle kernels stream
// through, for the performance floor of DESIGN.md ("Performance approach": bytes moved per
// step against the GPU's measured bandwidth). On CUDA it times cudaMemcpy device to device
// with events; on the CPU an OpenMP-parallel memcpy (one chunk per thread, so the pages of
// each chunk are first touched by the thread that copies them). Reports the median of the
// repetitions; a copy of B bytes moves 2 B (read and write), and that is what is counted.
// Then the fp32 rate, for the arithmetic floor (issue 7: the floor from the measured
// bandwidth and fp32 rate, measured in the same run): a kernel of parallelFor (one source,
// both back-ends) whose every thread runs 8 independent chains of fused multiply-adds
// (2 flops each), median of the repetitions.
//
//   deviceBandwidth [-backend cpu|cuda|auto] [-mib N] [-repeat N]
#include "parallel/Backend.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/DeviceMemory.hpp"
#include "parallel/Exec.hpp"
#include "parallel/ParallelFor.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <omp.h>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__CUDACC__)
#include "parallel/CudaCheck.hpp"
#endif

namespace {

using gcsph::parallel::Backend;

struct Options {
  std::string backend = "auto";
  std::size_t mib = 1024;
  int repeat = 10;
};

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc)
        throw std::invalid_argument("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "-backend")
      o.backend = value();
    else if (a == "-mib")
      o.mib = std::stoul(value());
    else if (a == "-repeat")
      o.repeat = std::stoi(value());
    else if (a == "-help" || a == "--help") {
      std::printf("usage: deviceBandwidth [-backend cpu|cuda|auto] [-mib N (1024)] [-repeat N (10)]\n");
      std::exit(0);
    } else
      throw std::invalid_argument("unknown option '" + a + "' (try -help)");
  }
  if (o.mib == 0 || o.repeat < 1)
    throw std::invalid_argument("-mib and -repeat must be positive");
  return o;
}

// Seconds of each copy of `bytes` from src to dst.
std::vector<double> timeCopies(Backend b, void* dst, const void* src, std::size_t bytes, int repeat)
{
  std::vector<double> seconds;
  if (b == Backend::cuda) {
#if defined(__CUDACC__)
    cudaEvent_t start, stop;
    GCSPH_CUDA_CHECK(cudaEventCreate(&start));
    GCSPH_CUDA_CHECK(cudaEventCreate(&stop));
    GCSPH_CUDA_CHECK(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToDevice)); // warm-up
    for (int r = 0; r < repeat; ++r) {
      GCSPH_CUDA_CHECK(cudaEventRecord(start));
      GCSPH_CUDA_CHECK(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToDevice));
      GCSPH_CUDA_CHECK(cudaEventRecord(stop));
      GCSPH_CUDA_CHECK(cudaEventSynchronize(stop));
      float ms = 0.0f;
      GCSPH_CUDA_CHECK(cudaEventElapsedTime(&ms, start, stop));
      seconds.push_back(1e-3 * ms);
    }
    cudaEventDestroy(start);
    cudaEventDestroy(stop);
    return seconds;
#else
    throw std::runtime_error("the CUDA back-end is not built into this deviceBandwidth");
#endif
  }
  const auto chunkCopy = [&] {
#pragma omp parallel
    {
      const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t lo = bytes * t / nt, hi = bytes * (t + 1) / nt;
      std::memcpy(static_cast<char*>(dst) + lo, static_cast<const char*>(src) + lo, hi - lo);
    }
  };
  chunkCopy(); // warm-up: first touch
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    chunkCopy();
    const auto t1 = std::chrono::steady_clock::now();
    seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
  }
  return seconds;
}

// 8 independent multiply-add chains per thread: enough independent work to fill the
// pipelines (a GPU multiprocessor's 4 schedulers, a CPU core's two FMA ports), nothing
// the compiler may fold (float arithmetic, no fast-math).
struct FmaChains {
  gcsph::parallel::Span<float> out;
  int iterations;
  GCSPH_HD void operator()(gcsph::Index i) const
  {
    const float m = 0.9999999f, c = 1e-7f;
    float a[8];
    for (int q = 0; q < 8; ++q)
      a[q] = 1e-6f * static_cast<float>(i + q);
    for (int k = 0; k < iterations; ++k) {
#pragma unroll
      for (int q = 0; q < 8; ++q)
        a[q] = a[q] * m + c;
    }
    out[i] = ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
  }
};

// Seconds of each FmaChains launch over n threads.
std::vector<double> timeFma(Backend b, gcsph::Index n, int iterations, int repeat)
{
  const gcsph::parallel::Exec exec{b};
  gcsph::parallel::DeviceArray<float> out(b, n);
  const FmaChains f{out.view(), iterations};
  gcsph::parallel::parallelFor(exec, n, f);  // warm-up
  gcsph::parallel::synchronize(exec);
  std::vector<double> seconds;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    gcsph::parallel::parallelFor(exec, n, f);
    gcsph::parallel::synchronize(exec);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const std::vector<float> h = out.toHost();
  if (!(h[0] == h[0]))  // keeps the results alive; a NaN would mean a broken kernel
    throw std::runtime_error("the FMA kernel produced NaN");
  return seconds;
}

double medianOf(std::vector<double> s)
{
  std::sort(s.begin(), s.end());
  return s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
}

} // namespace

int main(int argc, char** argv)
{
  try {
    const Options o = parse(argc, argv);
    const Backend b = gcsph::parallel::parseBackend(o.backend);
    const std::size_t bytes = o.mib << 20;
    void* src = gcsph::parallel::allocateBytes(b, bytes);
    void* dst = gcsph::parallel::allocateBytes(b, bytes);
    gcsph::parallel::fillBytes(b, src, 1, bytes);
    auto s = timeCopies(b, dst, src, bytes, o.repeat);
    gcsph::parallel::freeBytes(b, src);
    gcsph::parallel::freeBytes(b, dst);
    std::sort(s.begin(), s.end());
    const double median = medianOf(s);
    const double gbs = 2.0 * static_cast<double>(bytes) / median * 1e-9;
    std::printf("device %s\n", gcsph::parallel::describeDevice(b).c_str());
    std::printf("copy of %zu MiB, %d repetitions: min %.3f ms, median %.3f ms, max %.3f ms\n", o.mib, o.repeat,
                1e3 * s.front(), 1e3 * median, 1e3 * s.back());
    std::printf("copy bandwidth %.1f GB/s (read + write, median)\n", gbs);
    // ~10^6 threads on a GPU (132 multiprocessors x 2048 resident, 4 waves), 16 per CPU thread.
    const gcsph::Index n = b == Backend::cuda ? gcsph::Index(1) << 20 : gcsph::Index(16 * omp_get_max_threads());
    const int iterations = b == Backend::cuda ? 8192 : 1 << 20;
    const double fma = medianOf(timeFma(b, n, iterations, o.repeat));
    const double flops = 16.0 * static_cast<double>(n) * static_cast<double>(iterations);
    std::printf("fp32 rate %.1f GFLOP/s (fused multiply-add chains, %lld threads x %d x 16 flops, median %.3f ms)\n",
                flops / fma * 1e-9, static_cast<long long>(n), iterations, 1e3 * fma);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deviceBandwidth: %s\n", e.what());
    return 1;
  }
}
