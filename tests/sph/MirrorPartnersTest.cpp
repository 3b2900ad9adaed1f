// Boundary particles beyond a symmetry plane take their mirror partner's values
// (sph/MirrorPartners.hpp), on every back-end: each image finds the particle of its kind
// at its reflection through the cell list after a sort (also across the edge of two
// planes), none is found for an image without one or with a partner of another kind, and
// the copy gives the image the partner's p and rho and clears its fallback flag, and the
// partner's acceleration reflected along the flipped axes, touching nothing else; in a slab thinner than the support (symmetry faces z = 0 and z = T) an
// image of an image finds the particle inside the box, not the image it reflects to first.
// A kernel source: the functors run on the back-end.
#include "common/Backends.hpp"
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/ParallelFor.hpp"
#include "sph/MirrorPartners.hpp"
#include "sph/NeighbourSearch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace gcsph;
using particles::ParticleKind;

namespace {

class MirrorPartners : public ::testing::TestWithParam<parallel::Backend> {
protected:
  void SetUp() override { GCSPH_SKIP_IF_UNAVAILABLE(GetParam()); }
};

// The particles sorted by cell as the solver's store is (the cell list needs the sorted
// order), their partners found, then the copies run: p and rho, and a = (p, 2p, 3p) of each
// particle reflected into its images. All on the back-end; the results on the host, sorted.
struct MirrorRun {
  std::vector<Vec3d> x, a0, a;
  std::vector<ParticleKind> kind;
  std::vector<double> p, rho;
  std::vector<Index> partner;
  std::vector<std::int32_t> flips, fellBack;

  MirrorRun(const parallel::Exec& exec, const sph::PeriodicBox<double>& box, double R, sph::MirrorPlanes<double> planes,
            double tolerance, const std::vector<Vec3d>& x_, const std::vector<ParticleKind>& kind_,
            const std::vector<double>& p_, const std::vector<double>& rho_)
  {
    const Index n = static_cast<Index>(x_.size());
    sph::NeighbourSearch<double> search(exec, box, R);
    parallel::DeviceArray<Vec3d> x0(exec.backend, x_), xs(exec.backend, n);
    parallel::DeviceArray<ParticleKind> k0(exec.backend, kind_), ks(exec.backend, n);
    parallel::DeviceArray<double> p0(exec.backend, p_), ps(exec.backend, n), r0(exec.backend, rho_), rs(exec.backend, n);
    const auto perm = search.sort(x0.cview());
    parallel::gather(exec, x0.cview(), perm, xs.view());
    parallel::gather(exec, k0.cview(), perm, ks.view());
    parallel::gather(exec, p0.cview(), perm, ps.view());
    parallel::gather(exec, r0.cview(), perm, rs.view());
    const auto cells = search.cellWalk(xs.cview());
    parallel::DeviceArray<Index> partnerD(exec.backend, n);
    parallel::DeviceArray<std::int32_t> flipsD(exec.backend, n);
    planes.positions = xs.cview();
    parallel::parallelFor(exec, n,
                          sph::FindMirrorPartner<double>{ks.cview(), planes, cells.grid, cells.cellStart, tolerance,
                                                         partnerD.view(), flipsD.view()});
    parallel::DeviceArray<std::int32_t> fellBackD(exec.backend, std::vector<std::int32_t>(std::size_t(n), 1));
    parallel::parallelFor(exec, n,
                          sph::CopyFromMirrorPartner<double>{partnerD.cview(), ps.view(), rs.view(), fellBackD.view()});
    for (const double q : ps.toHost()) a0.push_back({q, 2 * q, 3 * q});
    parallel::DeviceArray<Vec3d> accel(exec.backend, a0);
    parallel::parallelFor(exec, n,
                          sph::CopyMirroredAcceleration<double>{partnerD.cview(), flipsD.cview(), accel.view()});
    x = xs.toHost();
    kind = ks.toHost();
    p = ps.toHost();
    rho = rs.toHost();
    partner = partnerD.toHost();
    flips = flipsD.toHost();
    fellBack = fellBackD.toHost();
    a = accel.toHost();
  }
};

} // namespace

