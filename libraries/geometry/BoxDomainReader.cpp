#include "geometry/BoxDomainReader.hpp"

namespace gcsph::geometry {

void checkParticleDictKeys(const core::Dictionary& particleDict)
{
  particleDict.checkKeys({"domain", "delta0", "fluidRegions", "writeFormat", "disorder", "disorderSeed", "wallImages"});
}

namespace {
Vec3d toVec(const std::array<double, 3>& a)
{
  return Vec3d{a[0], a[1], a[2]};
}
}  // namespace

BoxDomain readBoxDomain(const core::Dictionary& particleDict, const core::Dictionary& boundaryConditions)
{
  BoxDomain d;
  const core::Dictionary& box = particleDict.subDict("domain");
  box.checkKeys({"min", "max"});
  d.min = toVec(box.get<std::array<double, 3>>("min"));
  d.max = toVec(box.get<std::array<double, 3>>("max"));

  boundaryConditions.checkKeys({"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"});
  for (int f = 0; f < 6; ++f) {
    const core::Dictionary& face = boundaryConditions.subDict(faceNames[f]);
    const std::string type = face.getEnum("type", {"noSlip", "movingWall", "symmetry", "periodic"});
    if (type == "movingWall") {
      face.checkKeys({"type", "U"});
      d.faces[f] = {FaceCondition::movingWall, toVec(face.get<std::array<double, 3>>("U"))};
    } else {
      face.checkKeys({"type"});
      d.faces[f].type = type == "noSlip"     ? FaceCondition::noSlip
                        : type == "symmetry" ? FaceCondition::symmetry
                                             : FaceCondition::periodic;
    }
  }
  try {
    d.validate();
  } catch (const core::Error& e) {
    throw core::FatalIOError(boundaryConditions.where(), e.what());
  }
  return d;
}

std::vector<BoxRegion> readFluidRegions(const core::Dictionary& particleDict)
{
  const core::Dictionary& regions = particleDict.subDict("fluidRegions");
  std::vector<BoxRegion> out;
  for (const std::string& name : regions.keys()) {
    const core::Dictionary& r = regions.subDict(name);
    r.checkKeys({"type", "min", "max", "U", "packing"});
    r.getEnum("type", {"box"});
    const Vec3d min = toVec(r.get<std::array<double, 3>>("min"));
    const Vec3d max = toVec(r.get<std::array<double, 3>>("max"));
    const Vec3d velocity = toVec(r.getOrDefault<std::array<double, 3>>("U", {0, 0, 0}));
    const int packing = r.getOrDefault<int>("packing", 1);
    if (packing < 1 || packing > 8)
      throw core::FatalIOError(r.findEntry("packing")->where,
                               "packing must be a whole number in [1, 8] (particles per delta0 along each axis), got " +
                                   std::to_string(packing),
                               "packing");
    out.push_back(BoxRegion{name, min, max, velocity, packing});
  }
  if (out.empty())
    throw core::FatalIOError(regions.where(), "no fluid region: give at least one, e.g. all { type box; min (..); max (..); }",
                             "fluidRegions");
  return out;
}

}  // namespace gcsph::geometry
