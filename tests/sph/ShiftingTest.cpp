// Particle shifting (17)-(19): a uniform (periodic) lattice is a fixed point, and with the
// box faces as mirrors the fill's lattice is one right up to walls, symmetry planes, edges
// and corners (summed over the one boundary layer it is not); a particle closer to a wall
// than delta0/2 is pushed back; near walls the component into the wall is removed so that
// no particle crosses a wall, where the raw displacement would push some across; the
// Taylor correction (18)-(19) of the fields.
#include "sph/Shifting.hpp"

#include "FluidStepTestSupport.hpp"
#include "particles/ParticleSelection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <limits>
#include <random>

using namespace gcsph;

namespace {

constexpr double delta0 = 0.1;

parallel::DeviceArray<Vec3d> displacement(const test::PreparedParticles& pp, double factor, double nearDistance,
                                          const sph::PeriodicBox<double>* mirrorBox = nullptr)
{
  const Index n = pp.store.size();
  parallel::DeviceArray<Vec3d> shift(parallel::Backend::cpu, n);
  const auto c = pp.store.cview();
  const sph::ShiftingInputs<double> in{
      c.kind,      c.normal, 3 * delta0, nearDistance, factor, mirrorBox ? 0.5 * delta0 : INFINITY, mirrorBox != nullptr, mirrorBox ? *mirrorBox : sph::PeriodicBox<double>{}};
  parallel::parallelFor(parallel::Exec::cpu(), n,
                        sph::ShiftingDisplacement<double, sph::CsrNeighbourView<double>>{pp.nv, in, shift.view()});
  return shift;
}

// The reference for ShiftingDisplacement, by brute force: (17) over EVERY particle of the
// store and every image of every fluid and solid-surface particle in every combination of the faces of the
// non-periodic axes (one face per axis: none, lower or upper), with no neighbour list, no
// near-face filter and no cell walk; then the limit at the near boundaries in ascending
// index (the order of the list). Also the scale of the sum, factor rbar^2 sum 1/r^2, against
// which round-off is judged.
bool outsideTheBox(const Vec3d& x, const sph::PeriodicBox<double>& box)
{
  for (int a = 0; a < 3; ++a)
    if (!box.periodic[a] && (x[a] < box.lower[a] - 1e-9 || x[a] > box.upper()[a] + 1e-9))
      return true;
  return false;
}

struct ReferenceShift {
  Vec3d d;
  double scale = 0;
};
ReferenceShift bruteForceShift(const test::PreparedParticles& pp, Index i, double factor, double nearDistance,
                               const sph::PeriodicBox<double>* mirrorBox)
{
  using particles::ParticleKind;
  const auto c = pp.store.cview();
  const double rmax = 3 * delta0 * (1 - 1e-6), r2max = rmax * rmax;
  const sph::PeriodicBox<double> box = pp.nv.box;
  const Vec3d xi = c.position[i];
  double sumR = 0, sumInv = 0;
  Index count = 0;
  Vec3d s{};
  const auto add = [&](const Vec3d& r) {
    const double r2 = norm2(r);
    if (!(r2 > 0 && r2 < r2max))
      return;
    sumR += std::sqrt(r2);
    sumInv += 1 / r2;
    ++count;
    s += r / (r2 * std::sqrt(r2));
  };
  for (Index k = 0; k < pp.store.size(); ++k) {
    const ParticleKind kk = c.kind[k];
    const bool boxFace = kk == ParticleKind::wall || kk == ParticleKind::symmetry;
    if (mirrorBox && kk == ParticleKind::solidSurface && outsideTheBox(c.position[k], *mirrorBox))
      continue; // an explicit image: the mirrors of its partner inside stand for it
    if (k != i && !(mirrorBox && boxFace))
      add(box.minimumImage(xi - c.position[k]));
    if (!mirrorBox || (kk != ParticleKind::fluid && kk != ParticleKind::solidSurface))
      continue;
    for (int combo = 1; combo < 27; ++combo) {
      Vec3d r = box.minimumImage(xi - c.position[k]);
      bool valid = true;
      for (int a = 0, q = combo; a < 3; ++a, q /= 3) {
        const int digit = q % 3;
        if (digit == 0)
          continue;
        if (mirrorBox->periodic[a]) {
          valid = false;
          break;
        }
        const double face = digit == 1 ? mirrorBox->lower[a] : mirrorBox->lower[a] + mirrorBox->length[a];
        r[a] = xi[a] - (2 * face - c.position[k][a]);
      }
      if (valid)
        add(r);
    }
  }
  ReferenceShift ref;
  if (count == 0)
    return ref;
  const double rbar = sumR / count;
  Vec3d d = (factor * rbar * rbar) * s;
  const double keepOff = mirrorBox ? 0.5 * delta0 : INFINITY;
  for (Index k = 0; k < pp.store.size(); ++k) {
    if (k == i || c.kind[k] == ParticleKind::fluid)
      continue;
    const Vec3d r = box.minimumImage(xi - c.position[k]);
    const Vec3d n = c.normal[k];
    const double h = dot(r, n);
    if (!(norm2(r) < r2max) || !(h < nearDistance))
      continue;
    const double dn = dot(d, n);
    const double allowed = h > keepOff ? keepOff - h : 0.0;
    if (dn < allowed)
      d -= (dn - allowed) * n;
  }
  ref.d = d;
  ref.scale = factor * rbar * rbar * sumInv;
  return ref;
}

// Worst |delta r - reference| / scale over the fluid particles, and how many of them lie
// within R of two or three non-periodic faces (edges and corners: where the images of the
// images' combinations count).
struct Comparison {
  double worst = 0;
  Index atEdges = 0;
};
Comparison compareWithBruteForce(const test::PreparedParticles& pp, double factor, double nearDistance,
                                 const sph::PeriodicBox<double>* mirrorBox)
{
  const auto shift = displacement(pp, factor, nearDistance, mirrorBox);
  const auto c = pp.store.cview();
  Comparison cmp;
  for (Index i = 0; i < pp.store.size(); ++i) {
    if (c.kind[i] != particles::ParticleKind::fluid) {
      EXPECT_EQ(norm(shift.view()[i]), 0.0);
      continue;
    }
    const ReferenceShift ref = bruteForceShift(pp, i, factor, nearDistance, mirrorBox);
    cmp.worst = std::max(cmp.worst, norm(shift.view()[i] - ref.d) / ref.scale);
    int near = 0;
    for (int a = 0; a < 3; ++a)
      if (!pp.nv.box.periodic[a] &&
          std::min(c.position[i][a] - pp.nv.box.lower[a], pp.nv.box.upper()[a] - c.position[i][a]) < 3 * delta0)
        ++near;
    cmp.atEdges += near >= 2 ? 1 : 0;
  }
  return cmp;
}

// Max |delta r| over the fluid particles, in units of factor (beta |u|_max dt).
double worstFluidShift(const test::PreparedParticles& pp, const parallel::DeviceArray<Vec3d>& shift, double factor)
{
  double worst = 0;
  for (Index i = 0; i < pp.store.size(); ++i)
    if (pp.store.cview().kind[i] == particles::ParticleKind::fluid)
      worst = std::max(worst, norm(shift.view()[i]) / factor);
  return worst;
}

// A body's side spanning a slab between two symmetry planes (the settling cylinder's
// prism): a column of solid-surface particles, 10 rows along y by 4 layers along z, on the
// fill's lattice rows moved 0.3 delta0 along x.
geometry::BoxDomain surfaceColumnSlab()
{
  geometry::BoxDomain slab = test::boxDomain({0, 0, 0}, {1, 1, 0.4}, geometry::FaceCondition::noSlip);
  slab.faces[2].type = slab.faces[3].type = geometry::FaceCondition::periodic;
  slab.faces[4].type = slab.faces[5].type = geometry::FaceCondition::symmetry;
  return slab;
}
test::Store surfaceColumnStore(const geometry::BoxDomain& slab)
{
  test::Store s = test::boxStore(slab, delta0, 1000);
  auto v = s.view();
  Index surface = 0;
  for (Index i = 0; i < s.size(); ++i)
    if (v.kind[i] == particles::ParticleKind::fluid && v.position[i].x > 0.4 && v.position[i].x < 0.5) {
      v.kind[i] = particles::ParticleKind::solidSurface; // off the lattice: the fluid feels it
      v.normal[i] = Vec3d{-1, 0, 0};
      v.position[i].x += 0.3 * delta0;
      ++surface;
    }
  EXPECT_EQ(surface, 10 * 4) << "one column: 10 rows along y by 4 layers";
  return s;
}

} // namespace

