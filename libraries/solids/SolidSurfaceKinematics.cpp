// The launchers of SolidSurfaceKinematics.hpp (a kernel source: nvcc compiles it with CUDA on).
#include "solids/SolidSurfaceKinematics.hpp"

#include "core/Error.hpp"
#include "parallel/DeviceMemory.hpp"
#include "parallel/ParallelFor.hpp"
#include "parallel/Reduce.hpp"
#include "parallel/Workspace.hpp"

#include <stdexcept>
#include <string>

namespace gcsph::solids {

namespace {

void needSize(Index got, Index n, const char* what)
{
  if (got != n)
    throw std::invalid_argument(std::string("solidSurfaceKinematics: ") + what + " has " + std::to_string(got) +
                                " entries for " + std::to_string(n) + " particles");
}

// 1 where the particle's bodyId does not fit its kind.
struct BadBodyId {
  parallel::Span<const particles::ParticleKind> kind;
  parallel::Span<const std::int32_t> bodyId;
  Index bodyCount;
  GCSPH_HD bool operator()(Index i) const
  {
    const std::int32_t b = bodyId[i];
    return kind[i] == particles::ParticleKind::solidSurface ? (b < 0 || b >= bodyCount) : b != -1;
  }
};
struct CountBad {
  BadBodyId bad;
  GCSPH_HD Index operator()(Index i) const { return bad(i) ? 1 : 0; }
};
struct FirstBad {
  BadBodyId bad;
  Index n;
  GCSPH_HD Index operator()(Index i) const { return bad(i) ? i : n; }
};

}  // namespace

template <class Real>
void solidSurfaceKinematics(const parallel::Exec& exec, Index n, parallel::Span<const BodyKinematics<Real>> bodies,
                            const SolidSurfaceInputs<Real>& in, const SolidSurfaceOutputs<Real>& out,
                            const sph::PeriodicBox<Real>& box)
{
  needSize(in.kind.size(), n, "kind");
  needSize(in.bodyId.size(), n, "bodyId");
  needSize(in.bodyPosition.size(), n, "bodyPosition");
  needSize(in.bodyNormal.size(), n, "bodyNormal");
  needSize(out.position.size(), n, "position");
  needSize(out.normal.size(), n, "normal");
  needSize(out.velocity.size(), n, "velocity");
  needSize(out.acceleration.size(), n, "acceleration");
  parallel::parallelFor(exec, n, SolidSurfaceKinematics<Real>{bodies, in, out, box});
}

void checkBodyIds(const parallel::Exec& exec, parallel::Span<const particles::ParticleKind> kind,
                  parallel::Span<const std::int32_t> bodyId, Index bodyCount)
{
  const Index n = kind.size();
  if (bodyId.size() != n)
    throw std::invalid_argument("checkBodyIds: " + std::to_string(bodyId.size()) + " bodyIds for " +
                                std::to_string(n) + " kinds");
  parallel::Workspace ws(exec.backend);
  const BadBodyId bad{kind, bodyId, bodyCount};
  const Index count = parallel::reduceSum<Index>(exec, n, CountBad{bad}, ws);
  if (count == 0)
    return;
  const Index first = parallel::reduceMin<Index>(exec, n, FirstBad{bad, n}, ws);
  std::int32_t id = 0;
  particles::ParticleKind k{};
  parallel::copyBytes(parallel::Backend::cpu, &id, exec.backend, bodyId.data() + first, sizeof id);
  parallel::copyBytes(parallel::Backend::cpu, &k, exec.backend, kind.data() + first, sizeof k);
  throw core::Error(std::to_string(count) + " particle(s) have a bodyId that does not fit their kind (a solidSurface " +
                    "particle needs one of the " + std::to_string(bodyCount) + " bodies, 0.." +
                    std::to_string(bodyCount - 1) + "; any other particle -1): the first is particle " +
                    std::to_string(first) + (k == particles::ParticleKind::solidSurface ? " (solidSurface)" : " (not solidSurface)") +
                    " with bodyId " + std::to_string(id));
}

template void solidSurfaceKinematics<float>(const parallel::Exec&, Index, parallel::Span<const BodyKinematics<float>>,
                                            const SolidSurfaceInputs<float>&, const SolidSurfaceOutputs<float>&,
                                            const sph::PeriodicBox<float>&);
template void solidSurfaceKinematics<double>(const parallel::Exec&, Index, parallel::Span<const BodyKinematics<double>>,
                                             const SolidSurfaceInputs<double>&, const SolidSurfaceOutputs<double>&,
                                             const sph::PeriodicBox<double>&);

}  // namespace gcsph::solids
