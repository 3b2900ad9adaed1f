// Field files (FieldIO.hpp): OpenFOAM FoamFile header and list, ascii and binary,
// bitwise round trips at 10^6 entries, and a table of malformed files with the exact
// message each one gives.
#include "core/FieldIO.hpp"

#include "ScratchFolder.hpp"
#include "core/Error.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <functional>
#include <gtest/gtest.h>
#include <random>

namespace gcsph::core {
namespace {

namespace fs = std::filesystem;
using test::ScratchFolder;

// Doubles from random bit patterns: every exponent, subnormals and -0 included, so that
// a round trip that loses one bit of any value shows.
std::vector<double> randomDoubles(std::size_t n, std::uint64_t seed)
{
  std::mt19937_64 bits(seed);
  std::vector<double> v;
  v.reserve(n);
  while (v.size() < n) {
    const double d = std::bit_cast<double>(bits());
    if (std::isfinite(d))
      v.push_back(d);
  }
  v[0] = -0.0;
  v[1] = 0.1;
  v[2] = 5e-324;
  v[3] = 1.7976931348623157e308;
  return v;
}

template <class T> bool bitwiseEqual(const std::vector<T>& a, const std::vector<T>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

class FieldIORoundTrip : public ::testing::TestWithParam<WriteFormat> {};

TEST_P(FieldIORoundTrip, ScalarsAtOneMillionEntriesAreBitwiseEqual)
{
  ScratchFolder scratch;
  const auto values = randomDoubles(1000000, 1);
  const fs::path file = scratch.path() / "p";
  writeScalarField(file, values, GetParam(), "0.5/lagrangian/fluid");
  EXPECT_TRUE(bitwiseEqual(readScalarField(file), values));
}

TEST_P(FieldIORoundTrip, VectorsAtOneMillionEntriesAreBitwiseEqual)
{
  ScratchFolder scratch;
  const auto flat = randomDoubles(3000000, 2);
  std::vector<Vector> values(1000000);
  std::memcpy(values.data(), flat.data(), flat.size() * sizeof(double));
  const fs::path file = scratch.path() / "U";
  writeVectorField(file, values, GetParam());
  EXPECT_TRUE(bitwiseEqual(readVectorField(file), values));
}

TEST_P(FieldIORoundTrip, LabelsAtOneMillionEntriesAreEqual)
{
  ScratchFolder scratch;
  std::mt19937 bits(3);
  std::vector<std::int32_t> values(1000000);
  for (auto& v : values)
    v = static_cast<std::int32_t>(bits());
  values[0] = std::numeric_limits<std::int32_t>::min();
  values[1] = std::numeric_limits<std::int32_t>::max();
  const fs::path file = scratch.path() / "bodyId";
  writeLabelField(file, values, GetParam());
  EXPECT_EQ(readLabelField(file), values);
}

TEST_P(FieldIORoundTrip, EmptyFields)
{
  ScratchFolder scratch;
  writeScalarField(scratch.path() / "p", {}, GetParam());
  writeVectorField(scratch.path() / "U", {}, GetParam());
  EXPECT_TRUE(readScalarField(scratch.path() / "p").empty());
  EXPECT_TRUE(readVectorField(scratch.path() / "U").empty());
}

TEST_P(FieldIORoundTrip, HeaderSaysWhatWasWritten)
{
  ScratchFolder scratch;
  const std::vector<Vector> values(5000, Vector{1, 2, 3});
  writeVectorField(scratch.path() / "U", values, GetParam(), "0.5/lagrangian/fluid");
  const FieldHeader h = readFieldHeader(scratch.path() / "U");
  EXPECT_EQ(h.className, "vectorField");
  EXPECT_EQ(h.object, "U");
  EXPECT_EQ(h.location, "0.5/lagrangian/fluid");
  EXPECT_EQ(h.format, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Formats, FieldIORoundTrip, ::testing::Values(WriteFormat::ascii, WriteFormat::binary),
                         [](const auto& info) { return std::string(writeFormatName(info.param)); });

const std::string header(const char* format, const char* cls, const char* extra = "")
{
  return std::string("FoamFile\n{\n    version     2.0;\n    format      ") + format + ";\n" + extra +
         "    class       " + cls + ";\n    object      f;\n}\n";
}

constexpr const char* banner = "/*--------------------------------*- C++ -*----------------------------------*\\\n"
                               "  gcsph: gradient-corrected SPH                                                \n"
                               "\\*---------------------------------------------------------------------------*/\n";
constexpr const char* separator = "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
constexpr const char* footer = "\n\n// ************************************************************************* //\n";

TEST(FieldIO, AsciiLayoutIsOpenFoams)
{
  ScratchFolder scratch;
  const std::vector<double> p{1, 2.5, -0.125, 0.1, 1e-300};
  writeScalarField(scratch.path() / "f", p, WriteFormat::ascii, "0.5/lagrangian/fluid");
  EXPECT_EQ(test::readText(scratch.path() / "f"),
            std::string(banner) +
                "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       scalarField;\n"
                "    location    \"0.5/lagrangian/fluid\";\n    object      f;\n}\n" +
                separator + "5\n(\n1\n2.5\n-0.125\n0.1\n1e-300\n)" + footer);
  const std::vector<Vector> u{{1, 0, -2}, {0.5, 3e8, 1.0 / 3.0}};
  writeVectorField(scratch.path() / "f", u, WriteFormat::ascii);
  EXPECT_EQ(test::readText(scratch.path() / "f"), std::string(banner) + header("ascii", "vectorField") + separator +
                                                      "2\n(\n(1 0 -2)\n(0.5 3e+08 0.3333333333333333)\n)" + footer);
  const std::vector<std::int32_t> k{0, -7, 2147483647};
  writeLabelField(scratch.path() / "f", k, WriteFormat::ascii);
  EXPECT_EQ(test::readText(scratch.path() / "f"),
            std::string(banner) + header("ascii", "labelField") + separator + "3\n(\n0\n-7\n2147483647\n)" + footer);
}

TEST(FieldIO, BinaryLayoutIsRawLittleEndianBetweenParentheses)
{
  ScratchFolder scratch;
  const std::vector<double> p{1, 2.5, -0.125};
  writeScalarField(scratch.path() / "f", p, WriteFormat::binary);
  std::string raw(24, '\0');
  std::memcpy(raw.data(), p.data(), 24);
  EXPECT_EQ(test::readText(scratch.path() / "f"),
            std::string(banner) + header("binary", "scalarField", "    arch        \"LSB;label=32;scalar=64\";\n") +
                separator + "3\n(" + raw + ")" + footer);
}

TEST(FieldIO, ReadsOpenFoamVariants)
{
  ScratchFolder scratch;
  const fs::path f = scratch.path() / "f";
  // One-line lists, comments anywhere between tokens, no banner, quoted object, note.
  test::writeText(f, "FoamFile{version 2.0;format ascii;class scalarField;note \"a b\";object \"f\";}\n"
                     "/* block\ncomment */ 3(1 /* one */ 2e0\n3) // end\n");
  EXPECT_EQ(readScalarField(f), (std::vector<double>{1, 2, 3}));
  test::writeText(f, header("ascii", "vectorField") + "2\n(\n( 1 2 3 )\n(4\t5 6)\n)\n");
  EXPECT_EQ(readVectorField(f), (std::vector<Vector>{{1, 2, 3}, {4, 5, 6}}));
  test::writeText(f, header("binary", "labelField") + "2\n(" + std::string("\x01\0\0\0\xff\xff\xff\xff", 8) + ")");
  EXPECT_EQ(readLabelField(f), (std::vector<std::int32_t>{1, -1}));
}

TEST(FieldIO, WritersRejectWhatCannotBeReadBack)
{
  ScratchFolder scratch;
  const fs::path f = scratch.path() / "p";
  const std::vector<double> bad{1, std::nan(""), 3};
  try {
    writeScalarField(f, bad, WriteFormat::binary);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write field file '" + f.string() +
                  "': entry 1 is not finite (NaN or Inf); fields must be finite (has the simulation diverged?)");
  }
  const std::vector<Vector> inf{{0, 0, 0}, {0, INFINITY, 0}};
  EXPECT_THROW(writeVectorField(f, inf, WriteFormat::ascii), Error);
  EXPECT_THROW(writeScalarField(scratch.path() / "a b", std::vector<double>{1}, WriteFormat::ascii), Error);
  EXPECT_THROW(writeScalarField(f, std::vector<double>{1}, WriteFormat::ascii, "a\"b"), Error);
  EXPECT_THROW(writeScalarField(scratch.path() / "missing" / "p", std::vector<double>{1}, WriteFormat::ascii), Error);
  EXPECT_EQ(parseWriteFormat("binary"), WriteFormat::binary);
  try {
    parseWriteFormat("Binary");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "unknown writeFormat 'Binary'; use ascii or binary");
  }
}

// One malformed file: its text, which reader, and the exact "line:column: error: message".
struct Malformed {
  const char* name;
  std::string text;
  char reader; // 's' scalar, 'v' vector, 'l' label, 'h' header only
  std::string expected;
};

std::string bytesOf(std::initializer_list<double> values)
{
  std::string s(values.size() * sizeof(double), '\0');
  std::memcpy(s.data(), std::data(values), s.size());
  return s;
}

TEST(FieldIO, MalformedFilesGiveExactMessages)
{
  const std::string sh = header("ascii", "scalarField"); // 8 lines
  const std::string vh = header("ascii", "vectorField");
  const std::string bh = header("binary", "scalarField");
  const std::vector<Malformed> cases{
      {"empty", "", 's',
       "1:1: error: missing FoamFile header: a field file starts with 'FoamFile { version 2.0; format ascii; class "
       "scalarField; object <name>; }'"},
      {"noHeader", "3\n(\n1\n2\n3\n)\n", 's',
       "1:1: error: missing FoamFile header: a field file starts with 'FoamFile { version 2.0; format ascii; class "
       "scalarField; object <name>; }'"},
      {"noBrace", "FoamFile\nversion 2.0;", 'h', "2:1: error: expected '{' after FoamFile, found 'version'"},
      {"unclosedHeader", "FoamFile\n{\n version 2.0;\n", 'h',
       "4:1: error: the FoamFile header is not closed: missing '}'"},
      {"unknownKey", "FoamFile\n{\n    versoin 2.0;\n}\n", 'h',
       "3:5: error: unknown FoamFile keyword 'versoin'; known: version, format, arch, class, location, object, note"},
      {"duplicateKey", "FoamFile { version 2.0; version 2.0; }", 'h',
       "1:25: error: FoamFile keyword 'version' appears twice"},
      {"missingSemicolon", "FoamFile\n{\n    version 2.0\n    format ascii;\n}\n", 'h',
       "4:5: error: expected ';' after FoamFile entry 'version', found 'format'"},
      {"noClass", "FoamFile { version 2.0; format ascii; object f; }", 'h',
       "1:49: error: the FoamFile header has no 'class' entry"},
      {"badVersion", "FoamFile { version 1.0; format ascii; class scalarField; object f; }", 'h',
       "1:20: error: unsupported FoamFile version '1.0'; gcsph reads version 2.0"},
      {"badFormat", "FoamFile { version 2.0; format text; class scalarField; object f; }", 'h',
       "1:32: error: unknown format 'text'; use ascii or binary"},
      {"unclosedString", "FoamFile { version 2.0; location \"0.5\n; }", 'h',
       "1:34: error: string of FoamFile entry 'location' is not closed by '\"' on its line"},
      {"bigEndian", header("binary", "scalarField", "    arch \"MSB;label=32;scalar=64\";\n") + "0()", 's',
       "5:10: error: arch 'MSB;label=32;scalar=64' is not LSB;label=32;scalar=64; gcsph reads little-endian binary "
       "with 32-bit labels and 64-bit scalars (write the case in ascii to convert)"},
      {"floatScalars", header("binary", "scalarField", "    arch \"LSB;label=32;scalar=32\";\n") + "0()", 's',
       "5:10: error: arch 'LSB;label=32;scalar=32' is not LSB;label=32;scalar=64; gcsph reads little-endian binary "
       "with 32-bit labels and 64-bit scalars (write the case in ascii to convert)"},
      {"wrongClass", vh + "0\n(\n)\n", 's',
       "5:17: error: wrong class 'vectorField': expected scalarField (this file holds another kind of field)"},
      {"wrongClassLabel", sh + "0\n(\n)\n", 'l',
       "5:17: error: wrong class 'scalarField': expected labelField (this file holds another kind of field)"},
      {"noCount", sh + "(\n1\n)\n", 's',
       "8:1: error: expected the list's entry count (a non-negative integer), found '('"},
      {"negativeCount", sh + "-3\n(\n)\n", 's',
       "8:1: error: expected the list's entry count (a non-negative integer), found '-3'"},
      {"badCount", sh + "3x\n(\n)\n", 's',
       "8:1: error: bad entry count '3x'; expected the number of entries of the list"},
      {"noParenthesis", sh + "3\n1\n2\n3\n", 's', "9:1: error: expected '(' opening the list of 3 entries, found '1'"},
      {"fewerEntries", sh + "3\n(\n1\n2\n)\n", 's', "12:1: error: the list ends after 2 entries, but its count says 3"},
      {"moreEntries", sh + "2\n(\n1\n2\n3\n)\n", 's',
       "12:1: error: expected ')' after the 2 entries the count says, found '3' (the list has more entries than its "
       "count)"},
      {"badNumber", sh + "3\n(\n1\n2.5.1\n3\n)\n", 's', "11:1: error: bad number '2.5.1' (entry 1)"},
      {"badNumberWord", sh + "2\n(\n1\nabc\n)\n", 's', "11:1: error: bad number 'abc' (entry 1)"},
      {"plusSign", sh + "1\n(\n+1\n)\n", 's', "10:1: error: bad number '+1' (entry 0)"},
      {"nan", sh + "3\n(\n1\nnan\n3\n)\n", 's', "11:1: error: entry 1 is not finite ('nan'); fields must be finite"},
      {"infinity", sh + "1\n(\n-inf\n)\n", 's', "10:1: error: entry 0 is not finite ('-inf'); fields must be finite"},
      {"overflow", sh + "1\n(\n1e999\n)\n", 's', "10:1: error: bad number '1e999' (entry 0)"},
      {"truncatedAscii", sh + "3\n(\n1\n2\n", 's',
       "9:1: error: unexpected end of file in the list: read 2 of 3 entries"},
      {"unclosedAscii", sh + "2\n(\n1\n2\n", 's', "9:1: error: the list of 2 entries is not closed by ')'"},
      {"trailingGarbage", sh + "1\n(\n1\n)\nextra\n", 's', "12:1: error: trailing garbage after the list: 'extra'"},
      {"secondList", sh + "1\n(\n1\n)\n1\n(\n2\n)\n", 's', "12:1: error: trailing garbage after the list: '1'"},
      {"labelRange", header("ascii", "labelField") + "1\n(\n2147483648\n)\n", 'l',
       "10:1: error: label '2147483648' (entry 0) is out of the 32-bit range"},
      {"labelFraction", header("ascii", "labelField") + "1\n(\n1.5\n)\n", 'l',
       "10:1: error: bad number '1.5' (entry 0)"},
      {"vectorTwoComponents", vh + "1\n(\n(1 2)\n)\n", 'v',
       "10:5: error: vector entry 0 has 2 components; a vector has 3"},
      {"vectorFourComponents", vh + "1\n(\n(1 2 3 4)\n)\n", 'v',
       "10:8: error: vector entry 0 is not closed by ')' after 3 components, found '4'"},
      {"vectorNoParenthesis", vh + "1\n(\n1 2 3\n)\n", 'v',
       "10:1: error: expected '(' opening vector entry 0, found '1'"},
      {"vectorNaN", vh + "1\n(\n(1 nan 3)\n)\n", 'v',
       "10:4: error: entry 0 is not finite ('nan'); fields must be finite"},
      {"vectorFewer", vh + "2\n(\n(1 2 3)\n)\n", 'v',
       "11:1: error: the list ends after 1 entries, but its count says 2"},
      {"truncatedBinary", bh + "3\n(" + bytesOf({1, 2}), 's',
       "9:1: error: truncated binary data: the count 3 needs 3 x 8 bytes and ')', only 16 bytes follow '('"},
      {"truncatedBinaryNoClose", bh + "2\n(" + bytesOf({1, 2}), 's',
       "9:1: error: truncated binary data: the count 2 needs 2 x 8 bytes and ')', only 16 bytes follow '('"},
      {"binaryCountTooSmall", bh + "1\n(" + bytesOf({1, 2}) + ")", 's',
       "8:1: error: binary list of 1 entries is not closed by ')' after its 8 bytes: the count does not match the data "
       "(or the data is corrupt)"},
      {"binaryNaN", bh + "2\n(" + bytesOf({1, std::nan("")}) + ")", 's',
       "9:1: error: entry 1 is not finite (NaN or Inf); fields must be finite"},
      {"binaryTrailing", bh + "1\n(" + bytesOf({1}) + ")x", 's', "9:11: error: trailing garbage after the list: 'x'"},
      {"unclosedComment", sh + "/* never closed\n1\n(\n1\n)\n", 's', "8:1: error: comment '/*' is not closed by '*/'"},
  };
  ScratchFolder scratch;
  const fs::path file = scratch.path() / "f";
  for (const auto& c : cases) {
    test::writeText(file, c.text);
    std::string what = "(no error)";
    try {
      switch (c.reader) {
      case 's':
        readScalarField(file);
        break;
      case 'v':
        readVectorField(file);
        break;
      case 'l':
        readLabelField(file);
        break;
      default:
        readFieldHeader(file);
        break;
      }
    } catch (const FatalIOError& e) {
      what = e.what();
      EXPECT_EQ(e.where().file, file.string()) << c.name;
    }
    EXPECT_EQ(what, file.string() + ":" + c.expected) << c.name;
  }
}

TEST(FieldIO, MissingFileIsAnIOError)
{
  ScratchFolder scratch;
  const fs::path file = scratch.path() / "nothing";
  try {
    readScalarField(file);
    FAIL();
  } catch (const FatalIOError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": error: cannot open field file: No such file or directory (does "
                                                     "it exist? list the time folder to check)");
  }
}

TEST(FieldIO, HeaderOfALargeFileIsReadFromItsStart)
{
  ScratchFolder scratch;
  const fs::path file = scratch.path() / "p";
  std::string longComment = "/*" + std::string(20000, 'c') + "*/\n";
  test::writeText(file, longComment + header("ascii", "scalarField") + "1\n(\n1\n)\n");
  EXPECT_EQ(readFieldHeader(file).className, "scalarField");
  EXPECT_EQ(readScalarField(file), std::vector<double>{1});
}

} // namespace
} // namespace gcsph::core
