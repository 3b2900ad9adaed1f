// Malformed and hostile dictionaries, each with the exact message a user gets. The
// messages are the interface: a user must find the file, line, column and what to fix.
#include "core/Dictionary.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gcsph::core {
namespace {

struct BadInput {
  const char* name;
  std::string text;
  std::string expected;  // the full what()
  bool fromFile = true;  // parsed with tests/core/dictionaryCases as the #include folder
};

std::string nested(const std::string& open, int n)
{
  std::string s;
  for (int i = 0; i < n; ++i) s += open;
  return s;
}

const std::vector<BadInput>& badInputs()
{
  static const std::vector<BadInput> table{
      {"emptyFile", "", "test: error: empty dictionary: the file has no entries"},
      {"onlyComments", "// nothing\n/* here */\n", "test: error: empty dictionary: the file has no entries"},
      {"unterminatedString", "a \"abc;", "test:1:3: error: unterminated string: missing closing '\"' on the same line"},
      {"stringAcrossLines", "a \"ab\ncd\";",
       "test:1:3: error: unterminated string: missing closing '\"' on the same line"},
      {"unterminatedComment", "a 1; /* x", "test:1:6: error: unterminated comment: '/*' has no closing '*/'"},
      {"unclosedBrace", "a { b 1;", "test:1:3: error: unexpected end of file: the '{' of 'a' has no matching '}'"},
      {"extraClosingBrace", "a 1; }", "test:1:6: error: unexpected '}' without a matching '{'"},
      {"listClosedBySemicolon", "a (1 2;",
       "test:1:7: error: expected a list element or the ')' closing the list opened at line 1, column 3, found ';'"},
      {"unterminatedList", "a (1 2", "test:1:3: error: unterminated list: '(' has no matching ')'"},
      {"strayClosingParenthesis", "a 1);", "test:1:4: error: keyword 'a': unexpected ')' without a matching '('"},
      {"missingSemicolonAtEnd", "a 1",
       "test:1:3: error: keyword 'a': missing ';' at the end of the value (found end of file)"},
      {"missingSemicolonBeforeBrace", "s { a 1 }",
       "test:1:7: error: keyword 's/a': missing ';' at the end of the value (found '}')"},
      {"missingSemicolonNextLine", "a 1\nb 2;",
       "test:1:3: error: keyword 'a': missing ';' at the end of the value (line 2 goes on with word 'b')"},
      {"missingValue", "a ;", "test:1:3: error: keyword 'a': missing value before ';'"},
      {"keywordAlone", "a", "test:1:2: error: keyword 'a': missing value and ';' (found end of file)"},
      {"straySemicolon", "; a 1;", "test:1:1: error: expected a keyword, found ';'"},
      {"numberAsKeyword", "1 2;", "test:1:1: error: expected a keyword, found number 1"},
      {"stringAsKeyword", "\"a\" 1;", "test:1:1: error: expected a keyword, found string \"a\""},
      {"listAsKeyword", "(1 2);", "test:1:1: error: expected a keyword, found '('"},
      {"braceInValue", "a x { b 2; }",
       "test:1:5: error: keyword 'a': unexpected '{' in a value (the '{' of a sub-dictionary must follow its keyword)"},
      {"braceInList", "a (x { });",
       "test:1:6: error: expected a list element or the ')' closing the list opened at line 1, column 3, found '{'"},
      {"duplicateKey", "a 1;\na 2;", "test:2:1: error: keyword 'a': duplicate entry (first defined at test:1:1)"},
      {"duplicateDictionary", "s { }\ns { }",
       "test:2:1: error: keyword 's': duplicate entry (first defined at test:1:1)"},
      {"duplicateInSubDictionary", "s { a 1; a 2; }",
       "test:1:10: error: keyword 's/a': duplicate entry (first defined at test:1:5)"},
      {"slashInKeyword", "a/b 1;",
       "test:1:1: error: keyword 'a/b': a keyword must not contain '/' (it separates the scopes of a lookup)"},
      {"hugeNumber", "a 1e400;", "test:1:3: error: number '1e400' is out of the range of a double"},
      {"hugeNegativeNumber", "a (1 -1e999);", "test:1:6: error: number '-1e999' is out of the range of a double"},
      {"nanLiteral", "a nan;", "test:1:3: error: 'nan' is not a finite number"},
      {"infLiteral", "a -Inf;", "test:1:3: error: '-Inf' is not a finite number"},
      {"infinityInList", "a (1 Infinity);", "test:1:6: error: 'Infinity' is not a finite number"},
      {"twoDecimalPoints", "a 1.2.3;", "test:1:3: error: malformed number '1.2.3'"},
      {"numberWithLetters", "a 2D;", "test:1:3: error: malformed number '2D'"},
      {"hexNumber", "a 0x10;", "test:1:3: error: malformed number '0x10'"},
      {"listLengthMismatch", "a 3(1 2);", "test:1:3: error: the list's length 3 does not match its 2 elements"},
      {"uniformListTooLarge", "a 5000000{1};",
       "test:1:3: error: the uniform list 5000000{...} is too large (at most 4000000 values)"},
      {"uniformListUnclosed", "a 3{1;",
       "test:1:6: error: expected the '}' closing the uniform list opened at line 1, column 4, found ';'"},
      {"invalidUtf8Byte", "a \xff;", "test:1:3: error: invalid UTF-8 byte 0xff"},
      {"overlongUtf8", "a \"\xc0\xaf\";", "test:1:4: error: invalid UTF-8 byte 0xc0"},
      {"truncatedUtf8", "a 1;\nb \"\xe2\x82\";", "test:2:4: error: invalid UTF-8 byte 0xe2"},
      {"utf8Surrogate", "a \"\xed\xa0\x80\";", "test:1:4: error: invalid UTF-8 byte 0xed"},
      {"controlCharacter", "a \x01;", "test:1:3: error: control character 0x01 is not allowed in a dictionary"},
      {"nulByte", std::string("a 1;\0", 5), "test:1:5: error: control character 0x00 is not allowed in a dictionary"},
      {"unknownMacro", "a $b;", "test:1:3: error: unknown macro '$b': no entry 'b' in the top-level dictionary"},
      {"unknownMacroWithHint", "alpha 1; b $alpah;",
       "test:1:12: error: unknown macro '$alpah': no entry 'alpah' in the top-level dictionary; did you mean "
       "'alpha'?"},
      {"unknownScopedMacro", "s { x 1; } a $s/y;",
       "test:1:14: error: unknown macro '$s/y': no entry 'y' in 's'; did you mean 'x'?"},
      {"recursiveMacro", "a $a;", "test:1:3: error: recursive macro '$a': it refers to the entry being defined"},
      {"recursiveDictionaryMacro", "s { x $s; }",
       "test:1:7: error: recursive macro '$s': it refers to the entry being defined"},
      {"recursiveScopedMacro", "s { x 1; y $s/x; }",
       "test:1:12: error: recursive macro '$s/x': it refers to the entry being defined"},
      {"macroAboveTop", "a $../b;", "test:1:3: error: macro '$../b' goes above the top-level dictionary"},
      {"macroThroughValue", "a 1; b $a/c;", "test:1:8: error: macro '$a/c': 'a' is number 1, not a dictionary"},
      {"malformedMacro", "a 1; b $a/../c;", "test:1:8: error: malformed macro name '$a/../c'"},
      {"uniformListOfNothing", "a 2{};", "test:1:5: error: expected the value of the uniform list 2{...}, found '}'"},
      {"dictionaryMacroInValue", "s { x 1; } a 1 $s;",
       "test:1:16: error: keyword 'a': macro '$s' names a dictionary: use it as the whole value ('key $s;') or alone "
       "to merge its entries"},
      {"dictionaryMacroInList", "s { x 1; } a (1 $s);",
       "test:1:17: error: macro '$s' names a dictionary, which cannot be a list element"},
      {"mergeOfAValue", "a 1; $a;",
       "test:1:6: error: macro '$a' at the start of an entry must name a dictionary to merge, but 'a' is number 1"},
      {"dollarWithoutName", "a $ ;", "test:1:3: error: '$' must be followed by a name without space"},
      {"includeCycle", "#include \"cycleA.inc\"",
       "cycleB.inc:2:1: error: #include cycle: cycleA.inc -> cycleB.inc -> cycleA.inc"},
      {"includeSelf", "#include \"self.inc\"", "self.inc:2:1: error: #include cycle: self.inc -> self.inc"},
      {"includeMissingFile", "a 1;\n#include \"missing.inc\"",
       "test:2:1: error: cannot open the included file 'missing.inc'"},
      {"includeWithoutQuotes", "#include missing.inc",
       "test:1:1: error: #include must be followed by a quoted file name, found word 'missing.inc'"},
      {"includeOfBadFile", "#include \"badNumber.inc\"", "badNumber.inc:1:5: error: malformed number '1.2.3'"},
      {"includeFromMemory", "#include \"defaults.inc\"",
       "test:1:1: error: #include \"defaults.inc\" cannot be resolved: this dictionary was not read from a file",
       false},
      {"unknownDirective", "#inputMode merge", "test:1:1: error: unknown directive '#inputMode' (only #include is supported)"},
      {"directiveInValue", "a #include \"x\";",
       "test:1:3: error: keyword 'a': directive '#include' is only allowed between entries"},
      {"deeplyNestedLists", "a " + nested("(", 100), "test:1:67: error: dictionaries and lists nested deeper than 64 levels"},
      {"deeplyNestedDictionaries", nested("a { ", 100),
       "test:1:259: error: dictionaries and lists nested deeper than 64 levels"},
  };
  return table;
}

class DictionaryBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(DictionaryBadInput, FailsWithTheExactMessage)
{
  const BadInput& bad = GetParam();
  const std::optional<std::filesystem::path> includeDir =
      bad.fromFile ? std::optional<std::filesystem::path>(std::string(GCSPH_TEST_DATA_DIR) + "/dictionaryCases")
                   : std::nullopt;
  try {
    (void)Dictionary::parse(bad.text, "test", includeDir);
    FAIL() << "no error for: " << bad.text;
  } catch (const FatalIOError& e) {
    EXPECT_EQ(std::string(e.what()), bad.expected);
  }
}

INSTANTIATE_TEST_SUITE_P(Table, DictionaryBadInput, ::testing::ValuesIn(badInputs()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

TEST(DictionaryBadInput, TableHasAtLeastFortyCases) { EXPECT_GE(badInputs().size(), 40u); }

TEST(DictionaryBadInput, MissingFileNamesIt)
{
  try {
    (void)Dictionary::read("no/such/controlDict");
    FAIL();
  } catch (const FatalIOError& e) {
    EXPECT_EQ(std::string(e.what()), "no/such/controlDict: error: cannot open the dictionary file");
  }
}

}  // namespace
}  // namespace gcsph::core
