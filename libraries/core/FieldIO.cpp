#include "core/FieldIO.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <optional>

namespace gcsph::core {

namespace fs = std::filesystem;

// Binary data is the host's bytes, written and read without conversion: OpenFOAM's
// binary format is the writer's native order, and gcsph declares it "LSB" in `arch`.
static_assert(std::endian::native == std::endian::little, "gcsph's binary field I/O assumes a little-endian host");
static_assert(sizeof(Vector) == 3 * sizeof(double), "Vector must be three packed doubles (raw binary lists)");

WriteFormat parseWriteFormat(std::string_view word)
{
  if (word == "ascii")
    return WriteFormat::ascii;
  if (word == "binary")
    return WriteFormat::binary;
  throw Error("unknown writeFormat '" + std::string(word) + "'; use ascii or binary");
}

std::string_view writeFormatName(WriteFormat f)
{
  return f == WriteFormat::ascii ? "ascii" : "binary";
}

namespace {

// ---------------------------------------------------------------------------------------
// Writing

// The `arch` entry OpenFOAM writes in binary headers: byte order and sizes of label and
// scalar, so that a reader can refuse data it would misread.
constexpr std::string_view archString = "LSB;label=32;scalar=64";

// A FILE* with a large buffer: one fwrite per megabyte, errors checked at every step.
class OutputFile {
public:
  explicit OutputFile(const fs::path& path) : path_(path), file_(std::fopen(path.c_str(), "wb"))
  {
    if (!file_)
      fail("cannot open for writing");
    buffer_.reserve(capacity);
  }
  ~OutputFile()
  {
    if (file_)
      std::fclose(file_);
  }
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Room for `n` more bytes at the end of the buffer.
  char* reserve(std::size_t n)
  {
    if (buffer_.size() + n > capacity)
      flush();
    const std::size_t at = buffer_.size();
    buffer_.resize(at + n);
    return buffer_.data() + at;
  }
  // Gives back what reserve() took beyond the `used` bytes written at `at`.
  void commit(char* at, std::size_t used) { buffer_.resize(static_cast<std::size_t>(at - buffer_.data()) + used); }
  void put(std::string_view s)
  {
    if (s.size() > capacity) {
      flush();
      writeRaw(s.data(), s.size());
      return;
    }
    std::memcpy(reserve(s.size()), s.data(), s.size());
  }
  void putBytes(const void* data, std::size_t n)
  {
    flush();
    writeRaw(data, n);
  }
  void close()
  {
    flush();
    std::FILE* f = file_;
    file_ = nullptr;
    if (std::fclose(f) != 0)
      fail("cannot finish writing");
  }

private:
  static constexpr std::size_t capacity = std::size_t(1) << 20;

  void flush()
  {
    writeRaw(buffer_.data(), buffer_.size());
    buffer_.clear();
  }
  void writeRaw(const void* data, std::size_t n)
  {
    if (n > 0 && std::fwrite(data, 1, n, file_) != n)
      fail("cannot write");
  }
  [[noreturn]] void fail(const char* what) const
  {
    throw Error(std::string(what) + " field file '" + path_.string() + "': " + std::strerror(errno) +
                " (does the folder exist, is the disk full?)");
  }