TEST_P(MirrorPartners, ImagesFindTheirPartnersAndTakeTheirValues)
{
  const parallel::Exec exec{GetParam()};
  const double d = 0.1, R = 0.3; // the spacing (for the tolerance) and the support radius
  // Box [0,1] x [0,1] x [0,0.4], symmetry faces z = 0 and x = 1 (an edge along y).
  sph::PeriodicBox<double> box;
  box.lower = {0, 0, 0};
  box.length = {1, 1, 0.4};
  sph::MirrorPlanes<double> planes; // z = 0 (fluid above) and x = 1 (fluid below)
  planes.count = 2;
  planes.axis[0] = 2;
  planes.coordinate[0] = 0;
  planes.side[0] = 1;
  planes.axis[1] = 0;
  planes.coordinate[1] = 1;
  planes.side[1] = -1;
  struct P {
    Vec3d x;
    ParticleKind kind;
    double p;
  };
  std::vector<P> in;
  for (int k = 0; k < 40; ++k) // fluid filler (never matched)
    in.push_back({{0.05 + 0.1 * (k % 10), 0.05 + 0.1 * (k / 10), 0.05}, ParticleKind::fluid, -1.0});
  // Sources inside the box (p tags 10 + k) and their images: across z = 0, across x = 1,
  // across both (the edge).
  const std::vector<Vec3d> sources = {{0.31, 0.52, 0.05}, {0.47, 0.2, 0.15}, {0.95, 0.6, 0.05}, {0.83, 0.13, 0.25}};
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const ParticleKind kind = k % 2 == 0 ? ParticleKind::solidSurface : ParticleKind::wall;
    const Vec3d s = sources[k];
    in.push_back({s, kind, 10.0 + double(k)});
    in.push_back({{s.x, s.y, -s.z}, kind, 0.0});                 // across z = 0
    if (s.x > 1 - R) {
      in.push_back({{2 - s.x, s.y, s.z}, kind, 0.0});            // across x = 1
      in.push_back({{2 - s.x, s.y, -s.z}, kind, 0.0});           // across the edge
    }
  }
  in.push_back({{0.6, 0.6, -0.05}, ParticleKind::solidSurface, 0.0}); // no partner
  in.push_back({{0.31, 0.52, -0.1}, ParticleKind::wall, 0.0});        // a partner of another kind only
  in.push_back({{0.31, 0.52, 0.1}, ParticleKind::solidSurface, 7.0});
  const Index n = static_cast<Index>(in.size());

  std::vector<Vec3d> x;
  std::vector<ParticleKind> kind;
  std::vector<double> p, rho;
  for (const P& q : in) {
    x.push_back(q.x);
    kind.push_back(q.kind);
    p.push_back(q.p);
    rho.push_back(1000 + q.p);
  }
  const MirrorRun run(exec, box, R, planes, 1e-3 * d, x, kind, p, rho);
  const auto& hx = run.x;
  const auto& hk = run.kind;
  const auto& hp = run.p;
  const auto& hr = run.rho;
  const auto& hpart = run.partner;
  const auto& hf = run.fellBack;
  const auto& ha = run.a;
  const auto& a0 = run.a0;
  const auto& hflips = run.flips;
  int images = 0, matched = 0;
  for (Index i = 0; i < n; ++i) {
    const Vec3d xi = hx[std::size_t(i)];
    const bool beyond = xi.z < 0 || xi.x > 1;
    if (!beyond || hk[std::size_t(i)] == ParticleKind::fluid) {
      EXPECT_EQ(hpart[std::size_t(i)], -1) << "not an image: " << xi.x << " " << xi.y << " " << xi.z;
      EXPECT_EQ(hf[std::size_t(i)], 1) << "untouched";
      EXPECT_EQ(ha[std::size_t(i)], a0[std::size_t(i)]) << "untouched";
      continue;
    }
    ++images;
    const Vec3d y{xi.x > 1 ? 2 - xi.x : xi.x, xi.y, xi.z < 0 ? -xi.z : xi.z};
    const Index j = hpart[std::size_t(i)];
    bool expected = false;
    for (Index k = 0; k < n; ++k)
      expected = expected || (hk[std::size_t(k)] == hk[std::size_t(i)] && norm(hx[std::size_t(k)] - y) < 1e-12);
    if (!expected) {
      EXPECT_EQ(j, -1) << "no partner of its kind at " << y.x << " " << y.y << " " << y.z;
      EXPECT_EQ(hp[std::size_t(i)], 0.0);
      EXPECT_EQ(hf[std::size_t(i)], 1);
      continue;
    }
    ++matched;
    ASSERT_GE(j, 0) << "image at " << xi.x << " " << xi.y << " " << xi.z;
    EXPECT_LT(norm(hx[std::size_t(j)] - y), 1e-12);
    EXPECT_EQ(hk[std::size_t(j)], hk[std::size_t(i)]);
    EXPECT_EQ(hp[std::size_t(i)], hp[std::size_t(j)]);
    EXPECT_GE(hp[std::size_t(i)], 10.0) << "a source's tag";
    EXPECT_EQ(hr[std::size_t(i)], hr[std::size_t(j)]);
    EXPECT_EQ(hf[std::size_t(i)], 0) << "the image did not fall back";
    const int expectedFlips = (xi.x > 1 ? 1 : 0) | (xi.z < 0 ? 4 : 0);
    EXPECT_EQ(hflips[std::size_t(i)], expectedFlips);
    const Vec3d aj = ha[std::size_t(j)];
    EXPECT_EQ(ha[std::size_t(i)], (Vec3d{xi.x > 1 ? -aj.x : aj.x, aj.y, xi.z < 0 ? -aj.z : aj.z}));
  }
  EXPECT_EQ(images, 4 + 2 + 2 + 2) << "4 across z, 2 across x, 2 across the edge, the two without a partner";
  EXPECT_EQ(matched, 4 + 2 + 2);
}

