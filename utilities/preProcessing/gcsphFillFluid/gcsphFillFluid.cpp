// gcsphFillFluid: the initial particles of a box case.
//
// Reads system/particleDict (domain box, delta0, fluid regions), constant/boundaryConditions
// (each face: noSlip | movingWall | symmetry | periodic) and constant/transportProperties
// (rho0), and writes 0/lagrangian/fluid and 0/lagrangian/boundary: a lattice of fluid
// particles at the cell centres min + (i + 1/2) delta0 (the first layer delta0/2 from each
// wall), and one layer of wall and symmetry particles on the non-periodic faces, with
// normals and areas (geometry/BoxLattice.hpp documents edges and corners). Every particle
// gets the mass rho0 delta0^3, density rho0 and pressure 0 (NUMERICS.md, Notation).
// 0/ is written under a temporary name and renamed when complete; an existing 0/ is only
// replaced with -overwrite.
#include "core/Banner.hpp"
#include "core/CaseDirectory.hpp"
#include "core/CommandLine.hpp"
#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "core/TimeFolderWriter.hpp"
#include "geometry/BoxDomainReader.hpp"
#include "geometry/BoxLattice.hpp"
#include "particles/CloudIO.hpp"
#include "particles/ParticleStore.hpp"

#include <iostream>
#include <sstream>

using namespace gcsph;

namespace {

using Store = particles::ParticleStore<double>;

// A cloud at rest pressure and reference density, every particle of mass rho0 delta0^3.
// Fluid particles pass no normals or areas (they are zero).
Store makeStore(const std::vector<Vec3d>& position, const std::vector<Vec3d>& velocity,
                const std::vector<particles::ParticleKind>& kind, double rho0, double mass,
                const std::vector<Vec3d>* normal = nullptr, const std::vector<double>* area = nullptr)
{
  const Index n = static_cast<Index>(position.size());
  Store s(parallel::Backend::cpu, n);
  auto v = s.view();
  for (Index i = 0; i < n; ++i) {
    v.position[i] = position[i];
    v.velocity[i] = velocity[i];
    v.rho[i] = rho0;
    v.p[i] = 0.0;
    v.mass[i] = mass;
    v.kind[i] = kind[i];
    v.normal[i] = normal ? (*normal)[i] : Vec3d{};
    v.area[i] = area ? (*area)[i] : 0.0;
    v.bodyId[i] = -1;
  }
  return s;
}

std::string vec(const Vec3d& x)
{
  std::ostringstream os;
  os << "(" << x.x << " " << x.y << " " << x.z << ")";
  return os.str();
}

int run(int argc, char* argv[])
{
  core::CommandLine cl("gcsphFillFluid",
                       "Fills the fluid regions of system/particleDict with a lattice of spacing delta0 and places one "
                       "layer of wall and symmetry particles on the faces of constant/boundaryConditions; writes 0/.");
  core::po::options_description own("gcsphFillFluid options");
  own.add_options()("overwrite", "replace an existing 0/ folder");
  cl.addOptions(own);
  if (auto rc = cl.parseOrExit(argc, argv)) return *rc;

  const core::CaseDirectory caseDir(cl.casePath());
  if (cl.showBanner()) std::cout << core::Banner::collect("gcsphFillFluid", caseDir.root(), "cpu").str();
  core::Log log(std::cout);

  const auto particleDict = core::Dictionary::read(caseDir.systemPath("particleDict"));
  const auto boundaryConditions = core::Dictionary::read(caseDir.constantPath("boundaryConditions"));
  const auto transport = core::Dictionary::read(caseDir.constantPath("transportProperties"));
  particleDict.checkKeys({"domain", "delta0", "fluidRegions", "writeFormat"});

  const geometry::BoxDomain domain = geometry::readBoxDomain(particleDict, boundaryConditions);
  const std::vector<geometry::BoxRegion> regions = geometry::readFluidRegions(particleDict);
  const double delta0 = particleDict.get<double>("delta0");
  const double rho0 = transport.get<double>("rho0");
  if (!(rho0 > 0.0))
    throw core::FatalIOError(transport.where(), "rho0 must be positive, got " + std::to_string(rho0), "rho0");
  const core::WriteFormat format =
      core::parseWriteFormat(particleDict.getEnumOrDefault("writeFormat", {"ascii", "binary"}, "binary"));

  const std::filesystem::path zero = caseDir.timePath("0");
  if (std::filesystem::exists(zero) && !cl.given("overwrite"))
    throw core::Error(zero.string() + " exists: gcsphFillFluid does not replace it unless given -overwrite");

  // Errors of the layout are reported at the entry that caused them: delta0 (not dividing
  // the box) or fluidRegions (overlap, outside the box, empty).
  const auto at = [&](std::string_view key, const auto& step) {
    try {
      return step();
    } catch (const core::FatalIOError&) {
      throw;
    } catch (const core::Error& e) {
      throw core::FatalIOError(particleDict.findEntry(key)->where, e.what(), std::string(key));
    }
  };
  const geometry::BoundaryLayer layer = at("delta0", [&] { return geometry::boundaryLayer(domain, delta0); });
  const geometry::FluidLattice lattice =
      at("fluidRegions", [&] { return geometry::fillFluidRegions(domain, regions, delta0); });

  const double mass = rho0 * delta0 * delta0 * delta0;
  const Store fluid = makeStore(lattice.position, lattice.velocity,
                                std::vector(lattice.position.size(), particles::ParticleKind::fluid), rho0, mass);
  std::vector<particles::ParticleKind> boundaryKinds;
  for (const auto k : layer.kind)
    boundaryKinds.push_back(k == geometry::BoundarySiteKind::wall ? particles::ParticleKind::wall
                                                                  : particles::ParticleKind::symmetry);
  const Store boundary =
      makeStore(layer.position, layer.velocity, boundaryKinds, rho0, mass, &layer.normal, &layer.area);

  core::TimeFolderWriter writer(caseDir, "0");
  particles::writeCloud(writer.path(), "fluid", fluid, particles::CloudLayout::fluid, format, "0");
  particles::writeCloud(writer.path(), "boundary", boundary, particles::CloudLayout::boundary, format, "0");
  writer.commit();

  std::size_t walls = 0, symmetries = 0;
  for (const auto k : layer.kind) (k == geometry::BoundarySiteKind::wall ? walls : symmetries)++;
  log.settings("Settings of system/particleDict", particleDict.settingsUsed());
  log.settings("Settings of constant/boundaryConditions", boundaryConditions.settingsUsed());
  log.settings("Settings of constant/transportProperties", transport.settingsUsed());
  log.info("Domain " + vec(domain.min) + " - " + vec(domain.max) + ", delta0 " + (std::ostringstream() << delta0).str());
  for (int f = 0; f < 6; ++f)
    log.info("  face " + std::string(geometry::faceNames[f]) + ": " +
             std::string(geometry::faceConditionName(domain.faces[f].type)) +
             (domain.faces[f].type == geometry::FaceCondition::movingWall ? " U " + vec(domain.faces[f].wallVelocity)
                                                                          : std::string()));
  log.info("Particles written to " + zero.string() + " (" + std::string(core::writeFormatName(format)) + ")");
  log.info("  fluid     " + std::to_string(lattice.position.size()));
  log.info("  wall      " + std::to_string(walls));
  log.info("  symmetry  " + std::to_string(symmetries));
  log.info("  total     " + std::to_string(lattice.position.size() + layer.position.size()));
  log.info("End");
  return 0;
}

}  // namespace

int main(int argc, char* argv[])
{
  return core::runMain(argc, argv, run);
}
