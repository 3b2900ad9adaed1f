#include "core/Error.hpp"

namespace gcsph::core {

std::string SourceLocation::str() const
{
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s.push_back(':');
    s.append(std::to_string(line));
    if (column > 0) {
      s.push_back(':');
      s.append(std::to_string(column));
    }
  }
  return s;
}

namespace {
std::string compose(const SourceLocation& where, const std::string& message, const std::string& keyword)
{
  std::string s = where.str();
  s.append(": error: ");
  if (!keyword.empty()) s.append("keyword '").append(keyword).append("': ");
  s.append(message);
  return s;
}
}  // namespace

FatalIOError::FatalIOError(SourceLocation where, const std::string& message, std::string keyword)
    : Error(compose(where, message, keyword)), where_(std::move(where)), keyword_(std::move(keyword)),
      message_(message)
{
}

}  // namespace gcsph::core
