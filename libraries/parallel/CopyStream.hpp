#pragma once
// CopyStream: a second queue for copies that overlap the kernels of the default stream
// (issue 7: "writes overlap compute: copy on a second stream, write on a host thread").
// On CUDA it owns a non-blocking stream (no implicit ordering with the default stream,
// where every kernel of gcsph runs) and an event; on the CPU back-end a copy is a memmove
// done at once. Non-template, implemented in CopyStream.cpp (a kernel source), so that
// host-only translation units use it without CUDA headers.
//
// Order: a copy queued here runs after the work that was queued on the default stream
// before the last follow(), and in parallel with what is queued there after it. The
// caller keeps the copy's source unchanged until synchronize() returns (gcsph copies from a
// snapshot, particles/HostMirror.hpp).
#include "parallel/Backend.hpp"

#include <cstddef>

namespace gcsph::parallel {

class CopyStream {
public:
  explicit CopyStream(Backend space);
  ~CopyStream();
  CopyStream(const CopyStream&) = delete;
  CopyStream& operator=(const CopyStream&) = delete;

  Backend space() const { return space_; }

  // The copies queued after this call wait for everything queued so far on the default
  // stream (an event recorded there, waited on here); the host does not wait. Call it on
  // the thread that queues the kernels, right after the work the copies must see.
  void follow();
  // Queues a copy of `bytes` bytes (the spaces as for copyBytes). On CUDA the call returns
  // at once for device-to-device copies and once the data is there for a pageable host
  // destination (the kernels on the default stream go on meanwhile); on the CPU a memmove.
  void copy(Backend dstSpace, void* dst, Backend srcSpace, const void* src, std::size_t bytes);
  // Waits until every copy queued here has finished; throws on a CUDA error.
  void synchronize();

private:
  Backend space_;
  void* stream_ = nullptr;  // cudaStream_t on CUDA
  void* event_ = nullptr;   // cudaEvent_t on CUDA: the point of the default stream followed
};

}  // namespace gcsph::parallel
