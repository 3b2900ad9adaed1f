// Compiled by nvcc when the CUDA back-end is built (KERNEL_SOURCES).
#include "parallel/Backend.hpp"

#include "parallel/Exec.hpp"
#include "parallel/ParallelFor.hpp"

#include <fstream>
#include <omp.h>
#include <sstream>
#include <stdexcept>
#include <string>

#if defined(__CUDACC__)
#include "parallel/CudaCheck.hpp"
#endif

namespace gcsph::parallel {

std::string_view backendName(Backend b)
{
  return b == Backend::cuda ? "cuda" : "cpu";
}

bool cudaAvailable()
{
#if defined(__CUDACC__)
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess) {
    cudaGetLastError();  // clear the sticky "no device" error
    return false;
  }
  return count > 0;
#else
  return false;
#endif
}

Backend parseBackend(std::string_view name)
{
  if (name == "cpu") return Backend::cpu;
  if (name == "auto") return cudaAvailable() ? Backend::cuda : Backend::cpu;
  if (name == "cuda") {
    if (!cudaCompiled())
      throw std::runtime_error("backend cuda: this gcsph was built without the CUDA back-end "
                               "(configure with the `cuda` preset), use cpu or auto");
    if (!cudaAvailable()) throw std::runtime_error("backend cuda: no usable CUDA device found, use cpu or auto");
    return Backend::cuda;
  }
  throw std::runtime_error("unknown backend '" + std::string(name) + "': expected cpu, cuda or auto");
}

namespace {
std::string cpuModel()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown CPU";
}
}  // namespace

std::string describeDevice(Backend b)
{
  std::ostringstream os;
  if (b == Backend::cpu) {
    os << cpuModel() << ", " << omp_get_max_threads() << " OpenMP threads";
    return os.str();
  }
#if defined(__CUDACC__)
  int dev = 0;
  GCSPH_CUDA_CHECK(cudaGetDevice(&dev));
  cudaDeviceProp prop{};
  GCSPH_CUDA_CHECK(cudaGetDeviceProperties(&prop, dev));
  os << prop.name << " (sm_" << prop.major << prop.minor << ", " << prop.multiProcessorCount << " SMs, "
     << (prop.totalGlobalMem >> 20) << " MiB)";
  return os.str();
#else
  return "CUDA back-end not built";
#endif
}

void synchronize(const Exec& exec)
{
  if (exec.backend != Backend::cuda) return;
#if defined(__CUDACC__)
  GCSPH_CUDA_CHECK(cudaDeviceSynchronize());
#else
  detail::throwNoCudaInThisUnit("synchronize");
#endif
}

namespace detail {
void throwNoCudaInThisUnit(const char* what)
{
  throw std::runtime_error(std::string(what) +
                           " with the cuda back-end was called from a translation unit not compiled by nvcc; "
                           "list the file under KERNEL_SOURCES in its CMakeLists.txt (or build with the `cuda` "
                           "preset)");
}
}  // namespace detail

}  // namespace gcsph::parallel
