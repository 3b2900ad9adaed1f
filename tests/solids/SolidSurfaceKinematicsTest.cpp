// SolidSurfaceKinematics.hpp on every back-end (CUDA cases compare with the CPU on the same
// input, skip without a device): x = x_b + R X, n = R N, u = v + w x r (33) and
// du/dt = a + alpha x r + w x (w x r) against Eigen on the host for two turned, moving
// bodies; other particles keep position, normal and velocity and get a zero acceleration;
// positions wrap on periodic axes while u and du/dt do not see the wrap; float agrees with
// double; checkBodyIds names the first bad particle; a table upload reuses its memory; the
// kinematics are those of the integrated body (the particle's displacement over a step is
// the integral of its velocity).
#include "common/Backends.hpp"
#include "core/Error.hpp"
#include "parallel/DeviceArray.hpp"
#include "solids/BodyKinematicsTable.hpp"
#include "solids/RigidBodyMotion.hpp"
#include "solids/SolidSurfaceKinematics.hpp"

#include <gtest/gtest.h>
#include <random>
#include <vector>

using namespace gcsph;
using particles::ParticleKind;
using Eigen::Vector3d;

namespace {

class SolidSurfaceKinematicsTest : public ::testing::TestWithParam<parallel::Backend> {
protected:
  void SetUp() override { GCSPH_SKIP_IF_UNAVAILABLE(GetParam()); }
};

Vector3d eig(const Vec3d& v)
{
  return Vector3d(v.x, v.y, v.z);
}
template <class Real> Vec3<Real> vec(const Vector3d& v)
{
  return Vec3<Real>{static_cast<Real>(v.x()), static_cast<Real>(v.y()), static_cast<Real>(v.z())};
}

std::vector<solids::BodyStage> twoBodies()
{
  std::vector<solids::BodyStage> s(2);
  s[0].state.position = Vector3d(0.2, 0.5, -0.1);
  s[0].state.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()));
  s[0].state.velocity = Vector3d(1, -2, 0.5);
  s[0].state.angularVelocity = Vector3d(0.3, -4, 2);
  s[0].acceleration = {Vector3d(-1, 0.5, 3), Vector3d(10, 0, -5)};
  s[1].state.position = Vector3d(-1, 0, 2);
  s[1].state.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-2.0, Vector3d(0, 1, 0)));
  s[1].state.velocity = Vector3d(0, 0, -1);
  s[1].state.angularVelocity = Vector3d(0, 5, 0);
  s[1].acceleration = {Vector3d(0, -9.81, 0), Vector3d(1, 1, 1)};
  return s;
}

// Particles of every kind, solidSurface ones of both bodies, interleaved (as a cell sort leaves them).
struct Cloud {
  std::vector<ParticleKind> kind;
  std::vector<std::int32_t> bodyId;
  std::vector<Vec3d> bodyPosition, bodyNormal, position, normal, velocity;
};

Cloud cloud(int n)
{
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  Cloud c;
  for (int i = 0; i < n; ++i) {
    const int k = i % 5;
    const ParticleKind kind = k < 3 ? ParticleKind::solidSurface : (k == 3 ? ParticleKind::fluid : ParticleKind::wall);
    c.kind.push_back(kind);
    c.bodyId.push_back(kind == ParticleKind::solidSurface ? (k % 2) : -1);
    const Vector3d n = Vector3d(u(rng), u(rng), u(rng)).normalized();
    c.bodyPosition.push_back(Vec3d{0.3 * n.x(), 0.3 * n.y(), 0.3 * n.z()});
    c.bodyNormal.push_back(Vec3d{n.x(), n.y(), n.z()});
    c.position.push_back(Vec3d{u(rng), u(rng), u(rng)});
    c.normal.push_back(Vec3d{0, 0, 1});
    c.velocity.push_back(Vec3d{7, 8, 9});
  }
  return c;
}

template <class Real> struct Result {
  std::vector<Vec3<Real>> position, normal, velocity, acceleration;
};

