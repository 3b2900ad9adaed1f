#pragma once
// Lexer of OpenFOAM-syntax dictionaries: words, "strings", numbers, $macros, #directives,
// punctuation { } ( ) ;, with // and /* */ comments skipped.
#include "core/Token.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace gcsph::core {

class Lexer {
public:
  // `file` is the name used in messages. The text is checked first: it must be valid
  // UTF-8 without control characters other than tab, CR and LF.
  Lexer(std::string_view text, std::string file);

  // All tokens, the last one of kind `end`. Any lexical defect (unterminated string or
  // comment, malformed or non-finite number, bad byte) throws a FatalIOError naming
  // file:line:column.
  std::vector<Token> tokenize();

private:
  void checkEncoding() const;
  void skipSpaceAndComments();
  Token lexString();
  Token lexRun();
  void advance();
  [[noreturn]] void fail(int line, int column, const std::string& message) const;

  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace gcsph::core
