// Typed lookup, scoped keys, macros, includes, unknown-key detection, the settings report,
// the writer's round trip and the parser's speed.
#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "core/DictionaryWriter.hpp"
#include "core/Spelling.hpp"

#include <gtest/gtest.h>

#include <ctime>
#include <functional>
#include <iostream>
#include <string>

namespace gcsph::core {
namespace {

const std::string casesDir = std::string(GCSPH_TEST_DATA_DIR) + "/dictionaryCases";

std::string messageOf(const std::function<void()>& f)
{
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Dictionary, TypedLookupOfTheSampleCase)
{
  const Dictionary d = Dictionary::read(casesDir + "/controlDict");
  EXPECT_EQ(d.get<double>("endTime"), 2.5);
  EXPECT_EQ(d.get<float>("endTime"), 2.5f);
  EXPECT_EQ(d.get<double>("deltaT"), 1e-4);
  EXPECT_EQ(d.get<int>("writeInterval"), 100);
  EXPECT_EQ(d.get<std::int64_t>("writeInterval"), 100);
  EXPECT_EQ(d.get<std::string>("backend"), "cpu");
  EXPECT_EQ(d.get<std::string>("title"), "lid-driven cavity");
  EXPECT_TRUE(d.get<bool>("adjustTimeStep"));
  EXPECT_EQ((d.get<std::array<double, 3>>("gravity")), (std::array<double, 3>{0, -9.81, 0}));
  const auto probes = d.get<std::vector<std::array<double, 3>>>("probes");
  ASSERT_EQ(probes.size(), 2u);
  EXPECT_EQ(probes[1][1], 0.9);
  EXPECT_EQ(d.getEnum("backend", {"cpu", "cuda", "auto"}), "cpu");
  EXPECT_EQ(d.keys(), (std::vector<std::string>{"startTime", "endTime", "deltaT", "writeInterval", "backend", "title",
                                                "adjustTimeStep", "gravity", "fluid", "probes", "solids"}));
  EXPECT_EQ(d.get<std::string>("FoamFile/object"), "controlDict");
}

TEST(Dictionary, IncludesAndMacros)
{
  const Dictionary d = Dictionary::read(casesDir + "/controlDict");
  // #include "defaults.inc" inside fluid; $../endTime from the parent scope.
  EXPECT_EQ(d.get<double>("fluid/rho0"), 1000.0);
  EXPECT_EQ(d.get<double>("fluid/nu"), 1e-6);
  EXPECT_EQ(d.get<double>("fluid/cs"), 2.5);
  EXPECT_EQ(d.subDict("fluid").keys(), (std::vector<std::string>{"rho0", "nu", "cs"}));
  // $defaults; merges, the explicit radius overrides the merged one.
  const Dictionary& sphere = d.subDict("solids/sphere");
  EXPECT_EQ(sphere.keys(), (std::vector<std::string>{"density", "radius", "centre"}));
  EXPECT_EQ(sphere.get<double>("density"), 1500.0);
  EXPECT_EQ(sphere.get<double>("radius"), 0.1);
  EXPECT_EQ(d.get<double>("solids/defaults/radius"), 0.05);
  // Values of included files name the included file.
  EXPECT_EQ(d.findEntry("fluid/rho0")->where.str(), casesDir + "/defaults.inc:2:1");
}

TEST(Dictionary, MacroForms)
{
  const Dictionary d = Dictionary::parse(R"(
a 1;
v (1 2 3);
s { x 4; t { y 5; } }
b $a;
c $s/t/y;
l ($a $v 7);
copy $s;
n { m $../a; k $/s/x; }
)");
  EXPECT_EQ(d.get<double>("b"), 1.0);
  EXPECT_EQ(d.get<double>("c"), 5.0);
  EXPECT_EQ(d.findEntry("l")->value.front().list.size(), 3u);  // 1 (1 2 3) 7: three elements
  EXPECT_EQ(d.get<double>("copy/t/y"), 5.0);
  EXPECT_EQ(d.subDict("copy").scope(), "copy");
  EXPECT_EQ(d.get<double>("n/m"), 1.0);
  EXPECT_EQ(d.get<double>("n/k"), 4.0);
  EXPECT_EQ(messageOf([&] { (void)d.get<std::vector<double>>("l"); }),
            "<input>:3:3: error: keyword 'l': expected each element to be a number, found a list of 3 elements");
}

TEST(Dictionary, ListForms)
{
  const Dictionary d = Dictionary::parse("a 3(1 2 3); b 2((0 0 0) (1 1 1)); c 4{0.5}; d (); e (x \"y z\" w);");
  EXPECT_EQ(d.get<std::vector<double>>("a"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ((d.get<std::vector<std::array<double, 3>>>("b").size()), 2u);
  EXPECT_EQ(d.get<std::vector<double>>("c"), (std::vector<double>{0.5, 0.5, 0.5, 0.5}));
  EXPECT_TRUE(d.get<std::vector<double>>("d").empty());
  EXPECT_EQ(d.get<std::vector<std::string>>("e"), (std::vector<std::string>{"x", "y z", "w"}));
}

TEST(Dictionary, BoolsAndIntegers)
{
  const Dictionary d = Dictionary::parse(
      "a yes; b no; c on; d off; e true; f false; g 1e3; h -42; i 9007199254740993; j +7; k .5; l 1.5;");
  for (const char* k : {"a", "c", "e"}) EXPECT_TRUE(d.get<bool>(k)) << k;
  for (const char* k : {"b", "d", "f"}) EXPECT_FALSE(d.get<bool>(k)) << k;
  EXPECT_EQ(d.get<int>("g"), 1000);
  EXPECT_EQ(d.get<int>("h"), -42);
  EXPECT_EQ(d.get<std::int64_t>("i"), 9007199254740993);  // exact, not rounded through double
  EXPECT_EQ(d.get<int>("j"), 7);
  EXPECT_EQ(d.get<double>("k"), 0.5);
  EXPECT_EQ(messageOf([&] { (void)d.get<int>("l"); }),
            "<input>:1:92: error: keyword 'l': expected an integer, found number 1.5");
}

TEST(Dictionary, GetOrDefaultAndSettingsReport)
{
  const Dictionary d = Dictionary::parse("endTime 2; solver { tolerance 1e-6; }", "system/controlDict");
  EXPECT_EQ(d.getOrDefault("endTime", 1.0), 2.0);
  EXPECT_EQ(d.getOrDefault("deltaT", 1e-3), 1e-3);
  EXPECT_EQ(d.getOrDefault("scheme", "wendland"), "wendland");
  const Dictionary& s = d.subDict("solver");
  EXPECT_EQ(s.getOrDefault("tolerance", 1.0), 1e-6);
  EXPECT_EQ(s.getOrDefault("maxIter", 50), 50);
  EXPECT_EQ(d.getEnumOrDefault("backend", {"cpu", "cuda"}, "cpu"), "cpu");
  const std::vector<SettingUsed> expected{{"endTime", "2", false},         {"deltaT", "0.001", true},
                                          {"scheme", "wendland", true},    {"solver/tolerance", "1e-6", false},
                                          {"solver/maxIter", "50", true},  {"backend", "cpu", true}};
  EXPECT_EQ(d.settingsUsed(), expected);
  EXPECT_EQ(s.settingsUsed(), expected);  // one report per file
  EXPECT_EQ(formatSettings("Settings of system/controlDict", d.settingsUsed()),
            "Settings of system/controlDict:\n"
            "    endTime           2\n"
            "    deltaT            0.001     (default)\n"
            "    scheme            wendland  (default)\n"
            "    solver/tolerance  1e-6\n"
            "    solver/maxIter    50        (default)\n"
            "    backend           cpu       (default)\n");
}

TEST(Dictionary, CheckKeysWithHints)
{
  const Dictionary d = Dictionary::parse("endTme 1;\ndeltaT 2;\nfoo 3;\n", "system/controlDict");
  EXPECT_NO_THROW(Dictionary::parse("a 1; b 2;").checkKeys({"a", "b", "c"}));
  EXPECT_EQ(messageOf([&] { d.checkKeys({"endTime", "deltaT"}); }),
            "system/controlDict:1:1: error: keyword 'endTme': unknown keyword in the top-level dictionary; did you "
            "mean 'endTime'?\n"
            "system/controlDict:3:1: error: keyword 'foo': unknown keyword in the top-level dictionary; allowed: "
            "endTime deltaT");
  const Dictionary s = Dictionary::parse("solids\n{\n    sphere { densty 1; }\n}\n", "constant/solidsDict");
  EXPECT_EQ(messageOf([&] { s.subDict("solids/sphere").checkKeys({"density", "radius"}); }),
            "constant/solidsDict:3:14: error: keyword 'solids/sphere/densty': unknown keyword in dictionary "
            "'solids/sphere'; did you mean 'density'?");
}

TEST(Dictionary, MissingAndMistypedKeys)
{
  const Dictionary d = Dictionary::parse("endTime abc;\nsolids\n{\n    sphere { density 1; }\n}\n",
                                         "system/controlDict");
  EXPECT_EQ(messageOf([&] { (void)d.get<double>("endTime"); }),
            "system/controlDict:1:9: error: keyword 'endTime': expected a number, found word 'abc'");
  EXPECT_EQ(messageOf([&] { (void)d.get<double>("deltaT"); }),
            "system/controlDict: error: keyword 'deltaT': required entry not found in the top-level dictionary");
  EXPECT_EQ(messageOf([&] { (void)d.get<double>("solids/sphere/radius"); }),
            "system/controlDict:4:5: error: keyword 'solids/sphere/radius': required entry not found in dictionary "
            "'solids/sphere'");
  EXPECT_EQ(messageOf([&] { (void)d.get<double>("solids/sphere/densty"); }),
            "system/controlDict:4:5: error: keyword 'solids/sphere/densty': required entry not found in dictionary "
            "'solids/sphere'; did you mean 'density'?");
  EXPECT_EQ(messageOf([&] { (void)d.get<double>("solids"); }),
            "system/controlDict:2:1: error: keyword 'solids': expected a value, found a dictionary");
  EXPECT_EQ(messageOf([&] { (void)d.subDict("endTime"); }),
            "system/controlDict:1:1: error: keyword 'endTime': expected a dictionary, found word 'abc'");
  EXPECT_EQ(messageOf([&] { (void)d.get<double>("endTime/x"); }),
            "system/controlDict:1:1: error: keyword 'endTime/x': 'endTime' is word 'abc', not a dictionary");
  EXPECT_EQ(messageOf([&] { (void)d.getEnum("endTime", {"abs", "rel"}); }),
            "system/controlDict:1:9: error: keyword 'endTime': expected one of 'abs', 'rel', found 'abc'; did you "
            "mean 'abs'?");
  EXPECT_FALSE(d.found("solids/sphere/radius"));
  EXPECT_TRUE(d.found("solids/sphere/density"));
  EXPECT_TRUE(d.isDict("solids/sphere"));
  EXPECT_FALSE(d.isDict("endTime"));
}

TEST(Dictionary, WrongTypesName)
{
  const Dictionary d = Dictionary::parse("n 3e9; v (1 2); s \"x\"; w (a 1); f 1e39; b maybe; l (1 2); m 1 2;");
  EXPECT_EQ(messageOf([&] { (void)d.get<int>("n"); }),
            "<input>:1:3: error: keyword 'n': number 3e9 is out of the range of a 32-bit integer");
  EXPECT_EQ(messageOf([&] { (void)d.get<std::array<double, 3>>("v"); }),
            "<input>:1:10: error: keyword 'v': expected a vector (x y z), found a list of 2 elements");
  EXPECT_EQ(messageOf([&] { (void)d.get<double>("s"); }),
            "<input>:1:19: error: keyword 's': expected a number, found string \"x\"");
  EXPECT_EQ(messageOf([&] { (void)d.get<std::vector<std::string>>("w"); }),
            "<input>:1:29: error: keyword 'w': expected each element to be a word or string, found number 1");
  EXPECT_EQ(messageOf([&] { (void)d.get<float>("f"); }),
            "<input>:1:35: error: keyword 'f': number 1e39 is out of the range of a float");
  EXPECT_EQ(messageOf([&] { (void)d.get<bool>("b"); }),
            "<input>:1:43: error: keyword 'b': expected a bool (yes/no, on/off, true/false), found word 'maybe'");
  EXPECT_EQ(messageOf([&] { (void)d.get<std::string>("l"); }),
            "<input>:1:52: error: keyword 'l': expected a word or string, found a list of 2 elements");
  EXPECT_EQ(messageOf([&] { (void)d.get<double>("m"); }),
            "<input>:1:61: error: keyword 'm': expected a number, found 2 values");
}

// The reader takes an integer before '(' as the list's length, so a list written after an
// integer item carries its length (the dictionary fuzzer's find of 2026-12-17: "u 4 4{x}"
// was written "u 4 (x x x x)" and read back as one list, the 4 gone).
TEST(Dictionary, AListAfterAnIntegerKeepsItsLength)
{
  const Dictionary a = Dictionary::parse("u 4 4{x};\nv (1 2(p q) 2 3(r s t));\nw 12 12{7};\nz 3.5 (a b);\n");
  const std::string text = a.toString();
  const Dictionary b = Dictionary::parse(text, "written");
  EXPECT_EQ(a, b) << text;
  EXPECT_EQ(b.toString(), text);
  EXPECT_NE(text.find("u               4 4(x x x x);\n"), std::string::npos) << text;
  EXPECT_NE(text.find("v               (1 2(p q) 2 3(r s t));\n"), std::string::npos) << text;
  EXPECT_NE(text.find("z               3.5 (a b);\n"), std::string::npos) << text;  // not an integer: no length
  ASSERT_EQ(b.findEntry("u")->value.size(), 2u);
}

TEST(Dictionary, WriterRoundTrips)
{
  const Dictionary a = Dictionary::read(casesDir + "/controlDict");
  const std::string text = a.toString();
  const Dictionary b = Dictionary::parse(text, "written");
  EXPECT_EQ(a, b);
  EXPECT_EQ(b.toString(), text);  // writing is a fixed point
  EXPECT_NE(text.find("FoamFile\n{\n    version         2.0;\n"), std::string::npos) << text;
  EXPECT_NE(text.find("endTime         2.5;\n"), std::string::npos) << text;
  EXPECT_NE(text.find("title           \"lid-driven cavity\";\n"), std::string::npos) << text;
  EXPECT_NE(text.find("solids\n{\n    defaults\n    {\n        density         1500;\n"), std::string::npos) << text;

  // Built in code: every value type, awkward strings, long and nested lists.
  Dictionary c;
  c.set("scalar", 0.1);
  c.set("tiny", 5e-324);
  c.set("float", 0.1f);
  c.set("int", -3);
  c.set("big", std::int64_t{1} << 60);
  c.set("flag", true);
  c.set<std::string>("word", "cpu");
  c.set<std::string>("spaced", "a \"quoted\" \\ string");
  c.set<std::string>("numeric", "12");
  c.set("vector", std::array<double, 3>{1, -2, 3.25});
  std::vector<double> many(25);
  for (std::size_t i = 0; i < many.size(); ++i) many[i] = 0.1 * static_cast<double>(i);
  c.set("many", many);
  c.set("points", std::vector<std::array<double, 3>>(12, std::array<double, 3>{1, 2, 3}));
  c.set("names", std::vector<std::string>{"x", "y z"});
  c.set("solids/sphere/density", 1500.0);
  c.addSubDict("empty");
  const Dictionary d = Dictionary::parse(c.toString());
  EXPECT_EQ(c, d) << c.toString();
  EXPECT_EQ(d.get<std::string>("spaced"), "a \"quoted\" \\ string");
  EXPECT_EQ(d.get<std::string>("numeric"), "12");
  EXPECT_EQ(d.get<double>("tiny"), 5e-324);
  EXPECT_EQ(d.get<float>("float"), 0.1f);
  EXPECT_EQ(d.get<std::int64_t>("big"), std::int64_t{1} << 60);
  EXPECT_EQ(d.get<std::vector<double>>("many"), many);
  EXPECT_TRUE(d.subDict("empty").keys().empty());
  EXPECT_NE(c.toString().find("many            25\n(\n    0\n    0.1\n"), std::string::npos) << c.toString();
}

TEST(Dictionary, SourceRangesOfValues)
{
  const std::string text = "a   1.5 ; // c\nb { c (1 2)  ; }\n";
  const Dictionary d = Dictionary::parse(text, "f");
  const auto& ra = d.findEntry("a")->range;
  EXPECT_EQ(text.substr(ra.begin, ra.end - ra.begin), "1.5");
  const auto& rc = d.findEntry("b/c")->range;
  EXPECT_EQ(text.substr(rc.begin, rc.end - rc.begin), "(1 2)");
  const auto& rb = d.findEntry("b")->range;
  EXPECT_EQ(text.substr(rb.begin, rb.end - rb.begin), "{ c (1 2)  ; }");
  EXPECT_EQ(d.subDict("b").bodyEnd().begin, text.find('}'));
  EXPECT_EQ(d.bodyEnd().begin, text.size());
}

TEST(Dictionary, Spelling)
{
  EXPECT_EQ(editDistance("endTime", "endTime"), 0u);
  EXPECT_EQ(editDistance("endTme", "endTime"), 1u);
  EXPECT_EQ(editDistance("ednTime", "endTime"), 1u);  // a transposition costs 1
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(closestMatch("densty", {"radius", "density"}), "density");
  EXPECT_EQ(closestMatch("xyz", {"radius", "density"}), "");
}

TEST(Dictionary, LargeListsParse)
{
  std::string text = "points 100000\n(\n";
  for (int i = 0; i < 100000; ++i) text += "(" + std::to_string(i) + " 0.5 -1.25e-3)\n";
  text += ");\nvalues 100000(";
  for (int i = 0; i < 100000; ++i) text += std::to_string(i * 0.001) + " ";
  text += ");\n";
  // Speed is a benchmark's business, not a unit test's: this checks the content only.
  const Dictionary d = Dictionary::parse(text);
  const auto points = d.get<std::vector<std::array<double, 3>>>("points");
  const auto values = d.get<std::vector<double>>("values");
  EXPECT_EQ(points.size(), 100000u);
  EXPECT_EQ(values.size(), 100000u);
  EXPECT_EQ(points[99999][0], 99999.0);
  EXPECT_EQ(points[12345][2], -1.25e-3);
  EXPECT_DOUBLE_EQ(values[99999], 99.999);
}

}  // namespace
}  // namespace gcsph::core
