#pragma once
// Test helpers: fill a host ParticleStore with values that differ per particle and per
// field, so that a wrong gather, a field mix-up or a lost precision shows.
#include "parallel/Macros.hpp"
#include "particles/ParticleStore.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace gcsph::test {

// The value of every field of particle `id` (the body-frame fields where the store has
// them), exactly representable in float (multiples of 1/4 below 2^20), so float and
// double stores compare exactly after conversions. Host and device (a kernel may fill).
template <class Real>
GCSPH_HD void fillParticle(typename particles::ParticleStore<Real>::View v, Index i, Index id)
{
  const Real s = Real(id);
  v.position[i] = Vec3<Real>{s + Real(0.25), Real(2) * s, Real(-3) * s};
  v.velocity[i] = Vec3<Real>{Real(0.5) * s, Real(-1) - s, Real(7)};
  v.rho[i] = Real(1000) + s;
  v.p[i] = Real(-2.75) * s;
  v.mass[i] = Real(0.125) + s;
  v.kind[i] = static_cast<particles::ParticleKind>(id % 4);
  v.normal[i] = Vec3<Real>{Real(0), Real(id % 2), Real(1 - id % 2)};
  v.area[i] = Real(0.0625) * Real(id % 5);
  v.bodyId[i] = id % 3 - 1;
  if (v.bodyPosition.size() > 0) {
    v.bodyPosition[i] = Vec3<Real>{Real(-0.5) * s, Real(4), s + Real(0.75)};
    v.bodyNormal[i] = Vec3<Real>{Real(1 - id % 2), Real(0), Real(id % 2)};
  }
}

// A store of n filled particles, with a body frame (so that every field is exercised).
template <class Real>
particles::ParticleStore<Real> filledHostStore(Index n)
{
  particles::ParticleStore<Real> store(parallel::Backend::cpu, n);
  store.setBodyFrame(true);
  for (Index i = 0; i < n; ++i) fillParticle<Real>(store.view(), i, i);
  return store;
}

// Checks that particle i of `host` (a CPU store) holds the values of particle `id`, the
// body-frame fields too where `host` has them.
template <class Real>
void expectParticle(const particles::ParticleStore<Real>& host, Index i, Index id)
{
  particles::ParticleStore<Real> expected(parallel::Backend::cpu, 1);
  expected.setBodyFrame(host.hasBodyFrame());
  fillParticle<Real>(expected.view(), 0, id);
  const auto e = expected.cview();
  const auto v = host.cview();
  EXPECT_EQ(v.position[i], e.position[0]) << "particle " << i;
  EXPECT_EQ(v.velocity[i], e.velocity[0]) << "particle " << i;
  EXPECT_EQ(v.rho[i], e.rho[0]) << "particle " << i;
  EXPECT_EQ(v.p[i], e.p[0]) << "particle " << i;
  EXPECT_EQ(v.mass[i], e.mass[0]) << "particle " << i;
  EXPECT_EQ(v.kind[i], e.kind[0]) << "particle " << i;
  EXPECT_EQ(v.normal[i], e.normal[0]) << "particle " << i;
  EXPECT_EQ(v.area[i], e.area[0]) << "particle " << i;
  EXPECT_EQ(v.bodyId[i], e.bodyId[0]) << "particle " << i;
  if (host.hasBodyFrame()) {
    EXPECT_EQ(v.bodyPosition[i], e.bodyPosition[0]) << "particle " << i;
    EXPECT_EQ(v.bodyNormal[i], e.bodyNormal[0]) << "particle " << i;
  }
}

}  // namespace gcsph::test
