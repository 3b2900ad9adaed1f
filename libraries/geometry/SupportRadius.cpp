#include "geometry/SupportRadius.hpp"

#include "core/Dictionary.hpp"
#include "core/Error.hpp"

#include <filesystem>
#include <sstream>

namespace gcsph::geometry {

double readSupportFactor(const core::CaseDirectory& caseDir)
{
  const auto path = caseDir.systemPath("sphSchemes");
  if (!std::filesystem::exists(path))
    return 3.0;
  const auto schemes = core::Dictionary::read(path);
  const double support = schemes.getOrDefault<double>("support", 3.0);
  if (!(support > 0.0)) {
    std::ostringstream os;
    os << "support must be positive, got " << support;
    throw core::FatalIOError(schemes.findEntry("support")->where, os.str(), "support");
  }
  return support;
}

}  // namespace gcsph::geometry
