#include "solids/ShapeDictionary.hpp"
#include "solids/DictionaryLookup.hpp"

#include "core/Error.hpp"
#include "geometry/CompoundBuilders.hpp"
#include "geometry/PolyhedronBuilders.hpp"
#include "geometry/Sphere.hpp"
#if defined(GCSPH_HAVE_ASSIMP)
#include "geometry/TriangleMeshReader.hpp"
#endif

#include <cmath>
#include <sstream>

namespace gcsph::solids {

using detail::number;
using detail::scoped;
using detail::whereOf;

namespace {

// A required length, > 0 (the reader has already rejected nan and inf).
double positive(const core::Dictionary& d, const std::string& key, const std::string& body)
{
  const double v = d.get<double>(key);
  if (!(v > 0.0) || !std::isfinite(v))
    throw core::FatalIOError(whereOf(d, key), "body '" + body + "': " + key + " must be positive, got " + number(v),
                             scoped(d, key));
  return v;
}

Eigen::Vector3d vector3(const std::array<double, 3>& a)
{
  return {a[0], a[1], a[2]};
}

}  // namespace

ShapeDefinition readShape(const core::Dictionary& d, const std::string& body, const std::filesystem::path& caseRoot)
{
  ShapeDefinition s;
  s.type = d.getEnum("type", {"sphere", "cuboid", "prism", "trapezoidalPrism", "ring", "cross", "mesh"});
  // What a builder rejects beyond the single keys (a ring's inner radius above its outer
  // one, ...) is reported at the shape's entry.
  const auto build = [&](const auto& make) {
    try {
      return make();
    } catch (const core::FatalIOError&) {
      throw;
    } catch (const core::Error& e) {
      throw core::FatalIOError(d.where(), "body '" + body + "': " + e.what(), d.scope());
    }
  };
  if (s.type == "sphere") {
    d.checkKeys({"type", "radius"});
    const double r = positive(d, "radius", body);
    s.shape = build([&] { return std::make_shared<geometry::Sphere>(Eigen::Vector3d::Zero(), r); });
  } else if (s.type == "cuboid") {
    d.checkKeys({"type", "size"});
    const Eigen::Vector3d size = vector3(d.get<std::array<double, 3>>("size"));
    if (!(size.minCoeff() > 0.0))
      throw core::FatalIOError(whereOf(d, "size"),
                               "body '" + body + "': every edge of size must be positive, got (" + number(size.x()) +
                                   " " + number(size.y()) + " " + number(size.z()) + ")",
                               scoped(d, "size"));
    s.shape = build([&] { return std::make_shared<geometry::ConvexPolyhedron>(geometry::cuboid(size)); });
  } else if (s.type == "prism") {
    d.checkKeys({"type", "sides", "radius", "length", "axis"});
    const int sides = d.get<int>("sides");
    if (sides < 3)
      throw core::FatalIOError(whereOf(d, "sides"),
                               "body '" + body + "': a prism needs at least 3 sides, got " + std::to_string(sides),
                               scoped(d, "sides"));
    const double radius = positive(d, "radius", body);
    const double length = positive(d, "length", body);
    const Eigen::Vector3d axis = vector3(d.getOrDefault<std::array<double, 3>>("axis", {0, 0, 1}));
    if (!(axis.norm() > 0.0))
      throw core::FatalIOError(whereOf(d, "axis"), "body '" + body + "': the prism's axis must not be zero",
                               scoped(d, "axis"));
    s.shape = build([&] {
      return std::make_shared<geometry::ConvexPolyhedron>(
          geometry::regularPrism(sides, radius, length, Eigen::Vector3d::Zero(), axis));
    });
  } else if (s.type == "trapezoidalPrism") {
    d.checkKeys({"type", "bottomWidth", "topWidth", "height", "length"});
    const double bottom = d.get<double>("bottomWidth");
    const double top = d.get<double>("topWidth");
    for (const auto& [key, v] : {std::pair<std::string, double>{"bottomWidth", bottom}, {"topWidth", top}})
      if (v < 0.0)
        throw core::FatalIOError(whereOf(d, key),
                                 "body '" + body + "': " + key + " must not be negative, got " + number(v),
                                 scoped(d, key));
    if (!(bottom > 0.0 || top > 0.0))
      throw core::FatalIOError(whereOf(d, "bottomWidth"), "body '" + body + "': bottomWidth and topWidth are both zero",
                               scoped(d, "bottomWidth"));
    const double height = positive(d, "height", body);
    const double length = positive(d, "length", body);
    s.shape = build([&] {
      return std::make_shared<geometry::ConvexPolyhedron>(
          geometry::trapezoidalPrism(bottom, top, height, length, Eigen::Isometry3d::Identity(), body));
    });
  } else if (s.type == "ring") {
    d.checkKeys({"type", "innerRadius", "outerRadius", "height", "segments"});
    const double inner = positive(d, "innerRadius", body);
    const double outer = positive(d, "outerRadius", body);
    const double height = positive(d, "height", body);
    const int segments = d.getOrDefault<int>("segments", 12);
    if (!(outer > inner))
      throw core::FatalIOError(whereOf(d, "outerRadius"),
                               "body '" + body + "': outerRadius " + number(outer) + " must exceed innerRadius " +
                                   number(inner),
                               scoped(d, "outerRadius"));
    if (segments < 3)
      throw core::FatalIOError(whereOf(d, "segments"),
                               "body '" + body + "': a ring needs at least 3 segments, got " + std::to_string(segments),
                               scoped(d, "segments"));
    s.shape = build(
        [&] { return std::make_shared<geometry::CompoundShape>(geometry::ring(inner, outer, height, segments)); });
  } else if (s.type == "cross") {
    d.checkKeys({"type", "base", "width", "height"});
    const double base = positive(d, "base", body);
    const double width = positive(d, "width", body);
    const double height = positive(d, "height", body);
    s.shape = build([&] { return std::make_shared<geometry::CompoundShape>(geometry::cross(base, width, height)); });
  } else {
    d.checkKeys({"type", "file", "scale"});
    const std::filesystem::path given = d.get<std::string>("file");
    const double scale = d.found("scale") ? positive(d, "scale", body) : d.getOrDefault<double>("scale", 1.0);
    const std::filesystem::path file = given.is_absolute() ? given : caseRoot / given;
#if defined(GCSPH_HAVE_ASSIMP)
    try {
      s.shape = std::make_shared<geometry::TriangleMesh>(geometry::readTriangleMesh(file, scale));
    } catch (const core::FatalIOError&) {
      throw;
    } catch (const core::Error& e) {
      throw core::FatalIOError(whereOf(d, "file"), "body '" + body + "': " + e.what(), scoped(d, "file"));
    }
#else
    (void)scale;
    throw core::FatalIOError(whereOf(d, "file"),
                             "body '" + body + "': this build of gcsph has no assimp (GCSPH_WITH_ASSIMP off), so it "
                             "cannot read the mesh " + file.string() + "; rebuild with assimp or use an analytic shape",
                             scoped(d, "file"));
#endif
  }
  return s;
}

}  // namespace gcsph::solids
