// HydrodynamicLoads / SurfaceTraction (31)-(32) on every back-end (CUDA cases compare with
// the CPU on the same input and skip without a device), on spheres sampled by
// geometry::Sphere::sampleSurface. Closed forms, by the divergence theorem over the sphere's
// volume V (centre c, radius R; the moment about r_cg = c - d):
// - hydrostatics, p = p0 + rho g.(x - x0) (for g = -g y: p = rho g (h - y)):
//   F_p = -int grad p dV = -rho g V (upward for g downward: Archimedes); about c the moment
//   int (x - c) x grad p dV = 0, so M_p = d x F_p;
// - a uniform velocity gradient G (here u = (gamma y, 0, 0)): the viscous stress
//   sigma = mu (G + G^T) is constant, so F_v = sigma int n dS = 0 and
//   M_v,i = eps_ijk sigma_kl int r_j n_l dS = V eps_ijk sigma_kj = 0 (sigma symmetric): the
//   rotation part of G never enters the traction. On the hemisphere y > c_y alone
//   F_v = mu gamma int (n_y, n_x, 0) dS = (mu gamma pi R^2, 0, 0), the other half the opposite;
//   with constant p the net pressure force is 0;
// - u = (y^2, 0, 0) (grad u_x = (0, 2y, 0), div u = 0): F_v = int div sigma dV = mu V lap u
//   = (2 mu V, 0, 0), and about c M_v = int (x - c) dV x div sigma + V eps sigma = 0, so
//   M_v = d x F_v.
// Also: two bodies get separate sums, particles of other kinds are ignored, float agrees
// with double, a bad bodyId is an error.
#include "common/Backends.hpp"
#include "core/Error.hpp"
#include "geometry/Sphere.hpp"
#include "parallel/DeviceArray.hpp"
#include "solids/HydrodynamicLoads.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <numeric>
#include <random>
#include <vector>

using namespace gcsph;
using particles::ParticleKind;
using Eigen::Vector3d;

namespace {

class HydrodynamicLoadsTest : public ::testing::TestWithParam<parallel::Backend> {
protected:
  void SetUp() override { GCSPH_SKIP_IF_UNAVAILABLE(GetParam()); }
};

constexpr double rho = 1000.0;
constexpr double nu = 1e-3;
constexpr double mu = rho * nu;

using PressureField = std::function<double(const Vector3d&)>;
using GradientField = std::function<sph::Mat3<double>(const Vector3d&)>;  // (G)_ab = d u_b / d x_a

// Host particle fields (double), converted per run.
struct Particles {
  std::vector<ParticleKind> kind;
  std::vector<std::int32_t> bodyId;
  std::vector<Vec3d> position, normal;
  std::vector<double> area, p, rho;
  std::vector<sph::Mat3<double>> gradU;

  void addSphere(const geometry::Sphere& s, double delta0, std::int32_t body, const PressureField& pf,
                 const GradientField& gf)
  {
    const geometry::SurfaceSamples samples = s.sampleSurface(delta0);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Vector3d x(samples.position[i].x, samples.position[i].y, samples.position[i].z);
      kind.push_back(ParticleKind::solidSurface);
      bodyId.push_back(body);
      position.push_back(samples.position[i]);
      normal.push_back(samples.normal[i]);
      area.push_back(samples.area[i]);
      p.push_back(pf(x));
      rho.push_back(::rho);
      gradU.push_back(gf(x));
    }
  }
  // Particles that must not count: fluid and wall with large values everywhere.
  void addOthers(int n)
  {
    for (int i = 0; i < n; ++i) {
      kind.push_back(i % 2 ? ParticleKind::fluid : ParticleKind::wall);
      bodyId.push_back(-1);
      position.push_back(Vec3d{0.1 * i, 0, 0});
      normal.push_back(Vec3d{0, 1, 0});
      area.push_back(i % 2 ? 0.0 : 1.0);
      p.push_back(1e6);
      rho.push_back(::rho);
      sph::Mat3<double> g;
      g.r0 = Vec3d{1e3, 2e3, 3e3};
      gradU.push_back(g);
    }
  }
  // Shuffled, as a cell sort leaves particles.
  void shuffle(unsigned seed)
  {
    std::vector<std::size_t> perm(kind.size());
    std::iota(perm.begin(), perm.end(), std::size_t{0});
    std::shuffle(perm.begin(), perm.end(), std::mt19937_64(seed));
    const auto apply = [&](auto& v) {
      auto copy = v;
      for (std::size_t i = 0; i < perm.size(); ++i)
        v[i] = copy[perm[i]];
    };
    apply(kind), apply(bodyId), apply(position), apply(normal), apply(area), apply(p), apply(rho), apply(gradU);
  }
};

