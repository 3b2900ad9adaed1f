#pragma once
// A case directory, OpenFOAM's layout (DESIGN.md, Case directory): <case>/system,
// <case>/constant and the time folders <case>/<time>. Times are listed and selected as
// OpenFOAM's executables do (-time, -latestTime); temporaries of TimeFolderWriter
// (".<time>.tmp-<pid>", hidden) are never times.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace gcsph::core {

class CaseDirectory {
public:
  // One time folder: the time it stands for and its folder name.
  struct Time {
    double value = 0;
    std::string name;
  };

  // Throws an Error naming what is missing ("system/", "constant/") and the path when
  // `root` is not a case directory.
  explicit CaseDirectory(std::filesystem::path root);

  const std::filesystem::path& root() const { return root_; }
  // <case>/system/<name> and <case>/constant/<name> (the folder itself for an empty name).
  std::filesystem::path systemPath(std::string_view name = {}) const;
  std::filesystem::path constantPath(std::string_view name = {}) const;
  // <case>/<timeName>; the second form names the time with `precision` digits (TimeName.hpp).
  std::filesystem::path timePath(std::string_view timeName) const;
  std::filesystem::path timePath(double time, int precision) const;

  // The time folders, sorted by time. Hidden folders (temporaries), files, and folders
  // that are not numbers ("0.orig") are left out. Two folders naming the same time
  // ("0.1" and "0.10") throw an Error: which one is meant is ambiguous.
  std::vector<Time> times() const;
  // The last and the first time folder; an Error if the case has none.
  Time latestTime() const;
  Time startTime() const;

  // The times that OpenFOAM's `-time` syntax selects: a comma-separated list of values
  // and ranges, "0.5", "0:1" (inclusive), ":1", "1:", "0.1,0.5:1". A value matches a time
  // within `relativeTolerance` * max(1, |value|); range ends are widened by as much.
  // Sorted, each time once. Throws an Error on bad syntax or when nothing is selected.
  std::vector<Time> selectTimes(std::string_view spec, double relativeTolerance = 1e-8) const;

  // Cleans what crashed TimeFolderWriters left: removes their temporaries
  // ".<time>.tmp-<pid>", and for a displaced old time ".<time>.old-<pid>" (a crash
  // between the two renames of a commit) puts it back as <time> if <time> is missing,
  // else removes it. Entries of processes still running (other than this one) are left
  // alone; call it before this process starts writing. Returns what it removed or restored.
  std::vector<std::filesystem::path> removeStaleTemporaries() const;

private:
  std::filesystem::path root_;
};

} // namespace gcsph::core
