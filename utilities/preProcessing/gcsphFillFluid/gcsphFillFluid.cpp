// gcsphFillFluid: the initial particles of a box case.
//
// Reads system/particleDict (domain box, delta0, fluid regions), constant/boundaryConditions
// (each face: noSlip | movingWall | symmetry | periodic) and constant/transportProperties
// (rho0), and writes 0/lagrangian/fluid and 0/lagrangian/boundary: a lattice of fluid
// particles at the cell centres min + (i + 1/2) delta0 (the first layer delta0/2 from each
// wall), and one layer of wall and symmetry particles on the non-periodic faces, with
// normals and areas (geometry/BoxLattice.hpp documents edges and corners), followed by the
// wall sites' mirror images within R = support delta0 (system/sphSchemes; 3 delta0 without)
// beyond the symmetry faces where particleDict says `wallImages yes` (geometry/WallImages.hpp;
// area 0, kind wall; default no: they let a checkerboard grow at the wall/symmetry edges,
// measured there). Every particle
// gets the mass rho0 delta0^3, density rho0 and pressure 0 (NUMERICS.md, Notation).
// 0/ is written under a temporary name and renamed when complete; an existing 0/ is only
// replaced with -overwrite.
//
// With rigid bodies (constant/solidsDict exists), gcsphMeshSolids runs first: it writes
// 0/solids and the bodies' solidSurface particles to 0/lagrangian/boundary. This fill then
// requires both (and that 0/solids matches solidsDict), removes every lattice particle
// closer than the fluid gap delta0/2 to a body (solids/FluidCarving.hpp: the gap the
// lattice keeps at the walls), and writes the boundary cloud as the wall and symmetry
// layer followed by the solidSurface particles it found, unchanged (so running it again,
// with -overwrite, gives the same 0/), and 0/solids as it was. A 0/ holding only
// gcsphMeshSolids' output is replaced without -overwrite; one with a fluid cloud needs it.
// Without constant/solidsDict nothing of this happens.
//
// Disorder (particleDict `disorder a; disorderSeed s;`, default 0 and 1): each fluid
// particle is moved by a seeded random vector of components in [-a, a] delta0, never into
// the walls' gap delta0/2 (geometry/LatticeDisorder.hpp), before the carving at bodies.
// A region's `packing n` puts n^3 particles in each of its cells (geometry/BoxLattice.hpp).
// etc/particleDict annotates every entry.
#include "core/Banner.hpp"
#include "core/CaseDirectory.hpp"
#include "core/CommandLine.hpp"
#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "core/TimeFolderWriter.hpp"
#include "geometry/BoxDomainReader.hpp"
#include "geometry/BoxLattice.hpp"
#include "geometry/LatticeDisorder.hpp"
#include "geometry/SupportRadius.hpp"
#include "geometry/WallImages.hpp"
#include "particles/CloudIO.hpp"
#include "particles/ParticleSelection.hpp"
#include "particles/ParticleStore.hpp"
#include "solids/FluidCarving.hpp"
#include "solids/PlacedBody.hpp"
#include "solids/SolidsDict.hpp"
#include "solids/SolidsState.hpp"

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>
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

// What gcsphMeshSolids left in 0/: the bodies (solidsDict, checked against 0/solids) and
// their surface particles.
struct Solids {
  solids::SolidsDict dict;
  Store surface{parallel::Backend::cpu, 0};  // the solidSurface particles of 0/lagrangian/boundary
};