std::vector<solids::RigidBody> bodiesAt(const std::vector<Vector3d>& centres)
{
  std::vector<solids::RigidBody> b(centres.size());
  for (std::size_t k = 0; k < centres.size(); ++k) {
    b[k].name = "body" + std::to_string(k);
    b[k].state.position = centres[k];
  }
  return b;
}

template <class Real>
std::vector<solids::BodyLoads> run(parallel::Backend b, const Particles& h, const std::vector<solids::RigidBody>& bodies)
{
  const auto vec = [](const std::vector<Vec3d>& v) {
    std::vector<Vec3<Real>> r;
    for (const Vec3d& x : v)
      r.push_back(x.cast<Real>());
    return r;
  };
  const auto real = [](const std::vector<double>& v) { return std::vector<Real>(v.begin(), v.end()); };
  std::vector<sph::Mat3<Real>> g;
  for (const auto& m : h.gradU)
    g.push_back(sph::Mat3<Real>{m.r0.cast<Real>(), m.r1.cast<Real>(), m.r2.cast<Real>()});
  const parallel::DeviceArray<ParticleKind> kind(b, h.kind);
  const parallel::DeviceArray<std::int32_t> id(b, h.bodyId);
  const parallel::DeviceArray<Vec3<Real>> x(b, vec(h.position)), n(b, vec(h.normal));
  const parallel::DeviceArray<Real> area(b, real(h.area)), p(b, real(h.p)), r(b, real(h.rho));
  const parallel::DeviceArray<sph::Mat3<Real>> gradU(b, g);
  solids::HydrodynamicLoads<Real> loads(b);
  const solids::SurfaceTractionInputs<Real> in{kind.cview(), id.cview(), x.cview(), n.cview(), area.cview(),
                                               p.cview(),    r.cview(),  gradU.cview(), static_cast<Real>(nu)};
  return loads(parallel::Exec{b}, static_cast<Index>(h.kind.size()), in, bodies);
}

sph::Mat3<double> zeroGradient(const Vector3d&)
{
  return {};
}

double volume(double r)
{
  return 4.0 / 3.0 * M_PI * r * r * r;
}

void expectCpuAgreement(parallel::Backend b, const Particles& h, const std::vector<solids::RigidBody>& bodies,
                        const std::vector<solids::BodyLoads>& got, double scale)
{
  if (b == parallel::Backend::cpu)
    return;
  const auto cpu = run<double>(parallel::Backend::cpu, h, bodies);
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_LT((got[k].pressureForce - cpu[k].pressureForce).norm(), 1e-12 * scale) << "cuda vs cpu, body " << k;
    EXPECT_LT((got[k].viscousForce - cpu[k].viscousForce).norm(), 1e-12 * scale) << "cuda vs cpu, body " << k;
    EXPECT_LT((got[k].pressureMoment - cpu[k].pressureMoment).norm(), 1e-12 * scale) << "cuda vs cpu, body " << k;
    EXPECT_LT((got[k].viscousMoment - cpu[k].viscousMoment).norm(), 1e-12 * scale) << "cuda vs cpu, body " << k;
  }
}

}  // namespace