  fs::path path_;
  std::FILE* file_;
  std::string buffer_;
};

std::string headerText(std::string_view className, const fs::path& file, WriteFormat format,
                       const std::string& location)
{
  const std::string object = file.filename().string();
  const auto isWordChar = [](char c) {
    return c > ' ' && c != ';' && c != '"' && c != '{' && c != '}' && c != '(' && c != ')' && c != '/';
  };
  if (object.empty() || !std::all_of(object.begin(), object.end(), isWordChar)) {
    throw Error(
        "cannot write field file '" + file.string() +
        "': its name must be one word (no spaces, quotes, ';', braces or parentheses), it is the header's object");
  }
  if (location.find_first_of("\"\n\r") != std::string::npos) {
    throw Error("cannot write field file '" + file.string() + "': location '" + location +
                "' must not contain quotes or line breaks");
  }
  std::string h;
  h += "/*--------------------------------*- C++ -*----------------------------------*\\\n";
  h += "  gcsph: gradient-corrected SPH                                                \n";
  h += "\\*---------------------------------------------------------------------------*/\n";
  h += "FoamFile\n{\n";
  h += "    version     2.0;\n";
  h += "    format      " + std::string(writeFormatName(format)) + ";\n";
  if (format == WriteFormat::binary)
    h += "    arch        \"" + std::string(archString) + "\";\n";
  h += "    class       " + std::string(className) + ";\n";
  if (!location.empty())
    h += "    location    \"" + location + "\";\n";
  h += "    object      " + object + ";\n";
  h += "}\n";
  h += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
  return h;
}

constexpr std::string_view footer =
    "\n\n// ************************************************************************* //\n";

template <class T> void requireFinite(std::span<const T> values, const fs::path& file)
{
  for (std::size_t i = 0; i < values.size(); ++i) {
    bool finite = true;
    if constexpr (std::is_same_v<T, double>)
      finite = std::isfinite(values[i]);
    else
      finite = std::isfinite(values[i][0]) && std::isfinite(values[i][1]) && std::isfinite(values[i][2]);
    if (!finite) {
      throw Error("cannot write field file '" + file.string() + "': entry " + std::to_string(i) +
                  " is not finite (NaN or Inf); fields must be finite (has the simulation diverged?)");
    }
  }
}

// Shortest representation that reads back to the same double (std::to_chars): at most
// 17 significant digits, the full round-trip precision of a double.
inline char* putNumber(char* p, double v)
{
  return std::to_chars(p, p + 32, v).ptr;
}
inline char* putNumber(char* p, std::int32_t v)
{
  return std::to_chars(p, p + 16, v).ptr;
}

template <class T>
void writeField(const fs::path& file, std::span<const T> values, WriteFormat format, const std::string& location,
                std::string_view className)
{
  if constexpr (!std::is_same_v<T, std::int32_t>)
    requireFinite(values, file);
  const std::string header = headerText(className, file, format, location);
  OutputFile out(file);
  out.put(header);
  out.put(std::to_string(values.size()));
  if (format == WriteFormat::binary) {
    out.put("\n(");
    out.putBytes(values.data(), values.size_bytes());
    out.put(")");
  } else {
    out.put("\n(\n");
    for (const T& v : values) {
      if constexpr (std::is_same_v<T, Vector>) {
        char* const start = out.reserve(3 * 32 + 4);
        char* p = start;
        *p++ = '(';
        p = putNumber(p, v[0]);
        *p++ = ' ';
        p = putNumber(p, v[1]);
        *p++ = ' ';
        p = putNumber(p, v[2]);
        *p++ = ')';
        *p++ = '\n';
        out.commit(start, static_cast<std::size_t>(p - start));
      } else {
        char* const start = out.reserve(33);
        char* p = putNumber(start, v);
        *p++ = '\n';
        out.commit(start, static_cast<std::size_t>(p - start));
      }
    }
    out.put(")");
  }
  out.put(footer);
  out.close();
}

// ---------------------------------------------------------------------------------------
// Reading

// Thrown by the header reader when it reaches the end of a prefix of the file: read more.
struct NeedMoreInput {};

std::string readWholeFile(const fs::path& path, std::size_t limit = std::string::npos)
{
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    throw FatalIOError({path.string()}, std::string("cannot open field file: ") + std::strerror(errno) +
                                            " (does it exist? list the time folder to check)");
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> guard(f, std::fclose);
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  std::string text(ec ? std::size_t(0) : std::min<std::size_t>(size, limit), '\0');
  const std::size_t got = std::fread(text.data(), 1, text.size(), f);
  if (std::ferror(f))
    throw FatalIOError({path.string()}, std::string("cannot read field file: ") + std::strerror(errno));
  text.resize(got);
  return text;
}

// Field kinds the reader knows: the header's class and how one entry looks.
template <class T> constexpr std::string_view classNameOf()
{
  if constexpr (std::is_same_v<T, double>)
    return "scalarField";
  else if constexpr (std::is_same_v<T, Vector>)
    return "vectorField";
  else
    return "labelField";
}

// A small strict reader of one field file: the FoamFile header `FoamFile { key value; }`
// and one list, ascii or binary. Positions are byte offsets; line and column are worked
// out only for an error message.
class FieldParser {
public:
  FieldParser(const fs::path& path, std::string_view text, bool prefixOnly)
      : path_(path), text_(text), prefixOnly_(prefixOnly)
  {
  }