template <class Real>
Result<Real> run(parallel::Backend b, const Cloud& c, const std::vector<solids::BodyStage>& stages,
                 const sph::PeriodicBox<Real>& box = {})
{
  const parallel::Exec exec{b};
  const auto conv = [](const std::vector<Vec3d>& v) {
    std::vector<Vec3<Real>> r;
    for (const Vec3d& x : v)
      r.push_back(x.cast<Real>());
    return r;
  };
  const parallel::DeviceArray<ParticleKind> kind(b, c.kind);
  const parallel::DeviceArray<std::int32_t> id(b, c.bodyId);
  const parallel::DeviceArray<Vec3<Real>> bx(b, conv(c.bodyPosition)), bn(b, conv(c.bodyNormal));
  parallel::DeviceArray<Vec3<Real>> x(b, conv(c.position)), n(b, conv(c.normal)), u(b, conv(c.velocity));
  parallel::DeviceArray<Vec3<Real>> a(b, std::vector<Vec3<Real>>(c.kind.size(), Vec3<Real>{5, 5, 5}));
  solids::BodyKinematicsTable<Real> table(b);
  table.upload(stages);
  const Index np = static_cast<Index>(c.kind.size());
  solids::solidSurfaceKinematics<Real>(exec, np, table.view(), {kind.cview(), id.cview(), bx.cview(), bn.cview()},
                                       {x.view(), n.view(), u.view(), a.view()}, box);
  return {x.toHost(), n.toHost(), u.toHost(), a.toHost()};
}

void expectNear(const Vector3d& got, const Vector3d& want, double tol, const char* what, std::size_t i)
{
  EXPECT_LT((got - want).norm(), tol * (1 + want.norm())) << what << " of particle " << i;
}

}  // namespace

TEST_P(SolidSurfaceKinematicsTest, SurfaceParticlesFollowTheirBody)
{
  const Cloud c = cloud(200);
  const auto stages = twoBodies();
  const Result<double> r = run<double>(GetParam(), c, stages);
  for (std::size_t i = 0; i < c.kind.size(); ++i) {
    if (c.kind[i] != ParticleKind::solidSurface) {
      EXPECT_EQ(r.position[i], c.position[i]) << i;
      EXPECT_EQ(r.normal[i], c.normal[i]) << i;
      EXPECT_EQ(r.velocity[i], c.velocity[i]) << i;
      EXPECT_EQ(r.acceleration[i], (Vec3d{0, 0, 0})) << "a wall or fluid particle's (du/dt) of (25): " << i;
      continue;
    }
    const solids::BodyStage& s = stages[static_cast<std::size_t>(c.bodyId[i])];
    const Eigen::Matrix3d rot = s.state.orientation.toRotationMatrix();
    const Vector3d rr = rot * eig(c.bodyPosition[i]);
    const Vector3d w = s.state.angularVelocity;
    expectNear(eig(r.position[i]), s.state.position + rr, 1e-15, "position", i);
    expectNear(eig(r.normal[i]), rot * eig(c.bodyNormal[i]), 1e-15, "normal", i);
    EXPECT_NEAR(norm(r.normal[i]), 1.0, 1e-15);
    expectNear(eig(r.velocity[i]), s.state.velocity + w.cross(rr), 1e-15, "velocity (33)", i);
    expectNear(eig(r.acceleration[i]), s.acceleration.linear + s.acceleration.angular.cross(rr) + w.cross(w.cross(rr)),
               1e-14, "acceleration", i);
    // u is rigid: no stretching along the lever arm.
    EXPECT_NEAR((eig(r.velocity[i]) - s.state.velocity).dot(rr), 0.0, 1e-14);
  }
  if (GetParam() != parallel::Backend::cpu) {
    const Result<double> cpu = run<double>(parallel::Backend::cpu, c, stages);
    for (std::size_t i = 0; i < c.kind.size(); ++i) {
      expectNear(eig(r.position[i]), eig(cpu.position[i]), 1e-15, "cuda vs cpu position", i);
      expectNear(eig(r.velocity[i]), eig(cpu.velocity[i]), 1e-15, "cuda vs cpu velocity", i);
      expectNear(eig(r.acceleration[i]), eig(cpu.acceleration[i]), 1e-14, "cuda vs cpu acceleration", i);
    }
  }
}

TEST_P(SolidSurfaceKinematicsTest, FloatAgreesWithDouble)
{
  const Cloud c = cloud(100);
  const auto stages = twoBodies();
  const Result<double> d = run<double>(GetParam(), c, stages);
  const Result<float> f = run<float>(GetParam(), c, stages);
  for (std::size_t i = 0; i < c.kind.size(); ++i) {
    expectNear(eig(f.position[i].cast<double>()), eig(d.position[i]), 1e-6, "float position", i);
    expectNear(eig(f.velocity[i].cast<double>()), eig(d.velocity[i]), 1e-6, "float velocity", i);
    expectNear(eig(f.acceleration[i].cast<double>()), eig(d.acceleration[i]), 1e-5, "float acceleration", i);
  }
}

