#pragma once
// The banner every executable prints first, to stdout and so to its log.<application>
// (DESIGN.md, Executables): what ran, which build, when, where, on which case and device.
// It lets a user tell from a log alone which gcsph produced a result.
#include <filesystem>
#include <string>
#include <string_view>

namespace gcsph::core {

// The gcsph version (CMake's PROJECT_VERSION) and the git revision it was built from
// ("unknown" outside a git checkout).
std::string_view gcsphVersion();
std::string_view gcsphGitRevision();

struct Banner {
  std::string application;
  std::filesystem::path casePath;  // shown as an absolute, normalised path
  // Back-end and device in one line. core sits below parallel, so the caller passes
  // e.g. backendName(b) + ": " + parallel::describeDevice(b); empty for tools that run
  // no kernels (the line is then left out).
  std::string backend;
  int threads = 0;       // OpenMP threads
  std::string dateTime;  // local time, "2025-01-31 14:05:09"
  std::string host;      // host name

  // A banner for now, on this host, with the current OpenMP thread count.
  static Banner collect(std::string application, const std::filesystem::path& casePath, std::string backend = {});

  // The banner text, several lines, ending in a newline.
  std::string str() const;
};

}  // namespace gcsph::core
