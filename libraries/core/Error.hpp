#pragma once
// Errors of gcsph. Every error is an exception carrying a message a user can act on;
// executables catch them at main, print them and exit non-zero (DESIGN.md, Conventions).
#include <stdexcept>
#include <string>

namespace gcsph::core {

// Where in an input file something is: file, 1-based line and column (0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:column", "file:line" or "file" depending on what is known.
  std::string str() const;
};

// Any error a user can fix (bad input, bad setting, missing file).
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// An error in an input file, OpenFOAM's "FOAM FATAL IO ERROR": names the file, line,
// column and, where there is one, the keyword.
class FatalIOError : public Error {
public:
  FatalIOError(SourceLocation where, const std::string& message, std::string keyword = {});

  const SourceLocation& where() const { return where_; }
  const std::string& keyword() const { return keyword_; }
  // The message without the location prefix.
  const std::string& message() const { return message_; }

private:
  SourceLocation where_;
  std::string keyword_;
  std::string message_;
};

}  // namespace gcsph::core
