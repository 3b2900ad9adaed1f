// The boundary values in one pass (BoundaryValues.hpp): (25) for wall and solid-surface
// particles and (27) for symmetry particles from one neighbour walk give what the two
// passes (wallPressure, symmetryBoundary) give, to round-off, with every viscous-term
// choice, a wall acceleration and a body force, and with the fallback (no fluid support);
// fluid particles are left untouched; the mirror images across symmetry planes give what
// the fluid reflected in them as real particles gives.
#include "sph/BoundaryValues.hpp"

#include "FluidStepTestSupport.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace gcsph;

namespace {

constexpr double delta0 = 0.1;

struct Outputs {
  parallel::DeviceArray<double> p;
  parallel::DeviceArray<Vec3d> u;
  parallel::DeviceArray<std::int32_t> fell;
  explicit Outputs(Index n) : p(parallel::Backend::cpu, n), u(parallel::Backend::cpu, n), fell(parallel::Backend::cpu, n)
  {
    for (Index i = 0; i < n; ++i) {
      p.view()[i] = -7.0; // untouched entries keep this
      u.view()[i] = Vec3d{-7, -7, -7};
      fell.view()[i] = -1;
    }
  }
};

} // namespace

TEST(BoundaryValues, OnePassEqualsTheWallAndSymmetryPasses)
{
  // Walls at x and y (the lid moving), symmetry planes at z = 0 and 0.5; every 7th wall
  // particle made a solid-surface particle (it takes (25) too).
  geometry::BoxDomain d = test::boxDomain({0, 0, 0}, {1, 1, 0.5}, geometry::FaceCondition::noSlip);
  d.faces[3].type = geometry::FaceCondition::movingWall;
  d.faces[3].wallVelocity = Vec3d{1, 0, 0};
  d.faces[4].type = d.faces[5].type = geometry::FaceCondition::symmetry;
  test::PreparedParticles pp(test::boxStore(d, delta0, 1000), test::periodicBox(d), delta0);
  const Index n = pp.store.size();
  auto v = pp.store.view();
  parallel::DeviceArray<Vec3d> lapU(parallel::Backend::cpu, n), accel(parallel::Backend::cpu, n);
  Index walls = 0, solids = 0, symmetries = 0;
  for (Index i = 0; i < n; ++i) {
    const Vec3d x = v.position[i];
    v.p[i] = 1e3 * std::sin(3 * x.x + 2 * x.y - x.z) + 10 * std::cos(11.0 * i);
    v.rho[i] = 1000 + std::sin(5.0 * i);
    v.velocity[i] = Vec3d{std::sin(2.0 * i), std::cos(3.0 * i), std::sin(5.0 * i)};
    lapU.view()[i] = Vec3d{std::cos(7.0 * i), std::sin(11.0 * i), std::cos(13.0 * i)} * 50.0;
    accel.view()[i] = Vec3d{std::sin(17.0 * i), 0.5, std::cos(19.0 * i)};
    if (v.kind[i] == particles::ParticleKind::wall && i % 7 == 0)
      v.kind[i] = particles::ParticleKind::solidSurface;
    walls += v.kind[i] == particles::ParticleKind::wall ? 1 : 0;
    solids += v.kind[i] == particles::ParticleKind::solidSurface ? 1 : 0;
    symmetries += v.kind[i] == particles::ParticleKind::symmetry ? 1 : 0;
  }
  ASSERT_GT(walls, 100);
  ASSERT_GT(solids, 10);
  ASSERT_GT(symmetries, 100);
  const parallel::Exec exec = parallel::Exec::cpu();
  const sph::ParticleRange all = sph::ParticleRange::all(n);
  for (const bool supported : {true, false}) {
    if (!supported) // no fluid weight anywhere: every boundary particle falls back
      for (Index i = 0; i < n; ++i)
        if (v.kind[i] == particles::ParticleKind::fluid)
          pp.volume.view()[i] = 0;
    for (const sph::WallViscousTerm viscous :
         {sph::WallViscousTerm::boundary, sph::WallViscousTerm::fluidMean, sph::WallViscousTerm::none}) {
      const auto c = pp.store.cview();
      const sph::WallPressureInputs<double> wallIn{c.kind,        c.normal, c.rho,  c.p, lapU.cview(),
                                                   accel.cview(), 0.01,     {0, -9.81, 0}, 1e-3, viscous};
      const sph::SymmetryBoundaryInputs<double> symIn{c.kind, c.normal, c.p, c.velocity, 1e-3};
      Outputs two(n), one(n);
      sph::wallPressure<double>(exec, pp.kernel, pp.nv, pp.volume.cview(), wallIn, all, {two.p.view(), two.fell.view()});
      sph::symmetryBoundary<double>(exec, pp.kernel, pp.nv, pp.volume.cview(), symIn, all,
                                    {two.p.view(), two.u.view(), two.fell.view()});
      sph::boundaryValues<double>(exec, pp.kernel, pp.nv, pp.volume.cview(), wallIn, symIn, all,
                                  {one.p.view(), one.fell.view()}, {one.p.view(), one.u.view(), one.fell.view()});
      double worstP = 0, worstU = 0, pScale = 0;
      Index fellBack = 0;
      for (Index i = 0; i < n; ++i) {
        if (v.kind[i] == particles::ParticleKind::fluid) {
          ASSERT_EQ(one.p.view()[i], -7.0) << "fluid particles untouched";
          ASSERT_EQ(one.fell.view()[i], -1);
          continue;
        }
        ASSERT_EQ(one.fell.view()[i], two.fell.view()[i]) << i;
        fellBack += one.fell.view()[i];
        pScale = std::max(pScale, std::abs(two.p.view()[i]));
        worstP = std::max(worstP, std::abs(one.p.view()[i] - two.p.view()[i]));
        worstU = std::max(worstU, norm(one.u.view()[i] - two.u.view()[i]));
      }
      std::printf("[boundary values] %s, viscous term %d: max |p one - p two| %.1e (of %.1e), |u| %.1e, %d fell back\n",
                  supported ? "fluid support" : "no fluid support", static_cast<int>(viscous), worstP, pScale, worstU,
                  static_cast<int>(fellBack));
      EXPECT_LE(worstP, 1e-14 * pScale);
      EXPECT_LE(worstU, 1e-14);
      if (supported) {
        EXPECT_EQ(fellBack, 0);
      } else {
        EXPECT_EQ(fellBack, walls + solids + symmetries);
      }
    }
  }
}

