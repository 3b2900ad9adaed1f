#include "core/Lexer.hpp"

#include "core/Error.hpp"

#include <charconv>
#include <cstdio>

namespace gcsph::core {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool isPunctuationChar(char c) { return c == '{' || c == '}' || c == '(' || c == ')' || c == ';'; }

std::string hexByte(unsigned char b)
{
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", static_cast<unsigned>(b));
  return buf;
}

// Length of the UTF-8 sequence starting at text[i], or 0 when it is not valid UTF-8
// (overlong forms, surrogates and code points above U+10FFFF are rejected, RFC 3629).
std::size_t utf8Length(std::string_view text, std::size_t i)
{
  const auto b0 = static_cast<unsigned char>(text[i]);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;
  if (b0 >= 0xC2 && b0 <= 0xDF) n = 2;
  else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
    if (b0 == 0xE0) lo = 0xA0;
    if (b0 == 0xED) hi = 0x9F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
    if (b0 == 0xF0) lo = 0x90;
    if (b0 == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto b = static_cast<unsigned char>(text[i + k]);
    if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xBF)) return 0;
  }
  return n;
}

// A number token starts with a digit, or with a sign or '.' followed by a digit.
bool looksNumeric(std::string_view s)
{
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  if (i < s.size() && s[i] == '.') ++i;
  return i < s.size() && s[i] >= '0' && s[i] <= '9';
}

// nan, inf, infinity in any case, optionally signed: the literals std::from_chars and
// strtod would accept but that no physical setting may hold.
bool isNonFiniteLiteral(std::string_view s)
{
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  std::string lower;
  for (char c : s) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return lower == "nan" || lower == "inf" || lower == "infinity";
}

}  // namespace

Lexer::Lexer(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

void Lexer::fail(int line, int column, const std::string& message) const
{
  throw FatalIOError(SourceLocation{file_, line, column}, message);
}

void Lexer::checkEncoding() const
{
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text_.size();) {
    const auto b = static_cast<unsigned char>(text_[i]);
    if (b == '\n') {
      ++line;
      column = 1;
      ++i;
      continue;
    }
    if ((b < 0x20 && b != '\t' && b != '\r') || b == 0x7F) {
      fail(line, column, "control character " + hexByte(b) + " is not allowed in a dictionary");
    }
    const std::size_t n = utf8Length(text_, i);
    if (n == 0) fail(line, column, "invalid UTF-8 byte " + hexByte(b));
    i += n;
    column += static_cast<int>(n);
  }
}

void Lexer::advance()
{
  if (text_[pos_] == '\n') {
    ++line_;
    column_ = 1;
  } else {
    ++column_;
  }
  ++pos_;
}

void Lexer::skipSpaceAndComments()
{
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (isSpace(c)) {
      advance();
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
      while (pos_ < text_.size() && text_[pos_] != '\n') advance();
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
      const int line = line_, column = column_;
      advance();
      advance();
      while (true) {
        if (pos_ + 1 >= text_.size()) fail(line, column, "unterminated comment: '/*' has no closing '*/'");
        if (text_[pos_] == '*' && text_[pos_ + 1] == '/') {
          advance();
          advance();
          break;
        }
        advance();
      }
    } else {
      return;
    }
  }
}

Token Lexer::lexString()
{
  Token t;
  t.kind = Token::Kind::string;
  t.line = line_;
  t.column = column_;
  t.begin = pos_;
  advance();  // opening quote
  while (true) {
    if (pos_ >= text_.size() || text_[pos_] == '\n') {
      fail(t.line, t.column, "unterminated string: missing closing '\"' on the same line");
    }
    const char c = text_[pos_];
    if (c == '"') {
      advance();
      break;
    }
    // OpenFOAM's escapes: \" and \\ stand for the character; any other backslash is kept.
    if (c == '\\' && pos_ + 1 < text_.size() && (text_[pos_ + 1] == '"' || text_[pos_ + 1] == '\\')) {
      advance();
      t.text += text_[pos_];
      advance();
      continue;
    }
    t.text += c;
    advance();
  }
  t.end = pos_;
  return t;
}

Token Lexer::lexRun()
{
  Token t;
  t.line = line_;
  t.column = column_;
  t.begin = pos_;
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (isSpace(c) || isPunctuationChar(c) || c == '"') break;
    if (c == '/' && pos_ + 1 < text_.size() && (text_[pos_ + 1] == '/' || text_[pos_ + 1] == '*')) break;
    advance();
  }
  t.end = pos_;
  const std::string_view run = text_.substr(t.begin, t.end - t.begin);

  if (run[0] == '$' || run[0] == '#') {
    t.kind = run[0] == '$' ? Token::Kind::macro : Token::Kind::directive;
    t.text = std::string(run.substr(1));
    if (t.text.empty()) {
      fail(t.line, t.column, std::string("'") + run[0] + "' must be followed by a name without space");
    }
    return t;
  }
  t.text = std::string(run);
  if (isNonFiniteLiteral(run)) fail(t.line, t.column, "'" + t.text + "' is not a finite number");
  if (!looksNumeric(run)) {
    t.kind = Token::Kind::word;
    return t;
  }
  // Strict parse: the whole token must be the number (std::from_chars, no locale).
  std::string_view digits = run;
  if (digits[0] == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) {
    fail(t.line, t.column, "number '" + t.text + "' is out of the range of a double");
  }
  if (ec != std::errc() || ptr != digits.data() + digits.size()) {
    fail(t.line, t.column, "malformed number '" + t.text + "'");
  }
  t.kind = Token::Kind::number;
  t.number = value;
  return t;
}

std::vector<Token> Lexer::tokenize()
{
  checkEncoding();
  std::vector<Token> tokens;
  while (true) {
    skipSpaceAndComments();
    if (pos_ >= text_.size()) break;
    const char c = text_[pos_];
    if (isPunctuationChar(c)) {
      Token t;
      t.kind = Token::Kind::punctuation;
      t.text = std::string(1, c);
      t.line = line_;
      t.column = column_;
      t.begin = pos_;
      advance();
      t.end = pos_;
      tokens.push_back(std::move(t));
    } else if (c == '"') {
      tokens.push_back(lexString());
    } else {
      tokens.push_back(lexRun());
    }
  }
  Token end;
  end.line = line_;
  end.column = column_;
  end.begin = end.end = pos_;
  tokens.push_back(std::move(end));
  return tokens;
}

}  // namespace gcsph::core
