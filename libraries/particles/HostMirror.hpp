#pragma once
// HostMirror: a host copy of a particle store taken at a write time without stalling the
// time loop (issue 7: "writes overlap compute: copy on a second stream, write on a host
// thread"). capture() runs on the thread that queues the kernels, at the end of a step: on
// CUDA it queues a device-to-device copy of the store into a snapshot on the default stream
// (at ~3 TB/s, and the host does not wait) and makes the copy stream follow it; host(), on
// the write thread, copies the snapshot to host memory on the copy stream while the next
// steps run on the default stream, and returns the host copy. On the CPU back-end capture()
// takes the host copy itself (a memcpy: there is no second engine to overlap with).
//
// The snapshot and the host copy are allocated once, at construction, for the store's size
// (no allocation in the time loop); a capture reuses them. Contract: one capture at a
// time: capture again only once the previous capture's host() has returned and its
// reader is done with the copy (gcsphSolve waits for the previous write first).
#include "parallel/CopyStream.hpp"
#include "particles/ParticleStore.hpp"

namespace gcsph::particles {

template <class Real>
class HostMirror {
public:
  // Sizes the snapshot (on a device) and the host copy like `store`, and takes a first
  // capture of it.
  explicit HostMirror(const ParticleStore<Real>& store);

  // The store's state after all the work queued so far (see above).
  void capture(const ParticleStore<Real>& store);
  // Waits for the last capture to reach the host and returns it (a CPU store). Any thread.
  const ParticleStore<Real>& host();

private:
  parallel::Backend space_;
  ParticleStore<Real> snapshot_;  // device copy (empty on the CPU back-end)
  ParticleStore<Real> host_;
  parallel::CopyStream stream_;
  bool pending_ = false;  // a capture whose copy to the host host() has not taken yet
};

extern template class HostMirror<float>;
extern template class HostMirror<double>;

}  // namespace gcsph::particles
