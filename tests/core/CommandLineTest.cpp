#include "core/CommandLine.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gcsph::core {
namespace {

// argv for the parser: the program name, then the words.
class Argv {
public:
  Argv(std::initializer_list<std::string> words) : words_{"gcsphTest"}
  {
    words_.insert(words_.end(), words.begin(), words.end());
    for (auto& w : words_) ptrs_.push_back(w.data());
    ptrs_.push_back(nullptr);
  }
  int argc() const { return static_cast<int>(words_.size()); }
  char** argv() { return ptrs_.data(); }

private:
  std::vector<std::string> words_;
  std::vector<char*> ptrs_;
};

CommandLine solverLike()
{
  return CommandLine("gcsphTest", "Tests the command line.", {.times = true, .backend = true, .threads = true});
}

std::string parseError(CommandLine& cl, Argv args)
{
  try {
    cl.parse(args.argc(), args.argv());
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(CommandLine, DefaultsWhenNothingIsGiven)
{
  auto cl = solverLike();
  Argv args{};
  cl.parse(args.argc(), args.argv());
  EXPECT_FALSE(cl.helpRequested());
  EXPECT_EQ(cl.casePath(), std::filesystem::path("."));
  EXPECT_FALSE(cl.timeRanges().has_value());
  EXPECT_FALSE(cl.latestTime());
  EXPECT_FALSE(cl.backend().has_value());
  EXPECT_FALSE(cl.threads().has_value());
  EXPECT_TRUE(cl.showBanner());
}

TEST(CommandLine, SingleDashLongOptions)
{
  auto cl = solverLike();
  Argv args{"-case", "cases/cavity", "-time", "0.1,0.5:1", "-backend", "cuda", "-threads", "3", "-noBanner"};
  cl.parse(args.argc(), args.argv());
  EXPECT_EQ(cl.casePath(), std::filesystem::path("cases/cavity"));
  ASSERT_TRUE(cl.timeRanges().has_value());
  EXPECT_EQ(*cl.timeRanges(), "0.1,0.5:1");
  ASSERT_TRUE(cl.backend().has_value());
  EXPECT_EQ(*cl.backend(), "cuda");
  ASSERT_TRUE(cl.threads().has_value());
  EXPECT_EQ(*cl.threads(), 3);
  EXPECT_FALSE(cl.showBanner());
}

TEST(CommandLine, LatestTime)
{
  auto cl = solverLike();
  Argv args{"-latestTime"};
  cl.parse(args.argc(), args.argv());
  EXPECT_TRUE(cl.latestTime());
  EXPECT_FALSE(cl.timeRanges().has_value());
}

TEST(CommandLine, UnknownOptionNamesProgramOptionAndHelp)
{
  auto cl = solverLike();
  EXPECT_EQ(parseError(cl, Argv{"-bogus"}), "gcsphTest: unrecognised option '-bogus' (see gcsphTest -help)");
}

TEST(CommandLine, NoAbbreviations)
{
  auto cl = solverLike();
  EXPECT_EQ(parseError(cl, Argv{"-lat"}), "gcsphTest: unrecognised option '-lat' (see gcsphTest -help)");
}

TEST(CommandLine, CommonOptionsAreChosenByTheExecutable)
{
  CommandLine tool("gcsphDictionary", "A dictionary tool.");  // no -backend, -time, -threads
  EXPECT_EQ(parseError(tool, Argv{"-backend", "cpu"}),
            "gcsphDictionary: unrecognised option '-backend' (see gcsphDictionary -help)");
  EXPECT_NE(parseError(tool, Argv{"-latestTime"}).find("unrecognised option '-latestTime'"), std::string::npos);
  EXPECT_FALSE(tool.backend().has_value());
  EXPECT_FALSE(tool.latestTime());
  EXPECT_EQ(tool.usage().find("-backend"), std::string::npos);
  EXPECT_NE(tool.usage().find("-case DIR"), std::string::npos);
}

TEST(CommandLine, MissingValue)
{
  auto cl = solverLike();
  const std::string msg = parseError(cl, Argv{"-case"});
  EXPECT_NE(msg.find("gcsphTest: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("'-case'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(see gcsphTest -help)"), std::string::npos) << msg;
}

TEST(CommandLine, BadValues)
{
  auto cl = solverLike();
  EXPECT_EQ(parseError(cl, Argv{"-backend", "gpu"}),
            "gcsphTest: -backend 'gpu' is not a back-end: expected cpu, cuda or auto (see gcsphTest -help)");
  EXPECT_EQ(parseError(cl, Argv{"-threads", "0"}),
            "gcsphTest: -threads 0: the number of threads must be at least 1 (see gcsphTest -help)");
  const std::string notInt = parseError(cl, Argv{"-threads", "two"});
  EXPECT_NE(notInt.find("'-threads'"), std::string::npos) << notInt;
  EXPECT_NE(notInt.find("invalid"), std::string::npos) << notInt;
  EXPECT_EQ(parseError(cl, Argv{"-time", "1", "-latestTime"}),
            "gcsphTest: give -time or -latestTime, not both (see gcsphTest -help)");
}

TEST(CommandLine, HelpSkipsEveryOtherCheck)
{
  auto cl = solverLike();
  cl.addArgument("input", "the input file");
  Argv args{"-help", "-threads", "0"};
  cl.parse(args.argc(), args.argv());
  EXPECT_TRUE(cl.helpRequested());
}

TEST(CommandLine, OwnOptionsAndPositionalArguments)
{
  CommandLine cl("gcsphTool", "Does things to files.");
  po::options_description own("gcsphTool options");
  int count = 0;
  own.add_options()("count", po::value<int>(&count)->default_value(4)->value_name("N"), "how many")(
      "overwrite", "replace existing output");
  cl.addOptions(own);
  cl.addArgument("dict", "the dictionary");
  cl.addArgument("more", "further files", false, true);

  Argv args{"system/controlDict", "-count", "7", "a", "b", "-overwrite"};
  cl.parse(args.argc(), args.argv());
  EXPECT_EQ(count, 7);  // stored through po::value<int>(&count) by notify
  EXPECT_EQ(cl.get<int>("count"), 7);
  EXPECT_TRUE(cl.given("overwrite"));
  EXPECT_EQ(cl.argument("dict"), "system/controlDict");
  EXPECT_EQ(cl.arguments("more"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(cl.argument("more"), "a");
  EXPECT_THROW(cl.argument("nope"), Error);

  Argv onlyDict{"d"};
  cl.parse(onlyDict.argc(), onlyDict.argv());
  EXPECT_EQ(count, 4);
  EXPECT_FALSE(cl.given("overwrite"));
  EXPECT_TRUE(cl.arguments("more").empty());
}

TEST(CommandLine, PositionalArgumentErrors)
{
  CommandLine cl("gcsphTool", "Takes one file.");
  cl.addArgument("file", "the file");
  EXPECT_EQ(parseError(cl, Argv{}), "gcsphTool: missing argument <file> (see gcsphTool -help)");
  EXPECT_EQ(parseError(cl, Argv{"a", "b"}), "gcsphTool: too many arguments (expected 1) (see gcsphTool -help)");

  CommandLine none("gcsphNone", "Takes no file.");
  EXPECT_EQ(parseError(none, Argv{"a"}), "gcsphNone: too many arguments (expected none) (see gcsphNone -help)");

  CommandLine bad("gcsphBad", "Declares arguments wrongly.");
  bad.addArgument("rest", "everything", false, true);
  EXPECT_THROW(bad.addArgument("after", "after the rest"), Error);
  CommandLine twice("gcsphTwice", "Declares one twice.");
  twice.addArgument("a", "a");
  EXPECT_THROW(twice.addArgument("a", "again"), Error);
}

TEST(CommandLine, UsageListsEverything)
{
  auto cl = solverLike();
  po::options_description own("gcsphTest options");
  own.add_options()("dict", po::value<std::string>()->value_name("FILE"), "the dictionary to use");
  cl.addOptions(own);
  cl.addArgument("field", "the field name");
  const std::string u = cl.usage();
  EXPECT_EQ(u.rfind("Usage: gcsphTest [OPTIONS] <field>\n\nTests the command line.\n", 0), 0u) << u;
  for (const char* s : {"Arguments:", "<field>", "the field name", "gcsphTest options:", "-dict FILE",
                        "Common options:", "-help", "-case DIR (=.)", "-time RANGES", "-latestTime", "-backend NAME",
                        "-threads N", "-noBanner"})
    EXPECT_NE(u.find(s), std::string::npos) << "missing '" << s << "' in\n" << u;
  EXPECT_EQ(u.find("--"), std::string::npos) << "usage must show single-dash options:\n" << u;
  EXPECT_EQ(u.find("gcsph-positional-"), std::string::npos) << u;
}

TEST(CommandLine, ParseOrExit)
{
  std::ostringstream out, err;
  {
    auto cl = solverLike();
    Argv args{"-help"};
    const auto rc = cl.parseOrExit(args.argc(), args.argv(), out, err);
    ASSERT_TRUE(rc.has_value());
    EXPECT_EQ(*rc, 0);
    EXPECT_EQ(out.str(), cl.usage());
    EXPECT_TRUE(err.str().empty());
  }
  out.str("");
  {
    auto cl = solverLike();
    Argv args{"-nope"};
    const auto rc = cl.parseOrExit(args.argc(), args.argv(), out, err);
    ASSERT_TRUE(rc.has_value());
    EXPECT_EQ(*rc, 1);
    EXPECT_EQ(err.str(), "gcsphTest: unrecognised option '-nope' (see gcsphTest -help)\n");
    EXPECT_TRUE(out.str().empty());
  }
  err.str("");
  {
    auto cl = solverLike();
    Argv args{"-case", "x"};
    EXPECT_FALSE(cl.parseOrExit(args.argc(), args.argv(), out, err).has_value());
    EXPECT_TRUE(out.str().empty());
    EXPECT_TRUE(err.str().empty());
  }
}

// runMain: the exit code of fn passes through; each kind of escaping exception becomes one
// FATAL block on err and exit code 1.
TEST(RunMain, PassesTheExitCodeThrough)
{
  Argv args{"x"};
  std::ostringstream err;
  EXPECT_EQ(runMain(args.argc(), args.argv(), [](int argc, char**) { return argc == 2 ? 0 : 5; }, err), 0);
  EXPECT_EQ(runMain(args.argc(), args.argv(), [](int, char**) { return 3; }, err), 3);
  EXPECT_TRUE(err.str().empty());
}

TEST(RunMain, FatalIOError)
{
  Argv args{};
  std::ostringstream err;
  const int rc = runMain(
      args.argc(), args.argv(),
      [](int, char**) -> int {
        throw FatalIOError(SourceLocation{"system/controlDict", 12, 10}, "expected a number, found word 'abc'",
                           "endTime");
      },
      err);
  EXPECT_EQ(rc, 1);
  EXPECT_EQ(err.str(),
            "\n--> gcsph FATAL IO ERROR (gcsphTest):\n"
            "system/controlDict:12:10: error: keyword 'endTime': expected a number, found word 'abc'\n"
            "\nexiting with code 1\n");
}

TEST(RunMain, ErrorAndStdException)
{
  Argv args{};
  std::ostringstream err;
  EXPECT_EQ(runMain(args.argc(), args.argv(), [](int, char**) -> int { throw Error("case directory missing"); }, err),
            1);
  EXPECT_EQ(err.str(), "\n--> gcsph FATAL ERROR (gcsphTest):\ncase directory missing\n\nexiting with code 1\n");
  err.str("");
  EXPECT_EQ(runMain(args.argc(), args.argv(), [](int, char**) -> int { throw std::runtime_error("no CUDA device"); },
                    err),
            1);
  EXPECT_NE(err.str().find("--> gcsph FATAL ERROR (gcsphTest):\nno CUDA device\n"), std::string::npos) << err.str();
  err.str("");
  EXPECT_EQ(runMain(args.argc(), args.argv(), [](int, char**) -> int { throw std::bad_alloc(); }, err), 1);
  EXPECT_NE(err.str().find("out of memory"), std::string::npos) << err.str();
  err.str("");
  EXPECT_EQ(runMain(args.argc(), args.argv(), [](int, char**) -> int { throw 42; }, err), 1);
  EXPECT_NE(err.str().find("unknown exception"), std::string::npos) << err.str();
}

TEST(RunMain, ProgramNameIsTheBaseName)
{
  std::string a0 = "/opt/gcsph/bin/gcsphSolve";
  char* argv[] = {a0.data(), nullptr};
  std::ostringstream err;
  runMain(1, argv, [](int, char**) -> int { throw Error("x"); }, err);
  EXPECT_NE(err.str().find("(gcsphSolve):"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace gcsph::core