TEST(Shifting, UniformLatticeIsAFixedPoint)
{
  const geometry::BoxDomain d = test::boxDomain({0, 0, 0}, {1, 1, 1}, geometry::FaceCondition::periodic);
  const test::PreparedParticles pp(test::boxStore(d, delta0, 1000), test::periodicBox(d), delta0);
  const auto shift = displacement(pp, 0.01 * 1.0 * 1e-3, delta0);
  double worst = 0;
  for (Index i = 0; i < pp.store.size(); ++i)
    worst = std::max(worst, norm(shift.view()[i]));
  EXPECT_EQ(pp.store.size(), 1000);
  EXPECT_LT(worst, 1e-12 * delta0);
}

TEST(Shifting, MirroredFacesKeepTheLatticeFixedAtWallsEdgesAndCorners)
{
  // A closed box of walls (every particle within R of a face, edge or corner somewhere),
  // and a slab like the cavity's: walls in x, periodic y, symmetry planes 4 delta0 apart in z.
  geometry::BoxDomain slab = test::boxDomain({0, 0, 0}, {1, 1, 0.4}, geometry::FaceCondition::noSlip);
  slab.faces[2].type = slab.faces[3].type = geometry::FaceCondition::periodic;
  slab.faces[4].type = slab.faces[5].type = geometry::FaceCondition::symmetry;
  for (const geometry::BoxDomain& d :
       {test::boxDomain({0, 0, 0}, {1, 1, 1}, geometry::FaceCondition::noSlip), slab}) {
    const test::PreparedParticles pp(test::boxStore(d, delta0, 1000), test::periodicBox(d), delta0);
    const sph::PeriodicBox<double> box = test::periodicBox(d);
    const double factor = 1e-5;
    const auto mirrored = displacement(pp, factor, delta0, &box);
    EXPECT_LT(worstFluidShift(pp, mirrored, factor), 1e-9) << "with mirror images";
    // Summed over the one boundary layer, the same lattice is not a fixed point.
    const auto layer = displacement(pp, factor, -std::numeric_limits<double>::infinity());
    EXPECT_GT(worstFluidShift(pp, layer, factor), 0.3) << "over the boundary layer";
  }
}