  FieldHeader parseHeader()
  {
    skipSpaceAndComments();
    const std::size_t start = pos_;
    if (word() != "FoamFile") {
      fail(start, "missing FoamFile header: a field file starts with "
                  "'FoamFile { version 2.0; format ascii; class scalarField; object <name>; }'");
    }
    skipSpaceAndComments();
    expect('{', "'{' after FoamFile");
    std::map<std::string, std::pair<std::string, std::size_t>, std::less<>> entries;
    while (true) {
      skipSpaceAndComments();
      if (atEnd())
        fail(pos_, "the FoamFile header is not closed: missing '}'");
      if (text_[pos_] == '}') {
        ++pos_;
        break;
      }
      const std::size_t keyAt = pos_;
      const std::string key(word());
      if (key.empty())
        fail(keyAt, "expected a FoamFile keyword or '}', found " + describe(keyAt));
      if (key != "version" && key != "format" && key != "class" && key != "location" && key != "object" &&
          key != "arch" && key != "note") {
        fail(keyAt,
             "unknown FoamFile keyword '" + key + "'; known: version, format, arch, class, location, object, note");
      }
      if (entries.count(key))
        fail(keyAt, "FoamFile keyword '" + key + "' appears twice");
      skipSpaceAndComments();
      const std::size_t valueAt = pos_;
      std::string value = valueToken(key);
      skipSpaceAndComments();
      expect(';', "';' after FoamFile entry '" + key + "'");
      entries.emplace(key, std::make_pair(std::move(value), valueAt));
    }
    const auto required = [&](const char* key) -> const std::pair<std::string, std::size_t>& {
      const auto it = entries.find(key);
      if (it == entries.end())
        fail(pos_ - 1, std::string("the FoamFile header has no '") + key + "' entry");
      return it->second;
    };
    const auto& version = required("version");
    if (version.first != "2.0")
      fail(version.second, "unsupported FoamFile version '" + version.first + "'; gcsph reads version 2.0");
    const auto& format = required("format");
    FieldHeader header;
    if (format.first == "ascii")
      header.format = WriteFormat::ascii;
    else if (format.first == "binary")
      header.format = WriteFormat::binary;
    else
      fail(format.second, "unknown format '" + format.first + "'; use ascii or binary");
    header.className = required("class").first;
    header.object = required("object").first;
    if (const auto it = entries.find("location"); it != entries.end())
      header.location = it->second.first;
    if (const auto it = entries.find("arch"); it != entries.end())
      checkArch(it->second.first, it->second.second);
    classAt_ = entries.find("class")->second.second;
    return header;
  }

  template <class T> std::vector<T> parseList(const FieldHeader& header)
  {
    constexpr std::string_view expected = classNameOf<T>();
    if (header.className != expected) {
      fail(classAt_, "wrong class '" + header.className + "': expected " + std::string(expected) +
                         " (this file holds another kind of field)");
    }
    skipSpaceAndComments();
    const std::size_t countAt = pos_;
    const std::size_t n = count();
    skipSpaceAndComments();
    const std::size_t openAt = pos_;
    if (atEnd() || text_[pos_] != '(') {
      fail(pos_, "expected '(' opening the list of " + std::to_string(n) + " entries, found " + describe(pos_));
    }
    ++pos_;
    std::vector<T> values =
        header.format == WriteFormat::binary ? binaryList<T>(n, countAt, openAt) : asciiList<T>(n, openAt);
    skipSpaceAndComments();
    if (!atEnd())
      fail(pos_, "trailing garbage after the list: " + describe(pos_));
    return values;
  }

private:
  bool atEnd() const { return pos_ >= text_.size(); }

  static bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
  static bool isDelimiter(char c)
  {
    return isSpace(c) || c == '(' || c == ')' || c == ';' || c == '{' || c == '}' || c == '/';
  }

  void endOfInput()
  {
    if (prefixOnly_)
      throw NeedMoreInput{};
  }

  void skipSpaceAndComments()
  {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (isSpace(c)) {
        ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        const auto eol = text_.find('\n', pos_);
        pos_ = eol == std::string_view::npos ? text_.size() : eol + 1;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
        const auto close = text_.find("*/", pos_ + 2);
        if (close == std::string_view::npos) {
          endOfInput();
          fail(pos_, "comment '/*' is not closed by '*/'");
        }
        pos_ = close + 2;
      } else {
        break;
      }
    }
    if (pos_ >= text_.size())
      endOfInput();
  }

  std::string_view word()
  {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !isDelimiter(text_[pos_]) && text_[pos_] != '"')
      ++pos_;
    if (pos_ >= text_.size())
      endOfInput();
    return text_.substr(start, pos_ - start);
  }

  std::string valueToken(const std::string& key)
  {
    if (!atEnd() && text_[pos_] == '"') {
      const std::size_t open = pos_;
      const auto close = text_.find_first_of("\"\n", pos_ + 1);
      if (close == std::string_view::npos || text_[close] != '"') {
        if (close == std::string_view::npos)
          endOfInput();
        fail(open, "string of FoamFile entry '" + key + "' is not closed by '\"' on its line");
      }
      pos_ = close + 1;
      return std::string(text_.substr(open + 1, close - open - 1));
    }
    const std::size_t at = pos_;
    const std::string value(word());
    if (value.empty())
      fail(at, "FoamFile entry '" + key + "' has no value; found " + describe(at));
    return value;
  }

