#pragma once
// A fresh folder under the system's temporary directory for one test, removed at the end,
// and small file helpers for the case-directory and field-I/O tests.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace gcsph::test {

class ScratchFolder {
public:
  ScratchFolder()
  {
    std::string pattern = (std::filesystem::temp_directory_path() / "gcsph-caseio-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~ScratchFolder()
  {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Makes this folder a case: system/ and constant/.
  const std::filesystem::path& makeCase() const
  {
    std::filesystem::create_directories(path_ / "system");
    std::filesystem::create_directories(path_ / "constant");
    return path_;
  }

private:
  std::filesystem::path path_;
};

inline void writeText(const std::filesystem::path& file, const std::string& text)
{
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out)
    throw std::runtime_error("cannot write " + file.string());
}

inline std::string readText(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The pid of a process that has exited and been reaped: a writer that crashed.
inline long deadPid()
{
  const pid_t child = ::fork();
  if (child == 0)
    ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return static_cast<long>(child);
}

} // namespace gcsph::test