TEST(Shifting, MirroredWallPushesACloseParticleBack)
{
  // A particle moved to delta0/4 from the wall xMin meets its own image at delta0/2 and is
  // pushed back towards the lattice's delta0/2; one moved to 3 delta0/4 is pulled back too.
  const geometry::BoxDomain d = test::boxDomain({0, 0, 0}, {1, 1, 1}, geometry::FaceCondition::noSlip);
  for (const double x : {0.25 * delta0, 0.75 * delta0}) {
    test::Store s = test::boxStore(d, delta0, 1000);
    auto v = s.view();
    Index a = 0;
    for (Index i = 0; i < s.size(); ++i)
      if (v.kind[i] == particles::ParticleKind::fluid &&
          norm(v.position[i] - Vec3d{0.05, 0.55, 0.55}) < norm(v.position[a] - Vec3d{0.05, 0.55, 0.55}))
        a = i;
    v.position[a].x = x;
    const Vec3d moved = v.position[a];
    const test::PreparedParticles pp(std::move(s), test::periodicBox(d), delta0);
    const sph::PeriodicBox<double> box = test::periodicBox(d);
    const auto shift = displacement(pp, 1e-5, delta0, &box);
    Index b = -1;
    for (Index i = 0; i < pp.store.size(); ++i)
      if (norm(pp.store.cview().position[i] - moved) < 1e-12)
        b = i;
    ASSERT_GE(b, 0) << "the moved particle after the sort";
    const Vec3d sb = shift.view()[b];
    if (x < 0.5 * delta0) {
      EXPECT_GT(sb.x, 0.0) << "at x = " << x;
    } else {
      EXPECT_LT(sb.x, 0.0) << "at x = " << x;
      EXPECT_GE(moved.x + sb.x, 0.5 * delta0) << "not past delta0/2 (keepOff)";
    }
    EXPECT_LT(std::abs(sb.y) + std::abs(sb.z), 1e-9 * std::abs(sb.x)) << "only along the normal, by symmetry";
  }
}

