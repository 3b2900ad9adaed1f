// gcsphCheckParticles: OpenFOAM's checkMesh for a particle set.
//
// Reads a time folder (default: the latest) of a case, sorts the fluid and boundary
// particles by cell, builds the neighbour list at the support radius of system/sphSchemes,
// runs the correction pass (B of (10), Bhat of (11), with their fallbacks) and applies the
// corrected operators to test fields whose answer is known:
//   a random LINEAR field f = c + g.x            : grad^c f must equal g        (exact, (10))
//   a random QUADRATIC field f = c + g.x + x.A.x : lap^c f must equal 2 tr(A)   (exact, (11))
// and the uncorrected operators (7) and Morris' Laplacian beside them. Per particle kind it
// prints the count, neighbours per particle, the fallbacks and the worst errors. On a
// periodic axis the test fields are constant along that axis (a linear field is not
// periodic). Particles whose correction fell back are reported and left out of the maxima.
// Mirror images beyond the symmetry faces have a row of their own, outside the totals and
// the tolerances (the solver gives them their partners' values).
// With -gradientTolerance / -laplacianTolerance the exit code says whether the corrected
// operators met them (for regression scripts).
#include "core/Banner.hpp"
#include "core/CaseDirectory.hpp"
#include "core/CommandLine.hpp"
#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "geometry/BoxDomainReader.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/ParallelFor.hpp"
#include "particles/CloudIO.hpp"
#include "particles/ParticleStore.hpp"
#include "sph/CorrectedGradient.hpp"
#include "sph/CorrectedLaplacian.hpp"
#include "sph/CorrectionTensors.hpp"
#include "sph/MirrorPartners.hpp"
#include "sph/MorrisLaplacian.hpp"
#include "sph/NeighbourSearch.hpp"
#include "sph/QuinticKernel.hpp"
#include "sph/RawGradient.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>

using namespace gcsph;

