// deviceBandwidth: the measured copy bandwidth of the memory the particle kernels stream
// through, for the performance floor of DESIGN.md ("Performance approach": bytes moved per
// step against the GPU's measured bandwidth). On CUDA it times cudaMemcpy device to device
// with events; on the CPU an OpenMP-parallel memcpy (one chunk per thread, so the pages of
// each chunk are first touched by the thread that copies them). Reports the median of the
// repetitions; a copy of B bytes moves 2 B (read and write), and that is what is counted.
//
//   deviceBandwidth [-backend cpu|cuda|auto] [-mib N] [-repeat N]
#include "parallel/Backend.hpp"
#include "parallel/DeviceMemory.hpp"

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
    const double median = s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
    const double gbs = 2.0 * static_cast<double>(bytes) / median * 1e-9;
    std::printf("device %s\n", gcsph::parallel::describeDevice(b).c_str());
    std::printf("copy of %zu MiB, %d repetitions: min %.3f ms, median %.3f ms, max %.3f ms\n", o.mib, o.repeat,
                1e3 * s.front(), 1e3 * median, 1e3 * s.back());
    std::printf("copy bandwidth %.1f GB/s (read + write, median)\n", gbs);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deviceBandwidth: %s\n", e.what());
    return 1;
  }
}
