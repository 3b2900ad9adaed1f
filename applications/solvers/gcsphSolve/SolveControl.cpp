#include "SolveControl.hpp"

#include "core/Error.hpp"
#include "geometry/BoxDomainReader.hpp"
#include "sph/CellGrid.hpp"
#include "sph/TimeStepControl.hpp"

#include <cmath>
#include <filesystem>
#include <string>

namespace gcsph::solve {

CaseDictionaries CaseDictionaries::read(const core::CaseDirectory& caseDir)
{
  return CaseDictionaries{core::Dictionary::read(caseDir.systemPath("controlDict")),
                          core::Dictionary::read(caseDir.systemPath("sphSchemes")),
                          core::Dictionary::read(caseDir.constantPath("transportProperties")),
                          core::Dictionary::read(caseDir.constantPath("boundaryConditions")),
                          core::Dictionary::read(caseDir.systemPath("particleDict")),
                          std::filesystem::exists(caseDir.constantPath("g"))
                              ? std::optional<core::Dictionary>(core::Dictionary::read(caseDir.constantPath("g")))
                              : std::nullopt};
}

namespace {

Vec3d vec(const std::array<double, 3>& a)
{
  return Vec3d{a[0], a[1], a[2]};
}

void positive(const core::Dictionary& d, const char* key, double v, bool allowZero = false)
{
  if (!(allowZero ? v >= 0 : v > 0) || !std::isfinite(v))
    throw core::FatalIOError(
        d.findEntry(key) ? d.findEntry(key)->where : d.where(),
        std::string(key) + " must be " + (allowZero ? "non-negative" : "positive") + ", got " + std::to_string(v), key);
}

} // namespace

SolveControl readSolveControl(const CaseDictionaries& d)
{
  SolveControl c;
  const core::Dictionary& cd = d.controlDict;
  cd.checkKeys({"startFrom", "startTime", "endTime", "deltaT", "writeControl", "writeInterval", "writeFormat",
                "timePrecision", "writeInBackground", "precision", "backend", "writeVTK", "maxDensityVariation"});
  c.startFromLatest = cd.getEnumOrDefault("startFrom", {"startTime", "latestTime"}, "startTime") == "latestTime";
  c.startTime = cd.getOrDefault<double>("startTime", 0.0);
  c.endTime = cd.get<double>("endTime");
  const core::DictionaryEntry* dtEntry = cd.findEntry("deltaT");
  if (dtEntry && !dtEntry->isDict() && dtEntry->value.size() == 1 &&
      dtEntry->value.front().kind == core::DictionaryItem::Kind::word) {
    cd.getEnum("deltaT", {"auto"});
    c.autoDeltaT = true;
  } else if (dtEntry) {
    c.autoDeltaT = false;
    c.fluid.dt = cd.get<double>("deltaT");
    positive(cd, "deltaT", c.fluid.dt);
  } else {
    cd.getOrDefault("deltaT", "auto");
  }
  c.writeControl = cd.getEnumOrDefault("writeControl", {"timeStep", "runTime"}, "timeStep") == "runTime"
                       ? WriteControl::runTime
                       : WriteControl::timeStep;
  c.writeInterval = cd.get<double>("writeInterval");
  positive(cd, "writeInterval", c.writeInterval);
  if (c.writeControl == WriteControl::timeStep && c.writeInterval != std::floor(c.writeInterval))
    throw core::FatalIOError(cd.findEntry("writeInterval")->where,
                             "writeInterval must be a whole number of steps with writeControl timeStep",
                             "writeInterval");
  c.writeFormat = core::parseWriteFormat(cd.getEnumOrDefault("writeFormat", {"ascii", "binary"}, "ascii"));
  c.timePrecision = cd.getOrDefault<int>("timePrecision", 6);
  if (c.timePrecision < 1 || c.timePrecision > 17)
    throw core::FatalIOError(cd.findEntry("timePrecision")->where, "timePrecision must lie in [1, 17]",
                             "timePrecision");
  c.writeInBackground = cd.getOrDefault<bool>("writeInBackground", true);
  c.doublePrecision = cd.getEnumOrDefault("precision", {"float", "double"}, "double") == "double";
  c.backend = cd.getEnumOrDefault("backend", {"cpu", "cuda", "auto"}, "auto");
  cd.getOrDefault<bool>("writeVTK", false);
  c.fluid.densityLimit = cd.getOrDefault<double>("maxDensityVariation", 0.1);
  positive(cd, "maxDensityVariation", c.fluid.densityLimit);

  const core::Dictionary& s = d.sphSchemes;
  s.checkKeys({"kernel", "support", "gradientCorrection", "laplacianCorrection", "massCorrection", "shifting",
               "courantFactor", "expectedMaxSpeed", "minEigenRatioB", "minPivotRatioBhat", "wallViscousTerm",
               "velocityDerivatives", "correctionTensors", "neighbourCellsPerSupport", "neighbourList",
               "neighbourListSkin", "specialisedKernels", "symmetryPlanes"});
  s.getEnumOrDefault("kernel", {"quintic"}, "quintic");
  c.fluid.support = s.getOrDefault<double>("support", 3.0);
  positive(s, "support", c.fluid.support);
  if (!s.getOrDefault<bool>("gradientCorrection", true))
    throw core::FatalIOError(s.findEntry("gradientCorrection")->where,
                             "gradientCorrection no: gcsphSolve runs the gradient-corrected scheme only (NUMERICS.md); "
                             "set it to yes",
                             "gradientCorrection");
  // no: Bhat = I (sph/CorrectionSettings.hpp says what the Laplacian is then).
  c.fluid.correction.laplacianCorrection = s.getOrDefault<bool>("laplacianCorrection", true);
  c.fluid.Gamma = s.found("massCorrection") ? s.subDict("massCorrection").getOrDefault<double>("Gamma", 1.0)
                                            : s.getOrDefault<double>("massCorrection/Gamma", 1.0);
  if (s.found("massCorrection"))
    s.subDict("massCorrection").checkKeys({"Gamma"});
  c.fluid.beta = s.found("shifting") ? s.subDict("shifting").getOrDefault<double>("beta", 0.01)
                                     : s.getOrDefault<double>("shifting/beta", 0.01);
  if (s.found("shifting")) {
    const core::Dictionary& sh = s.subDict("shifting");
    sh.checkKeys({"beta", "boundaries"});
    c.fluid.shiftMirror = sh.getEnumOrDefault("boundaries", {"mirror", "particles"}, "mirror") == "mirror";
  }
  {
    const std::string w = s.getEnumOrDefault("wallViscousTerm", {"boundary", "fluidMean", "none"}, "boundary");
    c.fluid.wallViscousTerm = w == "boundary"    ? sph::WallViscousTerm::boundary
                              : w == "fluidMean" ? sph::WallViscousTerm::fluidMean
                                                 : sph::WallViscousTerm::none;
  }
  // The fluid's sums at the symmetry planes (FluidSolverSettings::mirrorSymmetryPlanes).
  c.fluid.mirrorSymmetryPlanes = s.getEnumOrDefault("symmetryPlanes", {"layer", "mirror"}, "layer") == "mirror";
  // Where grad^c u and lap^c u are summed (FluidSolverSettings::velocityInCorrectionPass):
  // the same to round-off, a choice of speed per back-end.
  c.fluid.velocityInCorrectionPass =
      s.getEnumOrDefault("velocityDerivatives", {"ownPass", "correctionPass"}, "ownPass") == "correctionPass";
  // B, Bhat and V at every stage or once per step (FluidSolverSettings::correctionsPerStep).
  c.fluid.correctionsPerStep =
      s.getEnumOrDefault("correctionTensors", {"perStage", "perStep"}, "perStage") == "perStep";
  // Cells of the neighbour search per support radius (sph/CellGrid.hpp): speed only.
  c.fluid.neighbourCellsPerSupport =
      s.getOrDefault<int>("neighbourCellsPerSupport", sph::defaultCellsPerSupport);
  if (c.fluid.neighbourCellsPerSupport < 1 || c.fluid.neighbourCellsPerSupport > sph::maxCellsPerSupport)
    throw core::FatalIOError(s.findEntry("neighbourCellsPerSupport")->where,
                             "neighbourCellsPerSupport must be 1 to " + std::to_string(sph::maxCellsPerSupport) +
                                 " (cells of the neighbour search per support radius, a speed choice; default " +
                                 std::to_string(sph::defaultCellsPerSupport) + ")",
                             "neighbourCellsPerSupport");
  // Kernels specialised on the scene (sph/FluidSolverSettings.hpp): speed only.
  {
    const std::string layout = s.getEnumOrDefault("neighbourList", {"auto", "rows", "slices"}, "auto");
    if (layout != "auto")
      c.fluid.neighbourListLayout = layout == "rows" ? sph::NeighbourListLayout::rows : sph::NeighbourListLayout::slices;
  }
  // The neighbour list's skin in delta0 (sph/FluidSolverSettings.hpp): kept over the steps
  // until a particle has moved half of it; speed only (the same pairs within R).
  c.fluid.neighbourListSkin = s.getOrDefault<double>("neighbourListSkin", 0.0);
  if (!(c.fluid.neighbourListSkin >= 0 && c.fluid.neighbourListSkin <= 1))
    throw core::FatalIOError(s.findEntry("neighbourListSkin")->where,
                             "neighbourListSkin must be 0 to 1 (in delta0: the stored neighbour list holds the pairs "
                             "within R + skin and is rebuilt once a particle has moved half the skin; 0, the default, "
                             "rebuilds it every step)",
                             "neighbourListSkin");
  c.fluid.specialisedKernels = s.getOrDefault<bool>("specialisedKernels", true);
  const double courant = s.getOrDefault<double>("courantFactor", 0.1);
  c.fluid.correction.minEigenRatioB = s.getOrDefault<double>("minEigenRatioB", 1e-3);
  c.fluid.correction.minPivotRatioBhat = s.getOrDefault<double>("minPivotRatioBhat", 1e-5);

  const core::Dictionary& t = d.transportProperties;
  t.checkKeys({"rho0", "nu", "cs", "gamma"});
  c.fluid.rho0 = t.get<double>("rho0");
  positive(t, "rho0", c.fluid.rho0);
  c.fluid.nu = t.get<double>("nu");
  positive(t, "nu", c.fluid.nu, true);
  c.fluid.cs = t.get<double>("cs");
  positive(t, "cs", c.fluid.cs);
  c.fluid.gamma = t.getOrDefault<double>("gamma", 7.0);
  positive(t, "gamma", c.fluid.gamma);
  if (d.g) {
    // constant/g: the gravitational acceleration; on the fluid only with applyToFluid
    // (NUMERICS.md: the paper never applies it to the fluid; the solids get it through (28)).
    d.g->checkKeys({"g", "applyToFluid"});
    const Vec3d g = vec(d.g->get<std::array<double, 3>>("g"));
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(g[a]))
        throw core::FatalIOError(d.g->findEntry("g")->where, "g must be finite", "g");
    if (d.g->getOrDefault<bool>("applyToFluid", false))
      c.fluid.gFluid = g;
  }

