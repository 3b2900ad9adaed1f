#include "particles/HostMirror.hpp"

namespace gcsph::particles {

template <class Real>
HostMirror<Real>::HostMirror(const ParticleStore<Real>& store)
    : space_(store.space()), snapshot_(store.space()), host_(parallel::Backend::cpu), stream_(store.space())
{
  if (space_ != parallel::Backend::cpu) snapshot_.assign(store);  // allocates the snapshot
  host_.assign(store);                                            // and the host copy
}

template <class Real>
void HostMirror<Real>::capture(const ParticleStore<Real>& store)
{
  if (space_ == parallel::Backend::cpu) {
    host_.assign(store);
    return;
  }
  snapshot_.assign(store);  // queued on the default stream, after the step's kernels
  stream_.follow();         // the copies to the host wait for it, not for later kernels
  pending_ = true;
}

template <class Real>
const ParticleStore<Real>& HostMirror<Real>::host()
{
  if (pending_) {
    host_.assign(snapshot_, stream_);
    stream_.synchronize();
    pending_ = false;
  }
  return host_;
}

template class HostMirror<float>;
template class HostMirror<double>;

}  // namespace gcsph::particles