TEST_P(HydrodynamicLoadsTest, HydrostaticPressureGivesArchimedesForceAndNoMoment)
{
  const double radius = 0.5, g = 9.81, h = 2.0;
  const Vector3d c(0.3, -0.2, 0.1);
  for (const double sign : {1.0, -1.0}) {      // g down (-y) and up (+y)
    for (const double perRadius : {5.0, 10.0, 20.0}) {  // R / delta0
      SCOPED_TRACE(::testing::Message() << "g sign " << sign << ", R/delta0 = " << perRadius);
      const Vector3d gv(0, -sign * g, 0);
      // p = p0 + rho g.(x - x0): for g down, p = rho g (h - y).
      const PressureField p = [&](const Vector3d& x) { return rho * gv.dot(x - Vector3d(0, h, 0)); };
      Particles parts;
      parts.addSphere(geometry::Sphere(c, radius), radius / perRadius, 0, p, zeroGradient);
      const auto loads = run<double>(GetParam(), parts, bodiesAt({c}));
      const Vector3d archimedes = -rho * volume(radius) * gv;
      const double f = archimedes.norm();
      EXPECT_LT((loads[0].pressureForce - archimedes).norm(), 0.01 * f) << loads[0].pressureForce.transpose();
      EXPECT_GT(loads[0].pressureForce.dot(-gv), 0.0) << "buoyancy points against g";
      EXPECT_LT(loads[0].pressureMoment.norm(), 1e-3 * f * radius);
      EXPECT_EQ(loads[0].viscousForce, Vector3d::Zero());
      if (perRadius == 20.0)
        std::printf("hydrostatic, R/delta0 = 20, g sign %+.0f: |F - rho g V| / (rho g V) = %.3g, |M|/(F R) = %.3g\n",
                    sign, (loads[0].pressureForce - archimedes).norm() / f, loads[0].pressureMoment.norm() / (f * radius));
      expectCpuAgreement(GetParam(), parts, bodiesAt({c}), loads, f * radius);
    }
  }
}

TEST_P(HydrodynamicLoadsTest, MomentIsAboutTheBodysCentre)
{
  // The same fields about r_cg = c - d: M = d x F for both parts.
  const double radius = 0.4;
  const Vector3d c(0, 0, 0), d(0.1, -0.05, 0.2);
  const PressureField p = [](const Vector3d& x) { return rho * 9.81 * (1.0 - x.y()); };
  const GradientField quadratic = [](const Vector3d& x) {
    sph::Mat3<double> g;  // u = (y^2, 0, 0): d u_x / d y = 2 y
    g.r1 = Vec3d{2 * x.y(), 0, 0};
    return g;
  };
  Particles parts;
  parts.addSphere(geometry::Sphere(c, radius), radius / 15, 0, p, quadratic);
  const auto loads = run<double>(GetParam(), parts, bodiesAt({c - d}));
  const Vector3d fp = loads[0].pressureForce, fv = loads[0].viscousForce;
  EXPECT_LT((loads[0].pressureMoment - d.cross(fp)).norm(), 2e-3 * fp.norm() * radius);
  EXPECT_LT((loads[0].viscousMoment - d.cross(fv)).norm(), 2e-3 * fv.norm() * radius);
  EXPECT_GT(loads[0].viscousMoment.norm(), 0.1 * fv.norm() * d.norm());
}

