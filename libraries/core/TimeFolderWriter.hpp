#pragma once
// Writes one time folder atomically (DESIGN.md, Case directory: a crash never leaves a
// half-written latest time). Everything goes into a hidden temporary sibling
// ".<time>.tmp-<pid>"; commit() fsyncs it and renames it to <time>. An existing <time>
// is replaced safely: renamed away to ".<time>.old-<pid>", the new one renamed in, the
// old one removed. A writer destroyed without commit() removes its temporary; one killed
// leaves it behind, and CaseDirectory ignores it and cleans it (removeStaleTemporaries).
#include "core/CaseDirectory.hpp"
#include "core/TimeName.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace gcsph::core {

class TimeFolderWriter {
public:
  // What a hidden entry's name says of the writer that made it.
  struct Temporary {
    std::string timeName;
    long pid = 0;
    bool displaced = false; // ".<time>.old-<pid>": an old time renamed away by a commit
  };

  // Starts writing time `time` of the case, named with `precision` digits. A temporary
  // left by an earlier process with this pid (pid reuse, e.g. in containers) is removed.
  TimeFolderWriter(const CaseDirectory& caseDirectory, double time, int precision = defaultTimePrecision);
  // As above with the time folder's name given; throws an Error if it is not a time name.
  TimeFolderWriter(const CaseDirectory& caseDirectory, std::string timeName);
  ~TimeFolderWriter();
  TimeFolderWriter(const TimeFolderWriter&) = delete;
  TimeFolderWriter& operator=(const TimeFolderWriter&) = delete;

  const std::string& timeName() const { return timeName_; }
  // The temporary folder: write everything of this time below it.
  const std::filesystem::path& path() const { return temporary_; }
  // path()/lagrangian/<cloud>, created.
  std::filesystem::path cloudPath(std::string_view cloud) const;
  // "<time>/lagrangian/<cloud>", the `location` for the FoamFile headers of that cloud.
  std::string cloudLocation(std::string_view cloud) const;
  // Where the folder will be after commit(): <case>/<time>.
  const std::filesystem::path& finalPath() const { return final_; }

  // Makes the time folder durable and visible: fsyncs every file and folder below path(),
  // renames it to finalPath() (replacing an existing one) and fsyncs the case folder.
  // Throws an Error if called twice or if a step fails (the old time is then kept).
  void commit();
  bool committed() const { return committed_; }

  static std::string temporaryName(std::string_view timeName, long pid);
  static std::string displacedName(std::string_view timeName, long pid);
  // The writer behind a hidden name, or nothing if `name` is not one of ours.
  static std::optional<Temporary> parseTemporaryName(std::string_view name);

private:
  std::filesystem::path root_;
  std::string timeName_;
  std::filesystem::path temporary_;
  std::filesystem::path final_;
  bool committed_ = false;
};

} // namespace gcsph::core