namespace {

// A probe's result from boundaryValues, wall and symmetry outputs in one set of arrays.
struct ProbeValues {
  std::vector<double> p;
  std::vector<Vec3d> u;
};

// The particles of the mirror test: fluid on a jittered lattice in x > 0, z > 0 (a quarter
// of the block around the probes, the other quarters given by `mirrorX`, `mirrorZ`: the
// fluid reflected in x = 0 and in z = 0, its u and lap u with that component negated), then
// the probes. Returns the probes' (25) / (27) values, summing the images across the planes
// `planes` (axis, coordinate 0).
ProbeValues mirrorCase(bool mirrorX, bool mirrorZ, const std::vector<int>& planes,
                       const std::vector<std::pair<Vec3d, particles::ParticleKind>>& probes,
                       const std::vector<Vec3d>& probeNormals)
{
  const double d = delta0;
  struct Fluid {
    Vec3d x, u, lap;
    double p, rho, m;
  };
  std::vector<Fluid> fluid;
  int k = 0;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      for (int c = 0; c < 6; ++c, ++k) {
        const Vec3d x{(a + 0.5) * d + 0.07 * d * std::sin(1.3 * k), -(b + 0.5) * d + 0.07 * d * std::cos(2.1 * k),
                      (c + 0.5) * d + 0.07 * d * std::sin(3.7 * k)};
        fluid.push_back({x, Vec3d{std::sin(2.0 * k), std::cos(3.0 * k), std::sin(5.0 * k)},
                         Vec3d{std::cos(7.0 * k), std::sin(11.0 * k), std::cos(13.0 * k)} * 50.0,
                         1e3 * std::sin(3 * x.x + 2 * x.y - x.z) + 10 * std::cos(11.0 * k), 1000 + std::sin(5.0 * k),
                         1000 * d * d * d * (1 + 0.01 * std::sin(0.3 * k))});
      }
  const auto reflect = [](Fluid f, int axis) {
    f.x[axis] = -f.x[axis];
    f.u[axis] = -f.u[axis];
    f.lap[axis] = -f.lap[axis];
    return f;
  };
  for (const int axis : {0, 2}) {
    if (!(axis == 0 ? mirrorX : mirrorZ))
      continue;
    const std::size_t n0 = fluid.size();
    for (std::size_t i = 0; i < n0; ++i)
      fluid.push_back(reflect(fluid[i], axis));
  }
  const Index nf = static_cast<Index>(fluid.size()), n = nf + static_cast<Index>(probes.size());
  test::Store s(parallel::Backend::cpu, n);
  auto v = s.view();
  parallel::DeviceArray<Vec3d> lapU(parallel::Backend::cpu, n);
  for (Index i = 0; i < n; ++i) {
    const bool isFluid = i < nf;
    const std::size_t q = static_cast<std::size_t>(isFluid ? i : i - nf);
    v.position[i] = isFluid ? fluid[q].x : probes[q].first;
    v.kind[i] = isFluid ? particles::ParticleKind::fluid : probes[q].second;
    v.normal[i] = isFluid ? Vec3d{} : probeNormals[q];
    v.velocity[i] = isFluid ? fluid[q].u : Vec3d{};
    v.p[i] = isFluid ? fluid[q].p : 0.0;
    v.rho[i] = isFluid ? fluid[q].rho : 1000.0;
    v.mass[i] = isFluid ? fluid[q].m : 1000 * d * d * d;
    v.area[i] = isFluid ? 0.0 : d * d;
    v.bodyId[i] = static_cast<std::int32_t>(i); // the tag through the sort (boundaryValues does not read it)
  }
  sph::PeriodicBox<double> box;
  box.lower = Vec3d{-1, -1, -1};
  box.length = Vec3d{2, 2, 2};
  const parallel::Exec exec = parallel::Exec::cpu();
  sph::NeighbourSearch<double> search(exec, box, 3 * d);
  s.reorder(exec, search.sort(s.position().cview()));
  search.buildCsr(s.position().cview());
  const auto w = s.cview();
  std::vector<Index> at(static_cast<std::size_t>(n)); // at[tag]: the particle's place after the sort
  for (Index i = 0; i < n; ++i) {
    const Index tag = w.bodyId[i];
    at[static_cast<std::size_t>(tag)] = i;
    lapU.view()[i] = tag < nf ? fluid[static_cast<std::size_t>(tag)].lap : Vec3d{};
  }
  const auto nv = search.csr(s.position().cview());
  const sph::QuinticKernel<double> kernel(d);
  parallel::DeviceArray<double> volume(parallel::Backend::cpu, n);
  const auto c = s.cview();
  for (Index i = 0; i < n; ++i)
    volume.view()[i] = c.mass[i] / c.rho[i];
  const sph::WallPressureInputs<double> wallIn{c.kind, c.normal, c.rho, c.p, lapU.cview(), {}, 0.01, {0, -9.81, 0},
                                               1e-3, sph::WallViscousTerm::fluidMean};
  const sph::SymmetryBoundaryInputs<double> symIn{c.kind, c.normal, c.p, c.velocity, 1e-3, c.rho, {0, -9.81, 0}};
  sph::MirrorPlanes<double> mirrors;
  for (const int axis : planes) {
    mirrors.axis[mirrors.count] = axis;
    mirrors.coordinate[mirrors.count] = 0;
    mirrors.side[mirrors.count] = 1;
    ++mirrors.count;
  }
  mirrors.positions = c.position;
  Outputs out(n);
  sph::boundaryValues<double>(exec, kernel, nv, volume.cview(), wallIn, symIn, sph::ParticleRange::all(n),
                              {out.p.view(), out.fell.view()}, {out.p.view(), out.u.view(), out.fell.view()}, mirrors);
  ProbeValues r;
  for (Index tag = nf; tag < n; ++tag) {
    const Index i = at[static_cast<std::size_t>(tag)];
    EXPECT_EQ(out.fell.view()[i], 0) << "probe " << tag - nf << " fell back";
    r.p.push_back(out.p.view()[i]);
    r.u.push_back(out.u.view()[i]);
  }
  return r;
}

} // namespace