TEST_P(HydrodynamicLoadsTest, UniformShearGivesNoNetForceOrMomentButForcesOnEachHalf)
{
  const double radius = 0.5, gamma = 3.0, p0 = 250.0;
  const Vector3d c(1, 2, 3);
  const PressureField constant = [&](const Vector3d&) { return p0; };
  const GradientField shear = [&](const Vector3d&) {
    sph::Mat3<double> g;  // u = (gamma y, 0, 0): (G)_yx = d u_x / d y = gamma
    g.r1 = Vec3d{gamma, 0, 0};
    return g;
  };
  const double halfForce = mu * gamma * M_PI * radius * radius;
  for (const double perRadius : {5.0, 10.0, 20.0}) {
    SCOPED_TRACE(::testing::Message() << "R/delta0 = " << perRadius);
    Particles whole;
    whole.addSphere(geometry::Sphere(c, radius), radius / perRadius, 0, constant, shear);
    const auto w = run<double>(GetParam(), whole, bodiesAt({c}));
    EXPECT_LT(w[0].pressureForce.norm(), 1e-3 * p0 * radius * radius) << "constant p: no net force";
    EXPECT_LT(w[0].viscousForce.norm(), 1e-3 * halfForce) << w[0].viscousForce.transpose();
    EXPECT_LT(w[0].viscousMoment.norm(), 1e-3 * halfForce * radius) << w[0].viscousMoment.transpose();
    // The two halves y > c_y and y < c_y as two bodies: +-(mu gamma pi R^2, 0, 0).
    Particles halves = whole;
    for (std::size_t i = 0; i < halves.kind.size(); ++i)
      halves.bodyId[i] = halves.position[i].y > c.y() ? 0 : 1;
    halves.addOthers(50);
    halves.shuffle(11);
    const auto h = run<double>(GetParam(), halves, bodiesAt({c, c}));
    ASSERT_EQ(h.size(), 2u);
    EXPECT_LT((h[0].viscousForce - Vector3d(halfForce, 0, 0)).norm(), 0.02 * halfForce) << h[0].viscousForce.transpose();
    EXPECT_LT((h[1].viscousForce + Vector3d(halfForce, 0, 0)).norm(), 0.02 * halfForce) << h[1].viscousForce.transpose();
    EXPECT_LT((h[0].viscousForce + h[1].viscousForce - w[0].viscousForce).norm(), 1e-12 * halfForce);
    // The halves' moments vanish only as the cut through the latitude rings is resolved.
    EXPECT_LT(h[0].viscousMoment.norm(), 0.3 / perRadius * halfForce * radius);
    std::printf("uniform shear, R/delta0 = %2.0f: |F_v|/(mu gamma pi R^2) = %.3g whole; half: force off by %.3g, "
                "|M|/(F R) = %.3g\n",
                perRadius, w[0].viscousForce.norm() / halfForce,
                (h[0].viscousForce - Vector3d(halfForce, 0, 0)).norm() / halfForce,
                h[0].viscousMoment.norm() / (halfForce * radius));
    expectCpuAgreement(GetParam(), halves, bodiesAt({c, c}), h, halfForce * radius + p0 * radius * radius);
  }
}

TEST_P(HydrodynamicLoadsTest, QuadraticFlowGivesTheViscousForceMuVLapU)
{
  const double radius = 0.5;
  const Vector3d c(0, 0.7, 0);
  const GradientField quadratic = [](const Vector3d& x) {
    sph::Mat3<double> g;
    g.r1 = Vec3d{2 * x.y(), 0, 0};
    return g;
  };
  Particles parts;
  parts.addSphere(geometry::Sphere(c, radius), radius / 20, 0, [](const Vector3d&) { return 0.0; }, quadratic);
  const auto loads = run<double>(GetParam(), parts, bodiesAt({c}));
  const Vector3d exact(2 * mu * volume(radius), 0, 0);
  EXPECT_LT((loads[0].viscousForce - exact).norm(), 0.01 * exact.norm()) << loads[0].viscousForce.transpose();
  EXPECT_LT(loads[0].viscousMoment.norm(), 1e-3 * exact.norm() * radius);
  EXPECT_EQ(loads[0].pressureForce, Vector3d::Zero());
}