  void expect(char c, const std::string& what)
  {
    if (atEnd() || text_[pos_] != c)
      fail(pos_, "expected " + what + ", found " + describe(pos_));
    ++pos_;
  }

  void checkArch(const std::string& arch, std::size_t at)
  {
    // Only what would be misread matters: byte order and the sizes of label and scalar.
    const bool msb = arch.find("MSB") != std::string::npos;
    const bool badLabel = arch.find("label=") != std::string::npos && arch.find("label=32") == std::string::npos;
    const bool badScalar = arch.find("scalar=") != std::string::npos && arch.find("scalar=64") == std::string::npos;
    if (msb || badLabel || badScalar) {
      fail(at, "arch '" + arch + "' is not " + std::string(archString) +
                   "; gcsph reads little-endian binary with 32-bit labels and 64-bit scalars (write the case in ascii "
                   "to convert)");
    }
  }

  std::size_t count()
  {
    const std::size_t start = pos_;
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(text_.data() + pos_, text_.data() + text_.size(), n);
    const std::size_t stop = static_cast<std::size_t>(end - text_.data());
    if (ec == std::errc::result_out_of_range ||
        (ec == std::errc() && stop < text_.size() && !isDelimiter(text_[stop]))) {
      fail(start, "bad entry count " + describe(start) + "; expected the number of entries of the list");
    }
    if (ec != std::errc()) {
      fail(start, "expected the list's entry count (a non-negative integer), found " + describe(start));
    }
    pos_ = stop;
    return n;
  }

