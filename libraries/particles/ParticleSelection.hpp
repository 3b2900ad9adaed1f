#pragma once
// Host-side assembly of particle stores for the tools (gcsphFillFluid, cloud reading):
// particles picked from a store, and stores joined one after the other. Host memory only
// (the CPU back-end's stores); kernels never need this.
#include "particles/ParticleStore.hpp"

#include <initializer_list>
#include <stdexcept>
#include <vector>

namespace gcsph::particles {

namespace detail {
// Particle i of src to particle k of dst, every field; the body frame where both have one.
template <class Real>
void copyParticle(typename ParticleStore<Real>::View dst, Index k, typename ParticleStore<Real>::ConstView src,
                  Index i)
{
  dst.position[k] = src.position[i];
  dst.velocity[k] = src.velocity[i];
  dst.rho[k] = src.rho[i];
  dst.p[k] = src.p[i];
  dst.mass[k] = src.mass[i];
  dst.kind[k] = src.kind[i];
  dst.normal[k] = src.normal[i];
  dst.area[k] = src.area[i];
  dst.bodyId[k] = src.bodyId[i];
  if (dst.bodyPosition.size() > 0 && src.bodyPosition.size() > 0) {
    dst.bodyPosition[k] = src.bodyPosition[i];
    dst.bodyNormal[k] = src.bodyNormal[i];
  }
}

template <class Real>
void requireHost(const ParticleStore<Real>& s)
{
  if (s.space() != parallel::Backend::cpu)
    throw std::invalid_argument("particle selection works on host (cpu) stores only");
}
}  // namespace detail

// The particles `indices` of `store`, in that order (with its body frame, if any).
template <class Real>
ParticleStore<Real> selectParticles(const ParticleStore<Real>& store, const std::vector<Index>& indices)
{
  detail::requireHost(store);
  ParticleStore<Real> out(parallel::Backend::cpu, static_cast<Index>(indices.size()));
  out.setBodyFrame(store.hasBodyFrame());
  const auto src = store.cview();
  const auto dst = out.view();
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (indices[k] < 0 || indices[k] >= src.n)
      throw std::invalid_argument("selectParticles: index " + std::to_string(indices[k]) + " of a store of " +
                                  std::to_string(src.n));
    detail::copyParticle<Real>(dst, static_cast<Index>(k), src, indices[k]);
  }
  return out;
}

// The particles of `parts`, one store after the other. The result has a body frame when
// any part has one (particles of the other parts then get X = N = 0).
template <class Real>
ParticleStore<Real> concatenate(std::initializer_list<const ParticleStore<Real>*> parts)
{
  Index n = 0;
  bool bodyFrame = false;
  for (const auto* p : parts) {
    detail::requireHost(*p);
    n += p->size();
    bodyFrame = bodyFrame || p->hasBodyFrame();
  }
  ParticleStore<Real> out(parallel::Backend::cpu, n);
  out.setBodyFrame(bodyFrame);  // zeroed
  const auto dst = out.view();
  Index k = 0;
  for (const auto* p : parts) {
    const auto src = p->cview();
    for (Index i = 0; i < src.n; ++i, ++k) detail::copyParticle<Real>(dst, k, src, i);
  }
  return out;
}

}  // namespace gcsph::particles
