// HostMirror (the host copy of a write, issue 7) on every back-end: the copy holds the
// store as it was at capture(), although the kernels queued after it change the store
// while the copy to the host runs on the second stream (CUDA). A kernel source (compiled by
// nvcc with CUDA on), so that a slow kernel can be running when capture() is called: a
// capture that did not wait for it (no follow()), or a copy taken from the live store
// instead of the snapshot, shows as wrong values.
#include "particles/HostMirror.hpp"

#include "common/Backends.hpp"
#include "parallel/Macros.hpp"
#include "parallel/ParallelFor.hpp"
#include "ParticleFill.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

namespace gcsph::particles {
namespace {

using parallel::Backend;

// Particle i takes the values of particle i + shift (ParticleFill.hpp), after a chain of
// `work` dependent operations that converges to exactly 2 (so the values are exact): on
// the GPU a kernel that runs for tens of milliseconds.
template <class Real>
struct Relabel {
  typename ParticleStore<Real>::View v;
  Index shift;
  int work;

  GCSPH_HD void operator()(Index i) const
  {
    Real acc = 0;
    for (int k = 0; k < work; ++k) acc = acc * Real(0.5) + Real(1);
    test::fillParticle<Real>(v, i, i + shift + static_cast<Index>(acc - Real(2)));
  }
};

template <class Real>
void relabel(Backend space, ParticleStore<Real>& store, Index shift, bool slow)
{
  // At least 64 steps (double's 53 bits, converged), many more on a device.
  const int work = slow && space == Backend::cuda ? 20'000'000 : 64;
  parallel::parallelFor(parallel::Exec{space}, store.size(), Relabel<Real>{store.view(), shift, work});
}

// The first particle of `host` whose fields differ from those of particle i + shift, or -1.
template <class Real>
Index firstMismatch(const ParticleStore<Real>& host, Index shift)
{
  ParticleStore<Real> expected(Backend::cpu, host.size());
  expected.setBodyFrame(host.hasBodyFrame());
  for (Index i = 0; i < host.size(); ++i) test::fillParticle<Real>(expected.view(), i, i + shift);
  const auto a = host.cview();
  const auto e = expected.cview();
  for (Index i = 0; i < host.size(); ++i)
    if (!(a.position[i] == e.position[i]) || !(a.velocity[i] == e.velocity[i]) || a.rho[i] != e.rho[i] ||
        a.p[i] != e.p[i] || a.mass[i] != e.mass[i] || a.kind[i] != e.kind[i] || !(a.normal[i] == e.normal[i]) ||
        a.area[i] != e.area[i] || a.bodyId[i] != e.bodyId[i] || !(a.bodyPosition[i] == e.bodyPosition[i]) ||
        !(a.bodyNormal[i] == e.bodyNormal[i]))
      return i;
  return -1;
}

class HostMirrorTest : public ::testing::TestWithParam<Backend> {
protected:
  void SetUp() override { GCSPH_SKIP_IF_UNAVAILABLE(GetParam()); }
};

template <class Real>
void holdsTheStateAtCapture(Backend space)
{
  const Index n = 1 << 17;  // ~10 MB of fields: a copy to the host that takes a while
  ParticleStore<Real> store(test::filledHostStore<Real>(n), space);
  HostMirror<Real> mirror(store);  // the state of ids i
  EXPECT_EQ(firstMismatch(mirror.host(), 0), -1) << "the first capture, at construction";

  relabel(space, store, 1000, /*slow=*/true);  // still running on a device at the capture
  mirror.capture(store);                       // must see it finished
  relabel(space, store, 2000, /*slow=*/false); // queued behind the capture, runs during the copy
  const ParticleStore<Real>& host = mirror.host();
  EXPECT_EQ(host.space(), Backend::cpu);
  EXPECT_EQ(host.size(), n);
  EXPECT_TRUE(host.hasBodyFrame());
  EXPECT_EQ(firstMismatch(host, 1000), -1) << "the copy is not the state at capture()";
  EXPECT_EQ(&mirror.host(), &host) << "host() again returns the same copy";

  // The store did go on (the later kernel was not lost), and a second capture reuses the
  // buffers and sees it.
  EXPECT_EQ(firstMismatch(ParticleStore<Real>(store, Backend::cpu), 2000), -1);
  const auto* before = host.position().data();
  mirror.capture(store);
  EXPECT_EQ(firstMismatch(mirror.host(), 2000), -1);
  EXPECT_EQ(mirror.host().position().data(), before) << "a capture allocated a new host copy";
}

TEST_P(HostMirrorTest, HoldsTheStateAtCaptureWhileLaterKernelsRun)
{
  holdsTheStateAtCapture<float>(GetParam());
  holdsTheStateAtCapture<double>(GetParam());
}

// The copy stream on its own: a device-to-device copy queued after follow() sees the
// kernel queued before it, and a CPU stream refuses device memory with a clear message.
TEST_P(HostMirrorTest, CopyStreamFollowsTheDefaultStream)
{
  const Backend space = GetParam();
  ParticleStore<float> a(test::filledHostStore<float>(1 << 16), space);
  ParticleStore<float> b(a, space);
  parallel::CopyStream stream(space);
  relabel(space, a, 7, /*slow=*/true);
  stream.follow();
  b.assign(a, stream);
  stream.synchronize();
  EXPECT_EQ(firstMismatch(ParticleStore<float>(b, Backend::cpu), 7), -1);
  if (space == Backend::cpu) return;
  parallel::CopyStream cpuStream(Backend::cpu);
  ParticleStore<float> host(Backend::cpu);
  try {
    host.assign(a, cpuStream);
    ADD_FAILURE() << "a CPU copy stream copied device memory";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("make the stream on that back-end"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, HostMirrorTest, ::testing::ValuesIn(test::allBackends()), test::backendParamName);

}  // namespace
}  // namespace gcsph::particles