  template <class T> std::vector<T> binaryList(std::size_t n, std::size_t countAt, std::size_t openAt)
  {
    const std::size_t available = text_.size() - pos_;
    if (n > available / sizeof(T) || n * sizeof(T) == available) {
      fail(openAt, "truncated binary data: the count " + std::to_string(n) + " needs " + std::to_string(n) + " x " +
                       std::to_string(sizeof(T)) + " bytes and ')', only " + std::to_string(available) +
                       " bytes follow '('");
    }
    const std::size_t bytes = n * sizeof(T);
    if (text_[pos_ + bytes] != ')') {
      fail(countAt, "binary list of " + std::to_string(n) + " entries is not closed by ')' after its " +
                        std::to_string(bytes) + " bytes: the count does not match the data (or the data is corrupt)");
    }
    std::vector<T> values(n);
    if (bytes > 0)
      std::memcpy(values.data(), text_.data() + pos_, bytes);
    if constexpr (!std::is_same_v<T, std::int32_t>) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!finite(values[i])) {
          fail(openAt, "entry " + std::to_string(i) + " is not finite (NaN or Inf); fields must be finite");
        }
      }
    }
    pos_ += bytes + 1;
    return values;
  }

  static bool finite(double v) { return std::isfinite(v); }
  static bool finite(const Vector& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

  template <class T> std::vector<T> asciiList(std::size_t n, std::size_t openAt)
  {
    std::vector<T> values;
    // A bogus count must not allocate gigabytes: every entry takes at least two bytes.
    values.reserve(std::min(n, (text_.size() - pos_) / 2 + 1));
    for (std::size_t i = 0; i < n; ++i) {
      skipSpaceAndComments();
      if (atEnd())
        fail(openAt,
             "unexpected end of file in the list: read " + std::to_string(i) + " of " + std::to_string(n) + " entries");
      if constexpr (std::is_same_v<T, Vector>) {
        if (text_[pos_] == ')')
          listEndsEarly(i, n);
        if (text_[pos_] != '(')
          fail(pos_, "expected '(' opening vector entry " + std::to_string(i) + ", found " + describe(pos_));
        ++pos_;
        Vector v{};
        for (int k = 0; k < 3; ++k) {
          skipSpaceAndComments();
          if (atEnd() || text_[pos_] == ')') {
            fail(pos_,
                 "vector entry " + std::to_string(i) + " has " + std::to_string(k) + " components; a vector has 3");
          }
          v[k] = number<double>(i);
        }
        skipSpaceAndComments();
        if (atEnd() || text_[pos_] != ')') {
          fail(pos_, "vector entry " + std::to_string(i) + " is not closed by ')' after 3 components, found " +
                         describe(pos_));
        }
        ++pos_;
        values.push_back(v);
      } else {
        if (text_[pos_] == ')')
          listEndsEarly(i, n);
        values.push_back(number<T>(i));
      }
    }
    skipSpaceAndComments();
    if (atEnd())
      fail(openAt, "the list of " + std::to_string(n) + " entries is not closed by ')'");
    if (text_[pos_] != ')') {
      fail(pos_, "expected ')' after the " + std::to_string(n) + " entries the count says, found " + describe(pos_) +
                     " (the list has more entries than its count)");
    }
    ++pos_;
    return values;
  }

  [[noreturn]] void listEndsEarly(std::size_t i, std::size_t n)
  {
    fail(pos_, "the list ends after " + std::to_string(i) + " entries, but its count says " + std::to_string(n));
  }

  template <class T> T number(std::size_t i)
  {
    const std::size_t start = pos_;
    T v{};
    const auto [end, ec] = std::from_chars(text_.data() + pos_, text_.data() + text_.size(), v);
    const std::size_t stop = static_cast<std::size_t>(end - text_.data());
    if (ec == std::errc::result_out_of_range && std::is_same_v<T, std::int32_t>) {
      fail(start, "label " + describe(start) + " (entry " + std::to_string(i) + ") is out of the 32-bit range");
    }
    if (ec != std::errc() || (stop < text_.size() && !isDelimiter(text_[stop]))) {
      fail(start, "bad number " + describe(start) + " (entry " + std::to_string(i) + ")");
    }
    if constexpr (std::is_same_v<T, double>) {
      if (!std::isfinite(v)) {
        fail(start, "entry " + std::to_string(i) + " is not finite (" + describe(start) + "); fields must be finite");
      }
    }
    pos_ = stop;
    return v;
  }

  // The token at `at`, quoted, for a message ("end of file" at the end).
  std::string describe(std::size_t at) const
  {
    if (at >= text_.size())
      return "end of file";
    std::size_t end = at;
    while (end < text_.size() && end - at < 24 && !isSpace(text_[end]) &&
           (end == at || (text_[end] != '(' && text_[end] != ')' && text_[end] != ';'))) {
      ++end;
    }
    std::string token(text_.substr(at, end - at));
    for (char& c : token) {
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
        c = '?';
    }
    return "'" + token + "'";
  }

  [[noreturn]] void fail(std::size_t at, const std::string& message) const
  {
    at = std::min(at, text_.size());
    const auto before = text_.substr(0, at);
    const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
    const auto lastNewline = before.rfind('\n');
    const int column = 1 + static_cast<int>(lastNewline == std::string_view::npos ? at : at - lastNewline - 1);
    throw FatalIOError({path_.string(), line, column}, message);
  }

  const fs::path& path_;
  std::string_view text_;
  bool prefixOnly_;
  std::size_t pos_ = 0;
  std::size_t classAt_ = 0;
};

template <class T> std::vector<T> readField(const fs::path& file)
{
  const std::string text = readWholeFile(file);
  FieldParser parser(file, text, false);
  const FieldHeader header = parser.parseHeader();
  return parser.parseList<T>(header);
}

} // namespace

void writeScalarField(const fs::path& file, std::span<const double> values, WriteFormat format,
                      const std::string& location)
{
  writeField<double>(file, values, format, location, "scalarField");
}

void writeVectorField(const fs::path& file, std::span<const Vector> values, WriteFormat format,
                      const std::string& location)
{
  writeField<Vector>(file, values, format, location, "vectorField");
}

void writeLabelField(const fs::path& file, std::span<const std::int32_t> values, WriteFormat format,
                     const std::string& location)
{
  writeField<std::int32_t>(file, values, format, location, "labelField");
}

std::vector<double> readScalarField(const fs::path& file)
{
  return readField<double>(file);
}
std::vector<Vector> readVectorField(const fs::path& file)
{
  return readField<Vector>(file);
}
std::vector<std::int32_t> readLabelField(const fs::path& file)
{
  return readField<std::int32_t>(file);
}

FieldHeader readFieldHeader(const fs::path& file)
{
  // A header is a few hundred bytes: read a prefix, and more only if the header is longer.
  for (std::size_t limit = 4096;; limit *= 8) {
    const std::string text = readWholeFile(file, limit);
    const bool whole = text.size() < limit;
    FieldParser parser(file, text, !whole);
    try {
      return parser.parseHeader();
    } catch (const NeedMoreInput&) {
      // The prefix ended inside the header (or right after it): read a longer one.
    }
  }
}

} // namespace gcsph::core