TEST_P(SolidSurfaceKinematicsTest, PositionsWrapOnPeriodicAxesOnly)
{
  Cloud c = cloud(50);
  auto stages = twoBodies();
  sph::PeriodicBox<double> box;
  box.lower = Vec3d{-2, -2, -2};
  box.length = Vec3d{4, 4, 4};
  box.periodic[0] = true;
  const Result<double> plain = run<double>(GetParam(), c, stages, box);
  // The same bodies one period further along x: wrapped positions equal, u and du/dt too.
  for (auto& s : stages)
    s.state.position.x() += 4.0;
  const Result<double> shifted = run<double>(GetParam(), c, stages, box);
  for (std::size_t i = 0; i < c.kind.size(); ++i) {
    if (c.kind[i] != ParticleKind::solidSurface)
      continue;
    EXPECT_GE(shifted.position[i].x, -2.0);
    EXPECT_LT(shifted.position[i].x, 2.0);
    expectNear(eig(shifted.position[i]), eig(plain.position[i]), 1e-14, "wrapped position", i);
    expectNear(eig(shifted.velocity[i]), eig(plain.velocity[i]), 1e-15, "velocity", i);
    expectNear(eig(shifted.acceleration[i]), eig(plain.acceleration[i]), 1e-14, "acceleration", i);
  }
}

TEST_P(SolidSurfaceKinematicsTest, VelocityIsTheRateOfTheIntegratedPosition)
{
  // A free body spinning off its principal axes, one step: the particle's displacement
  // x(t+dt) - x(t) equals dt times the mean of its velocities (33) at both ends, to O(dt^3).
  solids::RigidBody body;
  body.name = "b";
  body.mass = 1;
  body.volume = 1;
  body.inertiaBody = Vector3d(1, 2, 3).asDiagonal();
  body.state.velocity = Vector3d(0.5, 0, 0);
  body.state.angularVelocity = Vector3d(1, 0.2, 0.6);
  Cloud c = cloud(20);
  const double dt = 1e-3;
  const solids::BodyStage start{body.state, {}};
  const solids::BodyStage p = solids::predictBody(body, {}, 0, dt);
  const solids::BodyStage end = solids::correctBody(body, p, {}, 0, dt);
  const Result<double> r0 = run<double>(GetParam(), c, {start});
  const Result<double> r1 = run<double>(GetParam(), c, {end});
  for (std::size_t i = 0; i < c.kind.size(); ++i) {
    if (c.kind[i] != ParticleKind::solidSurface || c.bodyId[i] != 0)
      continue;
    const Vector3d dx = eig(r1.position[i]) - eig(r0.position[i]);
    const Vector3d mean = 0.5 * dt * (eig(r0.velocity[i]) + eig(r1.velocity[i]));
    EXPECT_LT((dx - mean).norm(), 1e-9) << i;  // dt^3 |w|^3 |r| ~ 3e-10
  }
}

TEST_P(SolidSurfaceKinematicsTest, CheckBodyIdsNamesTheFirstBadParticle)
{
  const parallel::Backend b = GetParam();
  Cloud c = cloud(30);
  const auto check = [&](const Cloud& cl) {
    const parallel::DeviceArray<ParticleKind> kind(b, cl.kind);
    const parallel::DeviceArray<std::int32_t> id(b, cl.bodyId);
    solids::checkBodyIds(parallel::Exec{b}, kind.cview(), id.cview(), 2);
  };
  EXPECT_NO_THROW(check(c));
  c.bodyId[7] = 2;   // solidSurface (7 % 5 = 2) of a body that does not exist
  c.bodyId[13] = 0;  // a fluid particle (13 % 5 = 3) with a body
  try {
    check(c);
    FAIL() << "accepted bad body ids";
  } catch (const core::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("2 particle(s)"), std::string::npos) << m;
    EXPECT_NE(m.find("particle 7 (solidSurface) with bodyId 2"), std::string::npos) << m;
  }
  // The kernel leaves such a particle alone (acceleration 0).
  c.bodyId[13] = -1;
  const Result<double> r = run<double>(b, c, twoBodies());
  EXPECT_EQ(r.position[7], c.position[7]);
  EXPECT_EQ(r.acceleration[7], (Vec3d{0, 0, 0}));
}

TEST_P(SolidSurfaceKinematicsTest, UploadsReuseTheirMemory)
{
  solids::BodyKinematicsTable<double> table(GetParam());
  auto stages = twoBodies();
  table.upload(stages);
  const auto* data = table.view().data();
  for (int k = 0; k < 5; ++k) {
    stages[0].state.position.x() += 0.1;
    table.upload(stages);
    EXPECT_EQ(table.view().data(), data);
  }
  EXPECT_EQ(table.size(), 2);
  EXPECT_NEAR(table.host()[0].position.x, 0.7, 1e-15);
  std::vector<solids::RigidBody> bodies(2);
  EXPECT_THROW(table.upload(bodies, {solids::BodyAcceleration{}}), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Backends, SolidSurfaceKinematicsTest, ::testing::ValuesIn(test::allBackends()),
                         test::backendParamName);
