#include "io/AtomicFile.hpp"

#include "core/Error.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

namespace gcsph::io {

std::filesystem::path temporaryPathFor(const std::filesystem::path& file)
{
  // Built by append: GCC 12 warns falsely (-Wrestrict) on the operator+ chain.
  std::string name(".");
  name.append(file.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
  return file.parent_path() / name;
}

void commitTemporary(const std::filesystem::path& temporary, const std::filesystem::path& file)
{
  // fsync before rename: otherwise a crash after the rename may leave an empty file under
  // the final name on file systems that reorder metadata and data writes.
  const int fd = ::open(temporary.c_str(), O_RDONLY);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  const int err = errno;
  if (fd >= 0) ::close(fd);
  if (!synced) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw core::Error("cannot flush " + temporary.string() + " before renaming it to " + file.string() + ": " +
                      std::strerror(err));
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw core::Error("cannot rename " + temporary.string() + " to " + file.string() + ": " + ec.message());
  }
}

void writeFileAtomically(const std::filesystem::path& file, std::string_view content)
{
  std::error_code ec;
  if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) throw core::Error("cannot create the folder " + file.parent_path().string() + ": " + ec.message());
  const std::filesystem::path tmp = temporaryPathFor(file);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw core::Error("cannot write " + file.string() + ": cannot open " + tmp.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      throw core::Error("cannot write " + file.string() + " (disk full?)");
    }
  }
  commitTemporary(tmp, file);
}

}  // namespace gcsph::io