// The mirror images across symmetry planes (BoundaryValues.hpp, MirrorPlanes): a wall
// particle on the edge of the wall y = 0 and the symmetry plane x = 0, a solid-surface
// particle near that plane and a wall particle near both planes x = 0 and z = 0 get from
// the fluid of x > 0 with the images what they get from the fluid reflected in the planes
// as real particles (to round-off: the sums run in another order); a symmetry particle on
// x = 0 takes no images across its own plane but does across z = 0 (the edge of two
// planes). Without the images the edge particle's value differs (the test's values would
// not tell the two apart otherwise).
TEST(BoundaryValues, MirrorImagesAcrossSymmetryPlanesEqualTheReflectedFluid)
{
  using K = particles::ParticleKind;
  const std::vector<std::pair<Vec3d, K>> probes = {
      {{0, 0, 0.3}, K::wall},              // the edge of the wall y = 0 and the plane x = 0
      {{0.12, 0, 0.3}, K::solidSurface},   // near x = 0
      {{0.05, 0, 0.05}, K::wall},          // near x = 0 and z = 0
  };
  const std::vector<Vec3d> normals = {{0, -1, 0}, {0, -1, 0}, {0, -1, 0}};
  // Images across x = 0 and z = 0 from the fluid of x > 0, z > 0 against the fluid reflected in both.
  const ProbeValues images = mirrorCase(false, false, {0, 2}, probes, normals);
  const ProbeValues reflected = mirrorCase(true, true, {}, probes, normals);
  const ProbeValues quarter = mirrorCase(false, false, {}, probes, normals);
  for (std::size_t q = 0; q < probes.size(); ++q) {
    SCOPED_TRACE("probe " + std::to_string(q));
    EXPECT_NEAR(images.p[q], reflected.p[q], 1e-10 * std::abs(reflected.p[q]) + 1e-9);
  }
  EXPECT_GT(std::abs(quarter.p[0] - reflected.p[0]), 1e-3 * std::abs(reflected.p[0]))
      << "the edge particle must differ without the images";
  // A symmetry particle on x = 0 (normal +x): images across z = 0 only.
  const std::vector<std::pair<Vec3d, K>> sym = {{{0, -0.3, 0.05}, K::symmetry}};
  const ProbeValues symImages = mirrorCase(false, false, {0, 2}, sym, {{1, 0, 0}});
  const ProbeValues symReflectedZ = mirrorCase(false, true, {}, sym, {{1, 0, 0}});
  EXPECT_NEAR(symImages.p[0], symReflectedZ.p[0], 1e-10 * std::abs(symReflectedZ.p[0]) + 1e-9);
  EXPECT_LT(norm(symImages.u[0] - symReflectedZ.u[0]), 1e-10 * norm(symReflectedZ.u[0]) + 1e-12);
  EXPECT_EQ(symImages.u[0].x, 0.0) << "(27): u . n = 0";
}
