#include "core/TimeFolderWriter.hpp"

#include "core/Error.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace gcsph::core {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view temporaryTag = ".tmp-";
constexpr std::string_view displacedTag = ".old-";

// fsync a file or a folder: data and metadata on disk before the rename makes it visible
// (without it a power cut after the rename can leave a complete-looking but empty file).
void syncPath(const fs::path& path, bool directory)
{
  const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0)
    throw Error("cannot open '" + path.string() + "' to sync it: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0)
    throw Error("cannot sync '" + path.string() + "' to disk: " + std::strerror(err));
}

void syncTree(const fs::path& root)
{
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file())
      syncPath(entry.path(), false);
    else if (entry.is_directory())
      syncPath(entry.path(), true);
  }
  syncPath(root, true);
}

} // namespace

TimeFolderWriter::TimeFolderWriter(const CaseDirectory& caseDirectory, double time, int precision)
    : TimeFolderWriter(caseDirectory, core::timeName(time, precision))
{
}

TimeFolderWriter::TimeFolderWriter(const CaseDirectory& caseDirectory, std::string name)
    : root_(caseDirectory.root()), timeName_(std::move(name))
{
  if (!isTimeName(timeName_)) {
    throw Error("cannot write time folder '" + timeName_ + "': not a time name (a number such as 0, 0.5 or 1e-05)");
  }
  temporary_ = root_ / temporaryName(timeName_, static_cast<long>(::getpid()));
  final_ = root_ / timeName_;
  std::error_code ec;
  fs::remove_all(temporary_, ec);
  if (!ec)
    fs::create_directory(temporary_, ec);
  if (ec) {
    throw Error("cannot create temporary time folder '" + temporary_.string() + "': " + ec.message() +
                " (is the case writable?)");
  }
}

TimeFolderWriter::~TimeFolderWriter()
{
  if (committed_)
    return;
  std::error_code ec; // a destructor must not throw; a leftover is cleaned later
  fs::remove_all(temporary_, ec);
}

fs::path TimeFolderWriter::cloudPath(std::string_view cloud) const
{
  fs::path p = temporary_ / "lagrangian" / fs::path(cloud);
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec)
    throw Error("cannot create folder '" + p.string() + "': " + ec.message());
  return p;
}

std::string TimeFolderWriter::cloudLocation(std::string_view cloud) const
{
  return timeName_ + "/lagrangian/" + std::string(cloud);
}

void TimeFolderWriter::commit()
{
  if (committed_)
    throw Error("time folder '" + final_.string() + "' is already committed");
  syncTree(temporary_);

  const fs::path displaced = root_ / displacedName(timeName_, static_cast<long>(::getpid()));
  std::error_code ec;
  bool replaced = false;
  if (fs::exists(fs::symlink_status(final_, ec))) {
    fs::remove_all(displaced, ec);
    fs::rename(final_, displaced, ec);
    if (ec) {
      throw Error("cannot replace time folder '" + final_.string() + "': renaming it away failed: " + ec.message());
    }
    replaced = true;
  }
  fs::rename(temporary_, final_, ec);
  if (ec) {
    std::error_code restore;
    if (replaced)
      fs::rename(displaced, final_, restore);
    throw Error("cannot rename '" + temporary_.string() + "' to '" + final_.string() + "': " + ec.message() +
                (replaced && !restore ? " (the old time folder is kept)" : ""));
  }
  committed_ = true;
  // The renames are entries of the case folder: sync it so that they survive a crash.
  syncPath(root_, true);
  if (replaced) {
    fs::remove_all(displaced, ec);
    if (ec)
      throw Error("time " + timeName_ + " is written, but the old one '" + displaced.string() +
                  "' could not be removed: " + ec.message());
  }
}

namespace {
// Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "." + std::string(...).
std::string hiddenName(std::string_view timeName, std::string_view tag, long pid)
{
  std::string name(".");
  name.append(timeName).append(tag).append(std::to_string(pid));
  return name;
}
} // namespace

std::string TimeFolderWriter::temporaryName(std::string_view timeName, long pid)
{
  return hiddenName(timeName, temporaryTag, pid);
}

std::string TimeFolderWriter::displacedName(std::string_view timeName, long pid)
{
  return hiddenName(timeName, displacedTag, pid);
}

std::optional<TimeFolderWriter::Temporary> TimeFolderWriter::parseTemporaryName(std::string_view name)
{
  if (name.size() < 2 || name.front() != '.')
    return std::nullopt;
  name.remove_prefix(1);
  for (const auto tag : {temporaryTag, displacedTag}) {
    const auto at = name.rfind(tag);
    if (at == std::string_view::npos || at == 0)
      continue;
    const auto time = name.substr(0, at);
    const auto digits = name.substr(at + tag.size());
    long pid = 0;
    const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
    if (digits.empty() || err != std::errc() || end != digits.data() + digits.size() || pid <= 0)
      continue;
    if (!isTimeName(time))
      continue;
    return Temporary{std::string(time), pid, tag == displacedTag};
  }
  return std::nullopt;
}

} // namespace gcsph::core
