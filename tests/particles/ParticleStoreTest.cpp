#include "particles/ParticleStore.hpp"

#include "particles/ParticleSelection.hpp"

#include "common/Backends.hpp"
#include "ParticleFill.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

namespace gcsph::particles {
namespace {

using parallel::Backend;
using parallel::DeviceArray;
using parallel::Exec;

class ParticleStoreTest : public ::testing::TestWithParam<Backend> {
protected:
  void SetUp() override { GCSPH_SKIP_IF_UNAVAILABLE(GetParam()); }
  Backend space() const { return GetParam(); }
  Exec exec() const { return Exec{GetParam()}; }
};

template <class Real>
void expectAllFieldsSized(const ParticleStore<Real>& s, Index n)
{
  EXPECT_EQ(s.size(), n);
  EXPECT_EQ(s.position().size(), n);
  EXPECT_EQ(s.velocity().size(), n);
  EXPECT_EQ(s.rho().size(), n);
  EXPECT_EQ(s.p().size(), n);
  EXPECT_EQ(s.mass().size(), n);
  EXPECT_EQ(s.kind().size(), n);
  EXPECT_EQ(s.normal().size(), n);
  EXPECT_EQ(s.area().size(), n);
  EXPECT_EQ(s.bodyId().size(), n);
  EXPECT_EQ(s.bodyPosition().size(), s.hasBodyFrame() ? n : 0);
  EXPECT_EQ(s.bodyNormal().size(), s.hasBodyFrame() ? n : 0);
  EXPECT_EQ(s.view().bodyPosition.size(), s.hasBodyFrame() ? n : 0);
  EXPECT_EQ(s.view().n, n);
}

template <class Real>
void resizeKeepsLeadingParticles(Backend space)
{
  ParticleStore<Real> s(test::filledHostStore<Real>(10), space);
  EXPECT_EQ(s.space(), space);
  expectAllFieldsSized(s, 10);
  s.resize(25);
  expectAllFieldsSized(s, 25);
  s.resize(4);
  expectAllFieldsSized(s, 4);
  const ParticleStore<Real> host(s, Backend::cpu);
  for (Index i = 0; i < 4; ++i) test::expectParticle(host, i, i);
  EXPECT_THROW(s.resize(-1), std::invalid_argument);
  s.resize(0);
  EXPECT_TRUE(s.empty());
}

TEST_P(ParticleStoreTest, ResizeKeepsLeadingParticles)
{
  resizeKeepsLeadingParticles<float>(space());
  resizeKeepsLeadingParticles<double>(space());
}

template <class Real>
void copiesBetweenSpaces(Backend space)
{
  const auto host = test::filledHostStore<Real>(100);
  const ParticleStore<Real> there(host, space);  // cpu -> space
  EXPECT_EQ(there.space(), space);
  const ParticleStore<Real> again(there, space);  // space -> space
  ParticleStore<Real> back(Backend::cpu, 3);
  back.assign(again);  // space -> cpu, resizing
  EXPECT_EQ(back.space(), Backend::cpu);
  expectAllFieldsSized(back, 100);
  for (Index i = 0; i < 100; ++i) test::expectParticle(back, i, i);
}

TEST_P(ParticleStoreTest, CopiesBetweenMemorySpaces)
{
  copiesBetweenSpaces<float>(space());
  copiesBetweenSpaces<double>(space());
}

template <class Real>
void reorderGathersEveryField(const Exec& exec)
{
  const Index n = 1000;
  ParticleStore<Real> s(test::filledHostStore<Real>(n), exec.backend);

  std::vector<Index> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 rng(12345);
  std::shuffle(perm.begin(), perm.end(), rng);
  s.reorder(exec, DeviceArray<Index>(exec.backend, perm));
  parallel::synchronize(exec);
  expectAllFieldsSized(s, n);
  {
    const ParticleStore<Real> host(s, Backend::cpu);
    for (Index i = 0; i < n; ++i) test::expectParticle(host, i, perm[std::size_t(i)]);
  }

  // The inverse permutation, given as a span of an array the store does not own (as
  // NeighbourSearch::sort returns it), restores the original order (scratch reused).
  std::vector<Index> inverse(n);
  for (Index i = 0; i < n; ++i) inverse[std::size_t(perm[std::size_t(i)])] = i;
  const DeviceArray<Index> inverseArray(exec.backend, inverse);
  s.reorder(exec, inverseArray.cview());
  const ParticleStore<Real> host(s, Backend::cpu);
  for (Index i = 0; i < n; ++i) test::expectParticle(host, i, i);
}

TEST_P(ParticleStoreTest, ReorderGathersEveryField)
{
  reorderGathersEveryField<float>(exec());
  reorderGathersEveryField<double>(exec());
}

TEST_P(ParticleStoreTest, ReorderOfAnEmptyStore)
{
  ParticleStore<double> s(space(), 0);
  s.reorder(exec(), DeviceArray<Index>(space(), 0));
  EXPECT_EQ(s.size(), 0);
}

TEST_P(ParticleStoreTest, ReorderRejectsAWrongSizedPermutation)
{
  ParticleStore<float> s(test::filledHostStore<float>(5), space());
  EXPECT_THROW(s.reorder(exec(), DeviceArray<Index>(space(), std::vector<Index>{0, 1, 2})), std::invalid_argument);
  // Nothing moved.
  const ParticleStore<float> host(s, Backend::cpu);
  for (Index i = 0; i < 5; ++i) test::expectParticle(host, i, i);
}

TEST(ParticleStore, ReorderRejectsAnotherMemorySpace)
{
  ParticleStore<double> s(test::filledHostStore<double>(3), Backend::cpu);
  try {
    s.reorder(Exec::cuda(), DeviceArray<Index>(Backend::cpu, std::vector<Index>{2, 1, 0}));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "ParticleStore::reorder: the store lives in cpu memory, the permutation in cpu memory, and the "
                 "kernel would run on cuda; all three must match");
  }
}

TEST(ParticleStore, ViewSpansPointIntoTheArrays)
{
  ParticleStore<float> s(Backend::cpu, 7);
  const auto v = s.view();
  EXPECT_EQ(v.position.data(), s.position().data());
  EXPECT_EQ(v.bodyId.data(), s.bodyId().data());
  EXPECT_EQ(v.kind.size(), 7);
  v.rho[6] = 998.0f;
  EXPECT_EQ(s.rho().toHost()[6], 998.0f);
}

// A fluid-only store carries no body-frame fields: length 0 through resize, copies and
// reorder; switched on they are zero, follow resize, and switched off they are released.
TEST_P(ParticleStoreTest, BodyFrameFieldsExistOnlyWhenSwitchedOn)
{
  ParticleStore<double> s(space(), 6);
  EXPECT_FALSE(s.hasBodyFrame());
  expectAllFieldsSized(s, 6);
  s.resize(9);
  expectAllFieldsSized(s, 9);
  std::vector<Index> perm{8, 7, 6, 5, 4, 3, 2, 1, 0};
  s.reorder(exec(), DeviceArray<Index>(space(), perm));
  parallel::synchronize(exec());
  expectAllFieldsSized(s, 9);
  const ParticleStore<double> copy(s, space());
  EXPECT_FALSE(copy.hasBodyFrame());
  expectAllFieldsSized(copy, 9);

  s.setBodyFrame(true);
  expectAllFieldsSized(s, 9);
  for (const auto& x : s.bodyPosition().toHost()) EXPECT_EQ(x, (Vec3<double>{}));
  for (const auto& x : s.bodyNormal().toHost()) EXPECT_EQ(x, (Vec3<double>{}));
  s.resize(12);
  expectAllFieldsSized(s, 12);
  ParticleStore<double> other(Backend::cpu, 2);
  other.assign(s);  // the flag travels with the data
  EXPECT_TRUE(other.hasBodyFrame());
  expectAllFieldsSized(other, 12);
  s.setBodyFrame(false);
  expectAllFieldsSized(s, 12);
  other.assign(s);
  EXPECT_FALSE(other.hasBodyFrame());
  expectAllFieldsSized(other, 12);
}

TEST(ParticleSelection, SelectAndConcatenateKeepEveryField)
{
  const auto filled = test::filledHostStore<double>(10);  // with a body frame
  const auto picked = selectParticles(filled, {7, 2, 2});
  ASSERT_EQ(picked.size(), 3);
  EXPECT_TRUE(picked.hasBodyFrame());
  test::expectParticle(picked, 0, 7);
  test::expectParticle(picked, 1, 2);
  test::expectParticle(picked, 2, 2);
  EXPECT_THROW(selectParticles(filled, {10}), std::invalid_argument);

  ParticleStore<double> plain(filled, Backend::cpu);
  plain.setBodyFrame(false);
  const auto joined = concatenate<double>({&plain, &picked});
  ASSERT_EQ(joined.size(), 13);
  ASSERT_TRUE(joined.hasBodyFrame());
  for (Index i = 0; i < 10; ++i) {
    EXPECT_EQ(joined.cview().position[i], filled.cview().position[i]);
    EXPECT_EQ(joined.cview().bodyPosition[i], (Vec3<double>{}));  // the part without a body frame
  }
  test::expectParticle(joined, 10, 7);
  EXPECT_FALSE(concatenate<double>({&plain, &plain}).hasBodyFrame());
}

INSTANTIATE_TEST_SUITE_P(Backends, ParticleStoreTest, ::testing::ValuesIn(test::allBackends()),
                         test::backendParamName);

}  // namespace
}  // namespace gcsph::particles
