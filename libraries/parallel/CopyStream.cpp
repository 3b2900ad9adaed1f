// Compiled by nvcc when the CUDA back-end is built (KERNEL_SOURCES), else by the C++
// compiler, in which case a CUDA copy stream reports that the back-end is not built.
#include "parallel/CopyStream.hpp"

#include "parallel/DeviceMemory.hpp"

#include <stdexcept>
#include <string>

#if defined(__CUDACC__)
#include "parallel/CudaCheck.hpp"
#endif

namespace gcsph::parallel {

namespace {
#if !defined(__CUDACC__)
[[noreturn]] void throwNotBuilt()
{
  throw std::runtime_error(
      "copy stream: the CUDA back-end is not built into this gcsph (configure with the `cuda` preset on a machine "
      "with nvcc), use -backend cpu");
}
#endif
}  // namespace

CopyStream::CopyStream(Backend space) : space_(space)
{
  if (space_ == Backend::cpu) return;
#if defined(__CUDACC__)
  cudaStream_t s = nullptr;
  GCSPH_CUDA_CHECK(cudaStreamCreateWithFlags(&s, cudaStreamNonBlocking));
  cudaEvent_t e = nullptr;
  const cudaError_t err = cudaEventCreateWithFlags(&e, cudaEventDisableTiming);
  if (err != cudaSuccess) {
    cudaStreamDestroy(s);
    GCSPH_CUDA_CHECK(err);
  }
  stream_ = s;
  event_ = e;
#else
  throwNotBuilt();
#endif
}

CopyStream::~CopyStream()
{
#if defined(__CUDACC__)
  if (stream_ != nullptr) {
    cudaStreamSynchronize(static_cast<cudaStream_t>(stream_));  // no copy outlives its buffers' owner
    cudaStreamDestroy(static_cast<cudaStream_t>(stream_));
  }
  if (event_ != nullptr) cudaEventDestroy(static_cast<cudaEvent_t>(event_));
#endif
}

void CopyStream::follow()
{
  if (space_ == Backend::cpu) return;  // CPU copies are done when queued
#if defined(__CUDACC__)
  GCSPH_CUDA_CHECK(cudaEventRecord(static_cast<cudaEvent_t>(event_), cudaStreamLegacy));
  GCSPH_CUDA_CHECK(cudaStreamWaitEvent(static_cast<cudaStream_t>(stream_), static_cast<cudaEvent_t>(event_), 0));
#endif
}

void CopyStream::copy(Backend dstSpace, void* dst, Backend srcSpace, const void* src, std::size_t bytes)
{
  if (bytes == 0) return;
  if (dstSpace == Backend::cpu && srcSpace == Backend::cpu) {
    copyBytes(dstSpace, dst, srcSpace, src, bytes);
    return;
  }
  if (space_ == Backend::cpu)
    throw std::invalid_argument("CopyStream::copy: a CPU copy stream cannot copy " + std::string(backendName(srcSpace)) +
                                " to " + std::string(backendName(dstSpace)) + " memory; make the stream on that back-end");
#if defined(__CUDACC__)
  const cudaMemcpyKind kind = dstSpace == Backend::cpu   ? cudaMemcpyDeviceToHost
                              : srcSpace == Backend::cpu ? cudaMemcpyHostToDevice
                                                         : cudaMemcpyDeviceToDevice;
  GCSPH_CUDA_CHECK(cudaMemcpyAsync(dst, src, bytes, kind, static_cast<cudaStream_t>(stream_)));
#endif
}

void CopyStream::synchronize()
{
  if (space_ == Backend::cpu) return;
#if defined(__CUDACC__)
  GCSPH_CUDA_CHECK(cudaStreamSynchronize(static_cast<cudaStream_t>(stream_)));
#endif
}

}  // namespace gcsph::parallel