Solids readSolids(const core::CaseDirectory& caseDir)
{
  Solids s;
  s.dict = solids::readSolidsDict(caseDir);
  const std::filesystem::path zero = caseDir.timePath("0");
  const std::filesystem::path stateFile = solids::solidsStatePath(zero);
  const std::string meshFirst = "run gcsphMeshSolids first (it writes the bodies of " + s.dict.file + " to 0/)";
  if (!std::filesystem::is_regular_file(stateFile))
    throw core::Error(s.dict.file + " exists but " + stateFile.string() + " does not: " + meshFirst);
  const std::vector<solids::BodyRecord> state = solids::readSolidsState(stateFile);
  const auto stale = [&](const std::string& why) {
    return core::Error(stateFile.string() + " does not match " + s.dict.file + " (" + why +
                       "): run gcsphMeshSolids -overwrite again");
  };
  if (state.size() != s.dict.bodies.size())
    throw stale(std::to_string(state.size()) + " bodies against " + std::to_string(s.dict.bodies.size()));
  for (std::size_t b = 0; b < state.size(); ++b) {
    const solids::RigidBody& d = s.dict.bodies[b].body;
    const solids::RigidBody& r = state[b].body;
    if (r.name != d.name) throw stale("body " + std::to_string(b) + " is '" + r.name + "', not '" + d.name + "'");
    const bool turned = !r.state.orientation.coeffs().isApprox(d.state.orientation.coeffs(), 1e-14);
    if (r.state.position != d.state.position || turned || r.volume != d.volume || r.density != d.density)
      throw stale("body '" + d.name + "' has another shape, density or pose");
  }

  if (!std::filesystem::is_regular_file(particles::cloudPath(zero, "boundary") / "positions"))
    throw core::Error("no " + particles::cloudPath(zero, "boundary").string() + ": " + meshFirst);
  const Store boundary = particles::readCloud<double>(zero, "boundary", particles::CloudLayout::boundary);
  const auto v = boundary.cview();
  std::vector<Index> keep;
  for (Index i = 0; i < v.n; ++i) {
    if (v.kind[i] != particles::ParticleKind::solidSurface) continue;
    if (v.bodyId[i] < 0 || std::size_t(v.bodyId[i]) >= s.dict.bodies.size())
      throw stale("surface particle " + std::to_string(i) + " of the boundary cloud has bodyId " +
                  std::to_string(v.bodyId[i]));
    keep.push_back(i);
  }
  if (keep.empty())
    throw core::Error(particles::cloudPath(zero, "boundary").string() + " holds no solidSurface particle: " +
                      meshFirst);
  s.surface = particles::selectParticles(boundary, keep);
  return s;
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
  geometry::checkParticleDictKeys(particleDict);

  const geometry::BoxDomain domain = geometry::readBoxDomain(particleDict, boundaryConditions);
  const std::vector<geometry::BoxRegion> regions = geometry::readFluidRegions(particleDict);
  const double delta0 = particleDict.get<double>("delta0");
  const double rho0 = transport.get<double>("rho0");
  if (!(rho0 > 0.0))
    throw core::FatalIOError(transport.where(), "rho0 must be positive, got " + std::to_string(rho0), "rho0");
  const core::WriteFormat format =
      core::parseWriteFormat(particleDict.getEnumOrDefault("writeFormat", {"ascii", "binary"}, "binary"));

  const std::filesystem::path zero = caseDir.timePath("0");
  const bool withSolids = std::filesystem::exists(solids::solidsDictPath(caseDir));
  // With solids, 0/ holds gcsphMeshSolids' output: replaced freely until it has fluid.
  const bool filled = withSolids ? std::filesystem::exists(particles::cloudPath(zero, "fluid"))
                                 : std::filesystem::exists(zero);
  if (filled && !cl.given("overwrite"))
    throw core::Error((withSolids ? particles::cloudPath(zero, "fluid") : zero).string() +
                      " exists: gcsphFillFluid does not replace it unless given -overwrite");
  const std::optional<Solids> bodies = withSolids ? std::optional<Solids>(readSolids(caseDir)) : std::nullopt;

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
  const geometry::BoundaryLayer faces = at("delta0", [&] { return geometry::boundaryLayer(domain, delta0); });
  // With particleDict `wallImages yes` (default no: geometry/WallImages.hpp says why), the
  // wall sites' mirror images within R = support delta0 (system/sphSchemes) beyond the
  // symmetry faces, after the faces' layer.
  const geometry::BoundaryLayer layer =
      particleDict.getOrDefault<bool>("wallImages", false)
          ? geometry::withWallImages(domain, faces, geometry::readSupportFactor(caseDir) * delta0)
          : faces;
  const std::size_t images = layer.position.size() - faces.position.size();
  geometry::FluidLattice lattice =
      at("fluidRegions", [&] { return geometry::fillFluidRegions(domain, regions, delta0); });
  const double amplitude = particleDict.getOrDefault<double>("disorder", 0.0);
  const std::int64_t seed = particleDict.getOrDefault<std::int64_t>("disorderSeed", 1);
  if (seed < 0)
    throw core::FatalIOError(particleDict.findEntry("disorderSeed")->where, "disorderSeed must be non-negative",
                             "disorderSeed");
  const geometry::LatticeDisorder disorder{amplitude, static_cast<std::uint64_t>(seed)};
  at("disorder", [&] {
    geometry::disorderLattice(lattice.position, domain, delta0, disorder);
    return 0;
  });
  std::optional<solids::FluidCarving> carving;
  if (bodies) {
    std::vector<solids::PlacedBody> placed;
    for (const auto& b : bodies->dict.bodies) placed.emplace_back(b);
    carving = solids::carveFluid(lattice.position, placed, solids::fluidGap(delta0));
    geometry::FluidLattice kept;
    for (std::size_t i = 0; i < lattice.position.size(); ++i) {
      if (!carving->keep[i]) continue;
      kept.position.push_back(lattice.position[i]);
      kept.velocity.push_back(lattice.velocity[i]);
      kept.region.push_back(lattice.region[i]);
    }
    lattice = std::move(kept);
  }

  const double mass = rho0 * delta0 * delta0 * delta0;
  const Store fluid = makeStore(lattice.position, lattice.velocity,
                                std::vector(lattice.position.size(), particles::ParticleKind::fluid), rho0, mass);
  std::vector<particles::ParticleKind> boundaryKinds;
  for (const auto k : layer.kind)
    boundaryKinds.push_back(k == geometry::BoundarySiteKind::wall ? particles::ParticleKind::wall
                                                                  : particles::ParticleKind::symmetry);
  const Store layerStore =
      makeStore(layer.position, layer.velocity, boundaryKinds, rho0, mass, &layer.normal, &layer.area);
  // With bodies: the walls, then the bodies' surface particles (walls get X = N = 0).
  const Store boundary = bodies ? particles::concatenate<double>({&layerStore, &bodies->surface}) : layerStore;

  core::TimeFolderWriter writer(caseDir, "0");
  particles::writeCloud(writer.path(), "fluid", fluid, particles::CloudLayout::fluid, format, "0");
  particles::writeCloud(writer.path(), "boundary", boundary, particles::CloudLayout::boundary, format, "0");
  if (bodies)  // as gcsphMeshSolids wrote it
    std::filesystem::copy_file(solids::solidsStatePath(zero), solids::solidsStatePath(writer.path()));
  writer.commit();

  std::size_t walls = 0, symmetries = 0;
  for (const auto k : faces.kind) (k == geometry::BoundarySiteKind::wall ? walls : symmetries)++;
  log.settings("Settings of system/particleDict", particleDict.settingsUsed());
  log.settings("Settings of constant/boundaryConditions", boundaryConditions.settingsUsed());
  log.settings("Settings of constant/transportProperties", transport.settingsUsed());
  if (bodies) log.settings("Settings of constant/solidsDict", bodies->dict.settings);
  log.info("Domain " + vec(domain.min) + " - " + vec(domain.max) + ", delta0 " + (std::ostringstream() << delta0).str());
  if (disorder.amplitude > 0)
    log.info("Fluid lattice disordered: each component moved by up to " +
             (std::ostringstream() << disorder.amplitude).str() + " delta0 (seed " + std::to_string(disorder.seed) +
             "), none into the walls' gap delta0/2");
  for (int f = 0; f < 6; ++f)
    log.info("  face " + std::string(geometry::faceNames[f]) + ": " +
             std::string(geometry::faceConditionName(domain.faces[f].type)) +
             (domain.faces[f].type == geometry::FaceCondition::movingWall ? " U " + vec(domain.faces[f].wallVelocity)
                                                                          : std::string()));
  log.info("Particles written to " + zero.string() + " (" + std::string(core::writeFormatName(format)) + ")");
  log.info("  fluid     " + std::to_string(lattice.position.size()));
  log.info("  wall      " + std::to_string(walls));
  log.info("  symmetry  " + std::to_string(symmetries));
  if (images > 0)
    log.info("  wall images beyond the symmetry faces " + std::to_string(images) +
             " (dS = 0, each taking its partner's values)");
  if (bodies) {
    log.info("  solid     " + std::to_string(bodies->surface.size()) + " (from gcsphMeshSolids, kept)");
    log.info("  total     " + std::to_string(lattice.position.size() + layer.position.size() + bodies->surface.size()));
    log.info("Fluid particles closer than the gap delta0/2 = " +
             (std::ostringstream() << solids::fluidGap(delta0)).str() + " to a body removed: " +
             std::to_string(carving->removed()));
    for (std::size_t b = 0; b < bodies->dict.bodies.size(); ++b)
      log.info("  body '" + bodies->dict.bodies[b].body.name + "' removed " +
               std::to_string(carving->removedByBody[b]));
  } else {
    log.info("  total     " + std::to_string(lattice.position.size() + layer.position.size()));
  }
  log.info("End");
  return 0;
}

}  // namespace

int main(int argc, char* argv[])
{
  return core::runMain(argc, argv, run);
}
