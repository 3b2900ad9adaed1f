// gcsphMeshSolids: the rigid bodies of a case at time 0 (NUMERICS.md "Solids (2.6)").
//
// Reads constant/solidsDict (the bodies: solids/SolidsDict.hpp), system/particleDict
// (delta0, the domain box), constant/boundaryConditions and constant/transportProperties
// (rho0). Checks that every body lies inside the domain at least the fluid gap delta0/2
// from each face, a flat face parallel to a domain face at least delta0 from it, or lies
// on a symmetry face with a flat face covering its section, and that no two bodies
// overlap (solids/BodyPlacementChecks.hpp), samples each body's surface at delta0
// (geometry::Shape::sampleSurface) less the faces that lie on a symmetry plane (the body
// continues through it: solids/SymmetryPlaneFaces.hpp) and places the samples
// (x = position + q X, n = q N with X, N the body-frame position and normal), and writes
//   0/lagrangian/boundary  the solidSurface particles, body by body (bodyId = the body's
//                          index in solidsDict): n, dS, bodyPosition X, bodyNormal N, the
//                          rigid-body velocity (33) u_s + omega_s x (x - x_cg), p = 0,
//                          rho = rho0 and the mass rho0 delta0^3 of every particle
//                          (NUMERICS.md, Notation; as gcsphFillFluid gives its walls);
//   0/solids               the bodies' state (solids/SolidsState.hpp), loads zero;
//   VTK/solids_<body>_0.vtp  each body's surface as polygons (skipped without VTK).
// Then gcsphFillFluid fills the fluid around them (and keeps these particles). 0/ is
// written under a temporary name and renamed when complete; an existing 0/ is replaced
// only with -overwrite (and then holds no fluid until gcsphFillFluid runs again).
#include "core/Banner.hpp"
#include "core/CaseDirectory.hpp"
#include "core/CommandLine.hpp"
#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "core/TimeFolderWriter.hpp"
#include "geometry/BoxDomainReader.hpp"
#include "geometry/SupportRadius.hpp"
#include "particles/CloudIO.hpp"
#include "particles/ParticleStore.hpp"
#include "solids/BodyPlacementChecks.hpp"
#include "solids/BodySurfacePolygons.hpp"
#include "solids/FluidCarving.hpp"
#include "solids/PlacedBody.hpp"
#include "solids/PlanarConstraint.hpp"
#include "solids/SolidsDict.hpp"
#include "solids/SolidsState.hpp"
#include "solids/SymmetryPlaneFaces.hpp"
#include "solids/SymmetryPlaneImages.hpp"
#if defined(GCSPH_HAVE_VTK)
#include "io/SurfaceVtp.hpp"
#endif

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>
#include <sstream>

using namespace gcsph;