TEST(Shifting, NoParticleCrossesAWall)
{
  const geometry::BoxDomain d = test::boxDomain({0, 0, 0}, {1, 1, 1}, geometry::FaceCondition::noSlip);
  test::Store s = test::boxStore(d, delta0, 1000);
  // Particle A 0.3 delta0 from the wall xMin, particle B 0.05 delta0 behind it: the 1/r^2
  // of (17) makes B push A into the wall (raw), and A must not cross with the removal.
  auto v = s.view();
  const auto nearest = [&](Vec3d x) {
    Index best = 0;
    for (Index i = 0; i < s.size(); ++i)
      if (v.kind[i] == particles::ParticleKind::fluid && norm(v.position[i] - x) < norm(v.position[best] - x))
        best = i;
    return best;
  };
  const Index a = nearest({0.05, 0.55, 0.55}), b = nearest({0.15, 0.55, 0.55});
  v.position[a].x = 0.3 * delta0;
  v.position[b].x = 0.35 * delta0;
  // And a jittered interior, so that most particles shift a little.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.1 * delta0, 0.1 * delta0);
  for (Index i = 0; i < s.size(); ++i)
    if (v.kind[i] == particles::ParticleKind::fluid && i != a && i != b)
      for (int k = 0; k < 3; ++k)
        v.position[i][k] += jitter(rng);
  const test::PreparedParticles pp(std::move(s), test::periodicBox(d), delta0);
  const double factor = 3e-5; // beta |u|max dt
  const auto raw = displacement(pp, factor, -std::numeric_limits<double>::infinity());
  const auto kept = displacement(pp, factor, delta0);
  const auto c = pp.store.cview();
  const auto outside = [&](const Vec3d& x) {
    for (int k = 0; k < 3; ++k)
      if (x[k] <= 0 || x[k] >= 1)
        return true;
    return false;
  };
  Index rawCrossings = 0, crossings = 0, moved = 0;
  for (Index i = 0; i < pp.store.size(); ++i) {
    if (c.kind[i] != particles::ParticleKind::fluid) {
      EXPECT_EQ(norm(kept.view()[i]), 0.0) << "boundary particles never shift";
      continue;
    }
    rawCrossings += outside(c.position[i] + raw.view()[i]) ? 1 : 0;
    crossings += outside(c.position[i] + kept.view()[i]) ? 1 : 0;
    moved += norm(kept.view()[i]) > 1e-6 * delta0 ? 1 : 0;
  }
  EXPECT_GT(rawCrossings, 0) << "the test needs raw shifts that would cross a wall";
  EXPECT_EQ(crossings, 0) << "of " << rawCrossings << " raw crossings";
  EXPECT_GT(moved, 900);
}

TEST(Shifting, TaylorCorrectionOfTheFields)
{
  const Index n = 2;
  std::vector<particles::ParticleKind> kind{particles::ParticleKind::fluid, particles::ParticleKind::wall};
  std::vector<Vec3d> shift{{0.01, -0.02, 0.005}, {0.01, 0, 0}};
  sph::Mat3<double> g; // (grad u)_ab = d u_b / d x_a
  g.r0 = {1, 2, 0};
  g.r1 = {0, 3, 0};
  g.r2 = {0, 0, -1};
  std::vector<sph::Mat3<double>> gradU{g, g};
  std::vector<Vec3d> gradP{{100, 200, -50}, {100, 0, 0}};
  std::vector<Vec3d> x{{0.5, 0.5, 0.5}, {0, 0, 0}}, u{{1, 1, 1}, {0, 0, 0}};
  const sph::EquationOfState<double> eos{1000, 10, 7};
  std::vector<double> rho{1001, 1000}, p{eos.pressure(1001), 0};
  const auto span = [](auto& vec) {
    return parallel::Span<std::remove_reference_t<decltype(vec[0])>>{vec.data(), static_cast<Index>(vec.size())};
  };
  const sph::ShiftingApply<double> apply{span(kind), span(shift), span(gradU), span(gradP), eos,
                                         span(x),    span(u),     span(rho),   span(p)};
  for (Index i = 0; i < n; ++i)
    apply(i);
  // du_b = sum_a dr_a (grad u)_ab = (0.01 * 1, 0.01 * 2 - 0.02 * 3, -0.005).
  EXPECT_NEAR(u[0].x, 1.01, 1e-15);
  EXPECT_NEAR(u[0].y, 1 + 0.02 - 0.06, 1e-15);
  EXPECT_NEAR(u[0].z, 1 - 0.005, 1e-15);
  EXPECT_NEAR(x[0].x, 0.51, 1e-15);
  const double dp = 100 * 0.01 - 200 * 0.02 - 50 * 0.005;
  EXPECT_NEAR(rho[0], 1001 + std::pow(1000.0 / 1001, 6) * dp / 100, 1e-12);
  EXPECT_DOUBLE_EQ(p[0], eos.pressure(rho[0]));
  EXPECT_EQ(x[1].x, 0.0) << "boundary particles are not moved";
  EXPECT_EQ(rho[1], 1000.0);
}