  c.domain = geometry::readBoxDomain(d.particleDict, d.boundaryConditions);
  c.fluid.delta0 = d.particleDict.get<double>("delta0");
  positive(d.particleDict, "delta0", c.fluid.delta0);
  c.fluid.lower = c.domain.min;
  c.fluid.upper = c.domain.max;
  for (int a = 0; a < 3; ++a)
    c.fluid.periodic[static_cast<std::size_t>(a)] = c.domain.periodic(a);
  for (std::size_t f = 0; f < 6; ++f)
    c.fluid.symmetryFace[f] = c.domain.faces[f].type == geometry::FaceCondition::symmetry;

  if (c.autoDeltaT) {
    const double umax = s.get<double>("expectedMaxSpeed");
    try {
      c.fluid.dt = sph::timeStep({c.fluid.delta0, c.fluid.cs, c.fluid.nu, courant, umax});
    } catch (const core::Error& e) {
      throw core::FatalIOError(s.where(), e.what(), "courantFactor");
    }
  } else {
    s.getOrDefault<double>("expectedMaxSpeed", 0.0);
  }
  if (!(c.endTime > c.startTime) && !c.startFromLatest)
    throw core::FatalIOError(cd.findEntry("endTime")->where, "endTime must be after startTime", "endTime");
  return c;
}

long long stepsToEnd(const SolveControl& c, double start)
{
  const double span = c.endTime - start;
  return span > 0 ? static_cast<long long>(std::ceil(span / c.fluid.dt - 1e-6)) : 0;
}

WriteSchedule::WriteSchedule(const SolveControl& c, double start, long long steps)
    : stepsPerWrite_(c.writeControl == WriteControl::timeStep ? static_cast<long long>(c.writeInterval) : 0),
      interval_(c.writeInterval), next_(start + c.writeInterval), dt_(c.fluid.dt), last_(steps)
{
}

bool WriteSchedule::due(long long step, double t)
{
  bool write = step == last_;
  if (stepsPerWrite_ > 0)
    return write || step % stepsPerWrite_ == 0;
  if (t >= next_ - 1e-6 * dt_) {
    write = true;
    while (next_ <= t + 1e-6 * dt_)
      next_ += interval_;
  }
  return write;
}

} // namespace gcsph::solve