namespace {

struct Options {
  core::CaseDirectory caseDir;
  std::string timeName;
  parallel::Exec exec;
  double gradientTolerance = -1;   // < 0: not checked
  double laplacianTolerance = -1;  // < 0: not checked
  unsigned seed = 1;
};

template <class Real>
struct Volume {
  parallel::Span<const Real> mass, rho;
  parallel::Span<Real> volume;
  GCSPH_HD void operator()(Index i) const { volume[i] = mass[i] / rho[i]; }
};

struct KindReport {
  Index count = 0;
  Index minNeighbours = 1 << 30, maxNeighbours = 0;
  double sumNeighbours = 0;
  Index fallbackB = 0, fallbackBhat = 0;
  double gradCorrected = 0, gradRaw = 0, lapCorrected = 0, lapRaw = 0;
  Index worstGrad = -1, worstLap = -1;
};

std::string sci(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", v);
  return buf;
}

template <class Real>
int check(const Options& opt, const core::Dictionary& particleDict, const core::Dictionary& bcDict,
          const core::Dictionary& schemes, core::Log& log)
{
  using V3 = Vec3<Real>;
  const parallel::Exec& exec = opt.exec;
  const double delta0 = particleDict.get<double>("delta0");
  const double support = schemes.getOrDefault<double>("support", 3.0);
  schemes.getEnumOrDefault("kernel", {"quintic"}, "quintic");
  const geometry::BoxDomain domain = geometry::readBoxDomain(particleDict, bcDict);

  sph::PeriodicBox<Real> box;
  box.lower = domain.min.cast<Real>();
  box.length = domain.length().cast<Real>();
  for (int a = 0; a < 3; ++a) box.periodic[a] = domain.periodic(a);
  const Real R = static_cast<Real>(support * delta0);
  const sph::QuinticKernel<Real> kernel(R / sph::QuinticKernel<Real>::kappa);

  // Read, move to the back-end, sort by cell.
  const std::filesystem::path timeDir = opt.caseDir.timePath(opt.timeName);
  particles::ParticleStore<Real> store(particles::readFluidAndBoundary<Real>(timeDir), exec.backend);
  const Index n = store.size();
  sph::NeighbourSearch<Real> search(exec, box, R);
  {
    const parallel::Span<const Index> perm = search.sort(store.position().cview());
    parallel::DeviceArray<Index> permutation(exec.backend, perm.size());
    parallel::copyBytes(exec.backend, permutation.data(), exec.backend, perm.data(), permutation.bytes());
    store.reorder(exec, permutation);
  }
  const auto positions = store.position().cview();
  search.buildCsr(positions);
  const auto nv = search.csr(positions);

  parallel::DeviceArray<Real> volume(exec.backend, n);
  parallel::parallelFor(exec, n, Volume<Real>{store.mass().cview(), store.rho().cview(), volume.view()});
  parallel::DeviceArray<sph::SymTensor3<Real>> b(exec.backend, n), bhat(exec.backend, n);
  parallel::DeviceArray<std::int32_t> flags(exec.backend, n);
  const sph::ParticleRange all = sph::ParticleRange::all(n);
  sph::computeCorrectionTensors<Real>(
      exec, kernel, nv, volume.cview(), all, {b.view(), bhat.view(), flags.view()}, search.workspace());
  const sph::OperatorFields<Real> fields{volume.cview(), b.cview(), bhat.cview()};

  // Test fields about the domain centre (keeps float round-off small), constant along
  // periodic axes.
  std::mt19937 rng(opt.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3d centre = (domain.min + domain.max) * 0.5;
  const double L = std::max({domain.length().x, domain.length().y, domain.length().z});
  Vec3d g{u(rng), u(rng), u(rng)};
  double A[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = r; c < 3; ++c) A[r][c] = A[c][r] = u(rng) / L;
  for (int a = 0; a < 3; ++a)
    if (domain.periodic(a)) {
      g[a] = 0;
      for (int c = 0; c < 3; ++c) A[a][c] = A[c][a] = 0;
    }
  const double c0 = u(rng);
  double normA = 0;
  for (auto& row : A)
    for (double v : row) normA += v * v;
  normA = std::sqrt(normA);
  const double exactLap = 2 * (A[0][0] + A[1][1] + A[2][2]);

  const std::vector<V3> xh = store.position().toHost();
  std::vector<Real> lin(n), quad(n);
  for (Index i = 0; i < n; ++i) {
    const Vec3d x = xh[i].template cast<double>() - centre;
    lin[i] = static_cast<Real>(c0 + dot(g, x));
    double q = c0 + dot(g, x);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) q += x[r] * A[r][c] * x[c];
    quad[i] = static_cast<Real>(q);
  }
  const parallel::DeviceArray<Real> linD(exec.backend, lin), quadD(exec.backend, quad);
  parallel::DeviceArray<V3> gradC(exec.backend, n), gradR(exec.backend, n), gradQ(exec.backend, n);
  parallel::DeviceArray<Real> lapC(exec.backend, n), lapR(exec.backend, n);
  sph::correctedGradient<Real>(exec, kernel, nv, fields, linD.cview(), all, gradC.view());
  sph::rawGradient<Real>(exec, kernel, nv, volume.cview(), linD.cview(), all, gradR.view());
  sph::correctedGradient<Real>(exec, kernel, nv, fields, quadD.cview(), all, gradQ.view());
  sph::correctedLaplacian<Real>(exec, kernel, nv, fields, quadD.cview(), gradQ.cview(), all, lapC.view());
  sph::morrisLaplacian<Real>(exec, kernel, nv, volume.cview(), quadD.cview(), all, lapR.view());
  parallel::synchronize(exec);

  // Per-kind report on the host.
  const auto kinds = store.kind().toHost();
  const auto flagsH = flags.toHost();
  const auto gC = gradC.toHost(), gR = gradR.toHost();
  const auto lC = lapC.toHost(), lR = lapR.toHost();
  const std::vector<Index> neighbourCounts = search.csrList().neighbourCounts();
  const double gNorm = std::max(norm(g), 1e-300);
  const double lapScale = std::max(2 * normA, 1e-300);
  // Mirror images (boundary particles beyond a symmetry face, written by gcsphFillFluid and
  // gcsphMeshSolids) get a row of their own: the solver gives them their partners' values
  // (sph/MirrorPartners.hpp), so their own corrections neither count as fallbacks nor enter
  // the tolerances (one far beyond a plane has few neighbours).
  constexpr int imageRow = particles::lastParticleKind + 1;
  std::array<bool, 6> symmetryFace{};
  for (int f = 0; f < 6; ++f)
    symmetryFace[std::size_t(f)] = domain.faces[std::size_t(f)].type == geometry::FaceCondition::symmetry;
  const sph::MirrorPlanes<double> planes = sph::mirrorPlanesOf<double>(symmetryFace, domain.min, domain.max);
  const auto isImage = [&](Index i) {
    return sph::mayHaveMirrorPartner(kinds[i]) && planes.beyond(xh[i].template cast<double>(), 1e-3 * delta0);
  };
  KindReport reports[imageRow + 1];
  for (Index i = 0; i < n; ++i) {
    KindReport& r = reports[isImage(i) ? imageRow : static_cast<int>(kinds[i])];
    ++r.count;
    const Index nn = neighbourCounts[static_cast<std::size_t>(i)];
    r.minNeighbours = std::min(r.minNeighbours, nn);
    r.maxNeighbours = std::max(r.maxNeighbours, nn);
    r.sumNeighbours += nn;
    if (flagsH[i] & sph::fallbackFlagB) ++r.fallbackB;
    if (flagsH[i] & sph::fallbackFlagBhat) ++r.fallbackBhat;
    const double eR = norm(gR[i].template cast<double>() - g) / gNorm;
    r.gradRaw = std::max(r.gradRaw, eR);
    r.lapRaw = std::max(r.lapRaw, std::abs(static_cast<double>(lR[i]) - exactLap) / lapScale);
    if (!(flagsH[i] & sph::fallbackFlagB)) {
      const double e = norm(gC[i].template cast<double>() - g) / gNorm;
      if (!(e <= r.gradCorrected)) r.worstGrad = i;
      r.gradCorrected = std::isnan(e) ? INFINITY : std::max(r.gradCorrected, e);
    }
    if (!(flagsH[i] & (sph::fallbackFlagB | sph::fallbackFlagBhat))) {
      const double e = std::abs(static_cast<double>(lC[i]) - exactLap) / lapScale;
      if (!(e <= r.lapCorrected)) r.worstLap = i;
      r.lapCorrected = std::isnan(e) ? INFINITY : std::max(r.lapCorrected, e);
    }
  }

  static const char* kindNames[] = {"fluid", "wall", "symmetry", "solidSurface", "mirror image"};
  std::ostringstream os;
  os << "Operator check of time " << opt.timeName << " (" << n << " particles, support " << support << " delta0 = " << R
     << ", " << (sizeof(Real) == 4 ? "float" : "double") << ", back-end " << parallel::backendName(exec.backend)
     << ")\n";
  os << "    relative errors: gradient |grad f - g|/|g| on a linear field, Laplacian |lap f - 2 tr A|/(2 |A|) on a "
        "quadratic field\n";
  char line[256];
  std::snprintf(line, sizeof line, "    %-12s %8s %17s %9s %9s %11s %11s %11s %11s\n", "kind", "count",
                "neighbours", "B fallbk", "Bh fallbk", "grad corr", "grad raw", "lap corr", "lap raw");
  os << line;
  double worstGrad = 0, worstLap = 0;
  Index countedB = 0, countedBhat = 0;
  for (int k = 0; k <= imageRow; ++k) {
    const KindReport& r = reports[k];
    if (r.count == 0) continue;
    char nb[64];
    std::snprintf(nb, sizeof nb, "%d/%.1f/%d", r.minNeighbours, r.sumNeighbours / r.count, r.maxNeighbours);
    std::snprintf(line, sizeof line, "    %-12s %8d %17s %9d %9d %11s %11s %11s %11s\n", kindNames[k], r.count, nb,
                  r.fallbackB, r.fallbackBhat, sci(r.gradCorrected).c_str(), sci(r.gradRaw).c_str(),
                  sci(r.lapCorrected).c_str(), sci(r.lapRaw).c_str());
    os << line;
    if (k != imageRow) {
      worstGrad = std::max(worstGrad, r.gradCorrected);
      worstLap = std::max(worstLap, r.lapCorrected);
      countedB += r.fallbackB;
      countedBhat += r.fallbackBhat;
    }
    for (const Index w : {r.worstGrad, r.worstLap})
      if (w >= 0 && (w == r.worstGrad ? r.gradCorrected : r.lapCorrected) > 1e-6) {
        const Vec3d x = xh[w].template cast<double>();
        os << "      worst " << (w == r.worstGrad ? "gradient" : "Laplacian") << " at " << kindNames[k]
           << " particle (" << x.x << " " << x.y << " " << x.z << ")\n";
      }
  }
  os << "    neighbours: min/mean/max; fallbacks B " << countedB << ", Bhat " << countedBhat
     << " (particles with a fallback are left out of the corrected maxima; mirror images beyond the symmetry faces, "
        "which take their partners' values in the solver, not counted)\n";
  log.raw(os.str());

  int rc = 0;
  if (opt.gradientTolerance >= 0 && !(worstGrad <= opt.gradientTolerance)) {
    log.warning("corrected gradient error " + sci(worstGrad) + " exceeds -gradientTolerance " +
                sci(opt.gradientTolerance));
    rc = 1;
  }
  if (opt.laplacianTolerance >= 0 && !(worstLap <= opt.laplacianTolerance)) {
    log.warning("corrected Laplacian error " + sci(worstLap) + " exceeds -laplacianTolerance " +
                sci(opt.laplacianTolerance));
    rc = 1;
  }
  return rc;
}

int run(int argc, char* argv[])
{
  core::CommonOptions common;
  common.times = true;
  common.backend = true;
  common.threads = true;
  core::CommandLine cl("gcsphCheckParticles",
                       "Checks a particle set as checkMesh checks a mesh: neighbours per particle, correction "
                       "fallbacks, and the exactness of the corrected gradient and Laplacian on linear and quadratic "
                       "fields, per particle kind.",
                       common);
  core::po::options_description own("gcsphCheckParticles options");
  own.add_options()("precision", core::po::value<std::string>()->default_value("double"), "float | double")(
      "gradientTolerance", core::po::value<double>(), "exit 1 if the corrected gradient's max error exceeds this")(
      "laplacianTolerance", core::po::value<double>(), "exit 1 if the corrected Laplacian's max error exceeds this")(
      "seed", core::po::value<unsigned>()->default_value(1), "seed of the random test fields");
  cl.addOptions(own);
  if (auto rc = cl.parseOrExit(argc, argv)) return *rc;

  Options opt{core::CaseDirectory(cl.casePath()), {}, parallel::Exec{}, -1, -1, 1};
  opt.exec.backend = parallel::parseBackend(cl.backend().value_or("auto"));
  const std::string precision = cl.get<std::string>("precision");
  if (precision != "float" && precision != "double")
    throw core::Error("-precision: expected float or double, got '" + precision + "'");
  if (cl.given("gradientTolerance")) opt.gradientTolerance = cl.get<double>("gradientTolerance");
  if (cl.given("laplacianTolerance")) opt.laplacianTolerance = cl.get<double>("laplacianTolerance");
  opt.seed = cl.get<unsigned>("seed");
  if (cl.timeRanges()) {
    const auto times = opt.caseDir.selectTimes(*cl.timeRanges());
    opt.timeName = times.back().name;
  } else {
    opt.timeName = opt.caseDir.latestTime().name;
  }

  if (cl.showBanner())
    std::cout << core::Banner::collect("gcsphCheckParticles", opt.caseDir.root(),
                                       std::string(parallel::backendName(opt.exec.backend)) + ": " +
                                           parallel::describeDevice(opt.exec.backend))
                     .str();
  core::Log log(std::cout);
  const auto particleDict = core::Dictionary::read(opt.caseDir.systemPath("particleDict"));
  const auto bcDict = core::Dictionary::read(opt.caseDir.constantPath("boundaryConditions"));
  const auto schemes = core::Dictionary::read(opt.caseDir.systemPath("sphSchemes"));
  const int rc = precision == "float" ? check<float>(opt, particleDict, bcDict, schemes, log)
                                      : check<double>(opt, particleDict, bcDict, schemes, log);
  log.settings("Settings of system/sphSchemes", schemes.settingsUsed());
  log.info("End");
  return rc;
}

}  // namespace

int main(int argc, char* argv[])
{
  return core::runMain(argc, argv, run);
}