TEST(Shifting, OneWalkOfTheListEqualsTheBruteForceSumOverAllImages)
{
  // The mirror images from the neighbour list (Shifting.hpp says why every image comes from
  // a neighbour) against the brute-force sum over all particles and all their images, to
  // round-off: the closed box of walls and the slab of the tests above (walls in x,
  // periodic y, symmetry planes in z closer than 2R, so that both z faces are near at once),
  // on the fill's lattice and disordered by +-20 % of delta0 (every fluid particle, those
  // at edges and corners included), each with a particle moved to delta0/4 from a corner's
  // three faces; with mirrors (the solver's) and over the boundary layer.
  geometry::BoxDomain slab = test::boxDomain({0, 0, 0}, {1, 1, 0.4}, geometry::FaceCondition::noSlip);
  slab.faces[2].type = slab.faces[3].type = geometry::FaceCondition::periodic;
  slab.faces[4].type = slab.faces[5].type = geometry::FaceCondition::symmetry;
  const geometry::BoxDomain closed = test::boxDomain({0, 0, 0}, {1, 1, 1}, geometry::FaceCondition::noSlip);
  for (const bool isSlab : {false, true})
    for (const double disorder : {0.0, 0.2}) {
      const geometry::BoxDomain& d = isSlab ? slab : closed;
      const char* name = isSlab ? "slab" : "closed box";
      test::Store s = test::boxStore(d, delta0, 1000);
      auto v = s.view();
      std::mt19937 rng(11);
      std::uniform_real_distribution<double> jitter(-disorder * delta0, disorder * delta0);
      Index corner = -1;
      for (Index i = 0; i < s.size(); ++i) {
        if (v.kind[i] != particles::ParticleKind::fluid)
          continue;
        for (int k = 0; k < 3; ++k)
          v.position[i][k] += jitter(rng);
        if (corner < 0 || norm(v.position[i]) < norm(v.position[corner]))
          corner = i;
      }
      v.position[corner] = Vec3d{0.25, 0.25, 0.25} * delta0;
      const sph::PeriodicBox<double> box = test::periodicBox(d);
      const test::PreparedParticles pp(std::move(s), box, delta0);
      for (const bool mirror : {true, false}) {
        SCOPED_TRACE(std::string(name) + ", disorder " + std::to_string(disorder) +
                     (mirror ? ", mirrors" : ", boundary layer"));
        const Comparison cmp = compareWithBruteForce(pp, 1e-5, delta0, mirror ? &box : nullptr);
        std::printf("[shifting] %-10s disorder %.1f %-14s worst |d - brute force| / scale %.2e, %d at edges\n",
                    name, disorder, mirror ? "mirrors" : "boundary layer", cmp.worst,
                    static_cast<int>(cmp.atEdges));
        EXPECT_LT(cmp.worst, 1e-12);
        EXPECT_GT(cmp.atEdges, 100) << "the sets must probe edges and corners";
      }
    }
}