TEST_P(MirrorPartners, AnImageOfAnImageInAThinSlabFindsTheParticleInsideTheBox)
{
  const parallel::Exec exec{GetParam()};
  const double d = 0.1, R = 0.3, T = 0.2; // a slab of two layers between symmetry faces
  sph::PeriodicBox<double> box;
  box.lower = {0, 0, 0};
  box.length = {1, 1, T};
  sph::MirrorPlanes<double> planes;
  planes.count = 2;
  planes.axis[0] = planes.axis[1] = 2;
  planes.coordinate[0] = 0;
  planes.side[0] = 1;
  planes.coordinate[1] = T;
  planes.side[1] = -1;
  // Wall sites at z = 0.05 (p 10) and 0.15 (p 11) and their unfolded images z' = 2kT +- z
  // within R of the slab: -0.05, 0.35, 0.45 and 0.25, -0.15, -0.25 (0.45 and -0.25 are
  // images of images: two reflections back into the slab).
  std::vector<Vec3d> x;
  std::vector<double> p;
  for (const double z : {0.05, -0.05, 0.35, 0.45}) {
    x.push_back({0.5, 0.5, z});
    p.push_back(z == 0.05 ? 10.0 : 0.0);
  }
  for (const double z : {0.15, 0.25, -0.15, -0.25}) {
    x.push_back({0.3, 0.5, z});
    p.push_back(z == 0.15 ? 11.0 : 0.0);
  }
  const Index n = static_cast<Index>(x.size());
  const MirrorRun run(exec, box, R, planes, 1e-3 * d, x, std::vector<ParticleKind>(x.size(), ParticleKind::wall), p, p);
  const auto& hx = run.x;
  const auto& hp = run.p;
  const auto& hpart = run.partner;
  const auto& hflips = run.flips;
  for (Index i = 0; i < n; ++i) {
    const Vec3d xi = hx[std::size_t(i)];
    const bool in = xi.z > 0 && xi.z < T;
    if (in) {
      EXPECT_EQ(hpart[std::size_t(i)], -1);
      continue;
    }
    const Index j = hpart[std::size_t(i)];
    ASSERT_GE(j, 0) << "image at z = " << xi.z;
    const double zj = hx[std::size_t(j)].z;
    EXPECT_TRUE(zj > 0 && zj < T) << "the image at z = " << xi.z << " took the particle at z = " << zj;
    EXPECT_EQ(hp[std::size_t(i)], xi.x == 0.5 ? 10.0 : 11.0) << "z = " << xi.z;
    // Two reflections (z = 0.45, -0.25) flip z twice: no flip; one flips it.
    const bool twice = std::abs(xi.z - 0.45) < 1e-12 || std::abs(xi.z + 0.25) < 1e-12;
    EXPECT_EQ(hflips[std::size_t(i)], twice ? 0 : 4) << "z = " << xi.z;
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, MirrorPartners, ::testing::ValuesIn(test::allBackends()), test::backendParamName);