namespace {

using Store = particles::ParticleStore<double>;

std::string num(double v, int precision = 6)
{
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

std::string vec(const Eigen::Vector3d& x)
{
  std::string s = "(";  // appended, not "(" + ...: GCC 12 warns falsely (-Wrestrict) on that
  s += num(x.x()) + " " + num(x.y()) + " " + num(x.z()) + ")";
  return s;
}

Vec3d toVec3(const Eigen::Vector3d& x)
{
  return Vec3d{x.x(), x.y(), x.z()};
}

Eigen::Vector3d toEigen(const Vec3d& x)
{
  return {x.x, x.y, x.z};
}

// The surface particles of every body, body by body (each body one contiguous range).
struct SurfaceParticles {
  Store store{parallel::Backend::cpu, 0};
  std::vector<Index> count;        // per body
  std::vector<double> sampledArea;  // per body, sum of dS
  std::vector<solids::SymmetryPlaneSampling> onSymmetryPlanes; // per body: the faces left out
  std::vector<Index> images;        // per body: mirror images across those planes (dS = 0)
};

SurfaceParticles sampleBodies(const solids::SolidsDict& solids, const geometry::BoxDomain& domain, double delta0,
                              double rho0, double mass, double reach)
{
  // A face lying on a symmetry plane gets no particles: the body continues through the
  // plane (solids/SymmetryPlaneFaces.hpp says why); the samples within the support of such
  // a plane get mirror images beyond it (solids/SymmetryPlaneImages.hpp).
  std::vector<geometry::SurfaceSamples> samples;
  SurfaceParticles out;
  Index total = 0;
  for (const auto& b : solids.bodies) {
    const solids::PlacedBody placed(b);
    solids::SymmetryPlaneSampling s = solids::withoutSymmetryPlaneFaces(placed, b.shape->sampleSurface(delta0), domain);
    const geometry::SurfaceSamples images = solids::symmetryPlaneImages(placed, b.body, s, domain, reach);
    out.images.push_back(static_cast<Index>(images.size()));
    for (std::size_t i = 0; i < images.size(); ++i)
      s.kept.add(toEigen(images.position[i]), toEigen(images.normal[i]), images.area[i]);
    samples.push_back(std::move(s.kept));
    s.kept = {};
    out.onSymmetryPlanes.push_back(std::move(s));
    total += static_cast<Index>(samples.back().size());
  }
  out.store.resize(total);
  out.store.setBodyFrame(true);
  auto v = out.store.view();
  Index k = 0;
  for (std::size_t b = 0; b < solids.bodies.size(); ++b) {
    const solids::RigidBody& body = solids.bodies[b].body;
    const solids::PlacedBody placed(solids.bodies[b]);
    const geometry::SurfaceSamples& s = samples[b];
    const Eigen::Quaterniond& q = body.state.orientation;
    for (std::size_t i = 0; i < s.size(); ++i, ++k) {
      const Eigen::Vector3d X = placed.bodyFromShape(toEigen(s.position[i]));
      const Eigen::Vector3d N = toEigen(s.normal[i]);
      const Eigen::Vector3d x = body.state.position + q * X;
      const Eigen::Vector3d n = q * N;
      // (33): u_i = u_s + omega_s x (r_i - r_cg)
      const Eigen::Vector3d u = body.state.velocity + body.state.angularVelocity.cross(x - body.state.position);
      v.position[k] = toVec3(x);
      v.velocity[k] = toVec3(u);
      v.rho[k] = rho0;
      v.p[k] = 0.0;
      v.mass[k] = mass;
      v.kind[k] = particles::ParticleKind::solidSurface;
      v.normal[k] = toVec3(n);
      v.area[k] = s.area[i];
      v.bodyId[k] = static_cast<std::int32_t>(b);
      v.bodyPosition[k] = toVec3(X);
      v.bodyNormal[k] = toVec3(N);
    }
    out.count.push_back(static_cast<Index>(s.size()));
    out.sampledArea.push_back(s.totalArea());
  }
  return out;
}

#if defined(GCSPH_HAVE_VTK)
void writeSurfaces(const std::filesystem::path& vtkDir, const solids::SolidsDict& solids, double delta0,
                   core::Log& log)
{
  for (std::size_t id = 0; id < solids.bodies.size(); ++id) {
    const solids::BodyDefinition& b = solids.bodies[id];
    io::SurfacePolygons s;
    solids::appendBodySurface(s, solids::PlacedBody(b), static_cast<std::int32_t>(id), delta0);
    const std::filesystem::path file = vtkDir / ("solids_" + b.body.name + "_0.vtp");
    io::writeSurfaceVtp(file, s);
    log.info("  surface of '" + b.body.name + "' written to " + file.string());
  }
}
#endif

int run(int argc, char* argv[])
{
  core::CommandLine cl("gcsphMeshSolids",
                       "Samples the surface of each body of constant/solidsDict with particles at delta0 and writes "
                       "them to 0/lagrangian/boundary, the bodies' state to 0/solids and their surfaces to VTK/.");
  core::po::options_description own("gcsphMeshSolids options");
  own.add_options()("overwrite", "replace an existing 0/ folder");
  cl.addOptions(own);
  if (auto rc = cl.parseOrExit(argc, argv)) return *rc;

  const core::CaseDirectory caseDir(cl.casePath());
  if (cl.showBanner()) std::cout << core::Banner::collect("gcsphMeshSolids", caseDir.root(), "cpu").str();
  core::Log log(std::cout);

  const auto particleDict = core::Dictionary::read(caseDir.systemPath("particleDict"));
  const auto boundaryConditions = core::Dictionary::read(caseDir.constantPath("boundaryConditions"));
  const auto transport = core::Dictionary::read(caseDir.constantPath("transportProperties"));
  // disorder and disorderSeed are gcsphFillFluid's (etc/particleDict).
  geometry::checkParticleDictKeys(particleDict);
  const geometry::BoxDomain domain = geometry::readBoxDomain(particleDict, boundaryConditions);
  const double delta0 = particleDict.get<double>("delta0");
  if (!(delta0 > 0.0))
    throw core::FatalIOError(particleDict.findEntry("delta0")->where, "delta0 must be positive, got " + num(delta0),
                             "delta0");
  const double rho0 = transport.get<double>("rho0");
  if (!(rho0 > 0.0))
    throw core::FatalIOError(transport.where(), "rho0 must be positive, got " + num(rho0), "rho0");
  const core::WriteFormat format =
      core::parseWriteFormat(particleDict.getEnumOrDefault("writeFormat", {"ascii", "binary"}, "binary"));

  const solids::SolidsDict solids = solids::readSolidsDict(caseDir);
  const double gap = solids::fluidGap(delta0);
  solids::checkInsideDomain(solids.bodies, domain, delta0);
  solids::checkNoOverlap(solids.bodies, delta0);

  const std::filesystem::path zero = caseDir.timePath("0");
  if (std::filesystem::exists(zero) && !cl.given("overwrite"))
    throw core::Error(zero.string() + " exists: gcsphMeshSolids does not replace it unless given -overwrite");

  // The support radius R = support delta0 of system/sphSchemes (the solver's default 3 where
  // the case has none): the reach of the mirror images across symmetry planes.
  const double support = geometry::readSupportFactor(caseDir);
  const double mass = rho0 * delta0 * delta0 * delta0;
  const SurfaceParticles surface = sampleBodies(solids, domain, delta0, rho0, mass, support * delta0);
  std::vector<solids::BodyRecord> records;
  for (const auto& b : solids.bodies) records.push_back(b.record());

  core::TimeFolderWriter writer(caseDir, "0");
  particles::writeCloud(writer.path(), "boundary", surface.store, particles::CloudLayout::boundary, format, "0");
  solids::writeSolidsState(solids::solidsStatePath(writer.path()), records, "0");
  writer.commit();

  log.settings("Settings of system/particleDict", particleDict.settingsUsed());
  log.settings("Settings of constant/boundaryConditions", boundaryConditions.settingsUsed());
  log.settings("Settings of constant/transportProperties", transport.settingsUsed());
  log.settings("Settings of constant/solidsDict", solids.settings);
  log.info("delta0 " + num(delta0) + ", fluid gap delta0/2 = " + num(gap) + ", gravity " + vec(solids.gravity));
  for (std::size_t b = 0; b < solids.bodies.size(); ++b) {
    const solids::BodyDefinition& d = solids.bodies[b];
    const solids::RigidBody& r = d.body;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(r.inertiaBody);
    const double exactArea = d.shape->surfaceArea();
    const double sampled = surface.sampledArea[b];
    log.info("Body " + std::to_string(b) + " '" + r.name + "': shape " + d.shapeType + ", " + d.shape->describe() +
             ", motion " + solids::motionName(r.motion) +
             (solids::isPlanar(r.planeNormal) ? " in the plane normal to " + vec(r.planeNormal) + " (planarMotion)" : ""));
    log.info("  volume " + num(r.volume) + " m^3, density " + num(r.density) + " kg/m^3, mass " + num(r.mass) + " kg");
    log.info("  centre of mass " + vec(r.state.position) + " (world), " + vec(d.shapeCentre) + " (shape coordinates)");
    log.info("  principal moments of inertia " + vec(principal.eigenvalues()) + " kg m^2");
    const solids::SymmetryPlaneSampling& planes = surface.onSymmetryPlanes[b];
    const double left = planes.totalDroppedArea();
    if (planes.dropped == 0) {
      log.info("  surface particles " + std::to_string(surface.count[b]) + ", sampled area " + num(sampled) +
               " m^2, exact " + num(exactArea) + " m^2 (" + num(100.0 * (sampled - exactArea) / exactArea, 3) + " %)");
    } else {
      std::string faces;
      for (int f = 0; f < 6; ++f)
        if (planes.droppedArea[std::size_t(f)] > 0.0)
          faces += (faces.empty() ? "" : ", ") + std::string(geometry::faceNames[std::size_t(f)]) + " " +
                   num(planes.droppedArea[std::size_t(f)]) + " m^2";
      log.info("  faces on symmetry planes, not sampled (the body continues through the plane): " + faces);
      if (surface.images[b] > 0)
        log.info("  mirror images across those planes of the surface particles within R = " + num(support * delta0) +
                 " m of them: " + std::to_string(surface.images[b]) + " (dS = 0: no load; solids/SymmetryPlaneImages.hpp)");
      else
        log.info("  no mirror images across those planes: the body's motion does not keep its reflection "
                 "(fixed, or planarMotion along the plane's normal, does)");
      log.info("  surface particles " + std::to_string(surface.count[b]) + ", sampled area " + num(sampled) +
               " m^2, exact " + num(exactArea - left) + " m^2 (" +
               num(100.0 * (sampled + left - exactArea) / exactArea, 3) + " %; the whole surface " + num(exactArea) +
               " m^2 less " + num(left) + " m^2 on symmetry planes)");
    }
    log.info("  projected area " + num(d.projectedArea) + " m^2, characteristic length " + num(d.characteristicLength) +
             " m");
  }
  log.info("Particles written to " + zero.string() + "/lagrangian/boundary (" +
           std::string(core::writeFormatName(format)) + "): solidSurface " + std::to_string(surface.store.size()));
  log.info("Bodies written to " + solids::solidsStatePath(zero).string());
#if defined(GCSPH_HAVE_VTK)
  writeSurfaces(caseDir.root() / "VTK", solids, delta0, log);
#else
  log.info("  (this build has no VTK: no surface files written)");
#endif
  log.info("Next: gcsphFillFluid fills the fluid around the bodies");
  log.info("End");
  return 0;
}

}  // namespace

int main(int argc, char* argv[])
{
  return core::runMain(argc, argv, run);
}