TEST_P(HydrodynamicLoadsTest, TwoBodiesGetSeparateSumsAndOtherKindsAreIgnored)
{
  const Vector3d ca(0, 0, 0), cb(2, 1, -1);
  const double ra = 0.5, rb = 0.3, g = 9.81;
  const PressureField p = [&](const Vector3d& x) { return rho * g * (3.0 - x.y()); };
  Particles parts;
  parts.addSphere(geometry::Sphere(ca, ra), ra / 12, 0, p, zeroGradient);
  parts.addSphere(geometry::Sphere(cb, rb), rb / 12, 1, p, zeroGradient);
  parts.addOthers(300);
  parts.shuffle(3);
  const auto loads = run<double>(GetParam(), parts, bodiesAt({ca, cb}));
  ASSERT_EQ(loads.size(), 2u);
  for (const auto& [k, r] : {std::pair{0, ra}, std::pair{1, rb}}) {
    const double f = rho * g * volume(r);
    EXPECT_LT((loads[static_cast<std::size_t>(k)].pressureForce - Vector3d(0, f, 0)).norm(), 0.01 * f) << "body " << k;
    EXPECT_EQ(loads[static_cast<std::size_t>(k)].viscousForce, Vector3d::Zero()) << "others' gradients leaked in";
    EXPECT_EQ(loads[static_cast<std::size_t>(k)].contactForce, Vector3d::Zero());
    EXPECT_EQ(loads[static_cast<std::size_t>(k)].gravityForce, Vector3d::Zero());
  }
  // A body without particles gets zero loads.
  const auto three = run<double>(GetParam(), parts, bodiesAt({ca, cb, Vector3d(5, 5, 5)}));
  EXPECT_EQ(three[2].force(), Vector3d::Zero());
  EXPECT_EQ(three[2].moment(), Vector3d::Zero());
  EXPECT_EQ(three[0].pressureForce, loads[0].pressureForce);
  // Deterministic: the same bits again.
  const auto again = run<double>(GetParam(), parts, bodiesAt({ca, cb}));
  EXPECT_EQ(again[0].pressureForce, loads[0].pressureForce);
  EXPECT_EQ(again[1].pressureMoment, loads[1].pressureMoment);
  expectCpuAgreement(GetParam(), parts, bodiesAt({ca, cb}), loads, rho * g * volume(ra) * ra);
}

TEST_P(HydrodynamicLoadsTest, FloatAgreesWithDouble)
{
  const double radius = 0.5;
  const Vector3d c(0.1, 0.2, 0.3);
  const PressureField p = [](const Vector3d& x) { return rho * 9.81 * (1.0 - x.y()); };
  const GradientField quadratic = [](const Vector3d& x) {
    sph::Mat3<double> g;
    g.r1 = Vec3d{2 * x.y(), 0, 0};
    g.r0 = Vec3d{0, 0.5 * x.z(), 0};
    return g;
  };
  Particles parts;
  parts.addSphere(geometry::Sphere(c, radius), radius / 10, 0, p, quadratic);
  const auto d = run<double>(GetParam(), parts, bodiesAt({c}));
  const auto f = run<float>(GetParam(), parts, bodiesAt({c}));
  EXPECT_LT((f[0].pressureForce - d[0].pressureForce).norm(), 1e-5 * d[0].pressureForce.norm());
  EXPECT_LT((f[0].viscousForce - d[0].viscousForce).norm(), 1e-5 * d[0].viscousForce.norm());
  EXPECT_LT((f[0].viscousMoment - d[0].viscousMoment).norm(), 1e-5 * d[0].viscousForce.norm() * radius);
}

TEST_P(HydrodynamicLoadsTest, ABodyIdOfNoBodyIsAnError)
{
  Particles parts;
  parts.addSphere(geometry::Sphere(Vector3d::Zero(), 0.5), 0.1, 0, [](const Vector3d&) { return 1.0; }, zeroGradient);
  parts.bodyId[3] = 4;
  EXPECT_THROW(run<double>(GetParam(), parts, bodiesAt({Vector3d::Zero()})), core::Error);
  parts.bodyId[3] = -1;
  EXPECT_THROW(run<double>(GetParam(), parts, bodiesAt({Vector3d::Zero()})), core::Error);
}

INSTANTIATE_TEST_SUITE_P(Backends, HydrodynamicLoadsTest, ::testing::ValuesIn(test::allBackends()),
                         test::backendParamName);
