#include "core/Banner.hpp"

#include <omp.h>
#include <unistd.h>

#include <array>
#include <ctime>
#include <sstream>

#ifndef GCSPH_VERSION
#error "GCSPH_VERSION must be defined by CMake (libraries/core/CMakeLists.txt)"
#endif
#ifndef GCSPH_GIT_REVISION
#error "GCSPH_GIT_REVISION must be defined by CMake (libraries/core/CMakeLists.txt)"
#endif

namespace gcsph::core {

std::string_view gcsphVersion()
{
  return GCSPH_VERSION;
}

std::string_view gcsphGitRevision()
{
  return GCSPH_GIT_REVISION;
}

namespace {
std::string localDateTime()
{
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  std::array<char, 32> buf{};
  const std::size_t n = std::strftime(buf.data(), buf.size(), "%Y-%m-%d %H:%M:%S", &tm);
  return std::string(buf.data(), n);
}

std::string hostName()
{
  std::array<char, 256> buf{};
  if (gethostname(buf.data(), buf.size() - 1) != 0) return "unknown";
  return std::string(buf.data());
}
}  // namespace

Banner Banner::collect(std::string application, const std::filesystem::path& casePath, std::string backend)
{
  Banner b;
  b.application = std::move(application);
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(casePath, ec);
  b.casePath = ec ? casePath : absolute.lexically_normal();
  b.backend = std::move(backend);
  b.threads = omp_get_max_threads();
  b.dateTime = localDateTime();
  b.host = hostName();
  return b;
}

std::string Banner::str() const
{
  std::string casePathText = casePath.string();
  // lexically_normal keeps a trailing separator ("/a/b/."  -> "/a/b/"); drop it.
  if (casePathText.size() > 1 && casePathText.back() == '/') casePathText.pop_back();

  const std::string rule(78, '-');
  std::ostringstream os;
  os << rule << "\n";
  os << "  gcsph: gradient-corrected weakly compressible SPH\n";
  os << "  Application : " << application << "\n";
  os << "  Version     : " << gcsphVersion() << " (git " << gcsphGitRevision() << ")\n";
  os << "  Date        : " << dateTime << "\n";
  os << "  Host        : " << host << "\n";
  os << "  Case        : " << casePathText << "\n";
  if (!backend.empty()) os << "  Back-end    : " << backend << "\n";
  os << "  Threads     : " << threads << " OpenMP\n";
  os << rule << "\n";
  return os.str();
}

}  // namespace gcsph::core