TEST(Shifting, SurfaceParticlesAreMirroredTooSoABodyThroughASymmetryPlaneGetsNoNormalShift)
{
  // A body's side spanning a slab between two symmetry planes (the settling cylinder's
  // prism, tutorials/settlingCylinder): a column of solid-surface particles on the fill's
  // lattice rows. The slab's lattice with its images is a fixed point along z only if the
  // surface particles are mirrored as the fluid is: the fluid beside the column near a plane
  // would otherwise see surface particles on its side of the plane and none beyond it, and
  // be shifted towards the plane (measured there before: a 3-D motion grew from the planes
  // beside the prism). Also the list walk against the brute force with surface particles.
  const geometry::BoxDomain slab = surfaceColumnSlab();
  test::Store s = surfaceColumnStore(slab);
  const sph::PeriodicBox<double> box = test::periodicBox(slab);
  const test::PreparedParticles pp(std::move(s), box, delta0);
  const double factor = 1e-5;
  const auto shift = displacement(pp, factor, delta0, &box);
  const auto c = pp.store.cview();
  double worstZ = 0, largestX = 0;
  for (Index i = 0; i < pp.store.size(); ++i) {
    if (c.kind[i] != particles::ParticleKind::fluid)
      continue;
    worstZ = std::max(worstZ, std::abs(shift.view()[i].z) / factor);
    largestX = std::max(largestX, std::abs(shift.view()[i].x) / factor);
  }
  std::printf("[shifting] surface column through the symmetry planes: max |d_z| %.2e, max |d_x| %.2e (units of "
              "beta |u|max dt)\n", worstZ, largestX);
  EXPECT_LT(worstZ, 1e-10) << "the images of the surface particles complete the lattice along z";
  EXPECT_GT(largestX, 1e-3) << "the column, off the lattice, must shift its fluid neighbours";
  EXPECT_LT(compareWithBruteForce(pp, factor, delta0, &box).worst, 1e-12);
}

// The same column with its explicit mirror images beyond the planes within R (as
// gcsphMeshSolids writes them, solids/SymmetryPlaneImages.hpp): the shift is the one
// without them (the mirrors of the column inside the box are those points already; summing
// both counted the body twice beside the planes: the x-shift of its fluid neighbours
// doubled).
TEST(Shifting, ABodysExplicitMirrorImagesAreNotCountedTwice)
{
  const geometry::BoxDomain slab = surfaceColumnSlab();
  const test::Store plain = surfaceColumnStore(slab);
  const auto c = plain.cview();
  std::vector<Index> column;
  std::vector<Vec3d> images;
  for (Index i = 0; i < plain.size(); ++i)
    if (c.kind[i] == particles::ParticleKind::solidSurface)
      for (const double z : {-c.position[i].z, 0.8 - c.position[i].z})
        if (std::abs(z - 0.2) < 0.2 + 3 * delta0) {
          column.push_back(i);
          images.push_back({c.position[i].x, c.position[i].y, z});
        }
  ASSERT_EQ(images.size(), 2u * 10 * 3) << "3 of the 4 layers lie within R = 3 delta0 of each plane";
  // Every particle, then a copy of each image's partner moved to the image (dS 0).
  const Index n = plain.size();
  std::vector<Index> picked(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) picked[std::size_t(i)] = i;
  picked.insert(picked.end(), column.begin(), column.end());
  test::Store withImages = particles::selectParticles(plain, picked);
  auto w = withImages.view();
  for (std::size_t k = 0; k < images.size(); ++k) {
    w.position[n + Index(k)] = images[k];
    w.area[n + Index(k)] = 0.0;
  }
  const sph::PeriodicBox<double> box = test::periodicBox(slab);
  const test::PreparedParticles a(test::Store(plain, parallel::Backend::cpu), box, delta0);
  const test::PreparedParticles b(std::move(withImages), box, delta0);
  const double factor = 1e-5;
  const auto shiftA = displacement(a, factor, delta0, &box), shiftB = displacement(b, factor, delta0, &box);
  // The fluid particles by position (the two sorts order them alike: same cells, same order).
  std::vector<std::pair<Vec3d, Vec3d>> fa, fb;
  for (Index i = 0; i < a.store.size(); ++i)
    if (a.store.cview().kind[i] == particles::ParticleKind::fluid)
      fa.push_back({a.store.cview().position[i], shiftA.view()[i]});
  for (Index i = 0; i < b.store.size(); ++i)
    if (b.store.cview().kind[i] == particles::ParticleKind::fluid)
      fb.push_back({b.store.cview().position[i], shiftB.view()[i]});
  ASSERT_EQ(fa.size(), fb.size());
  double worst = 0, largest = 0;
  for (std::size_t k = 0; k < fa.size(); ++k) {
    ASSERT_EQ(fa[k].first, fb[k].first);
    worst = std::max(worst, norm(fa[k].second - fb[k].second) / factor);
    largest = std::max(largest, norm(fa[k].second) / factor);
  }
  EXPECT_LT(worst, 1e-12 * std::max(largest, 1.0));
  EXPECT_GT(largest, 1e-3);
  EXPECT_LT(compareWithBruteForce(b, factor, delta0, &box).worst, 1e-12);
}
