#pragma once
// The command line shared by every gcsph executable (DESIGN.md, Executables), OpenFOAM
// style: single-dash long options (`-case DIR`, `-latestTime`), parsed by
// Boost.program_options with `allow_long_disguise` on top of the default style.
//
// Each executable picks which of the common options it accepts (the solver takes
// -backend, a dictionary tool does not), adds its own options as a
// po::options_description and its positional arguments, then calls parseOrExit:
//
//   core::CommandLine cl("gcsphFillFluid", "Fills the fluid regions of system/particleDict.",
//                        {.backend = true, .threads = true});
//   po::options_description own("gcsphFillFluid options");
//   own.add_options()("overwrite", "replace an existing 0/ folder");
//   cl.addOptions(own);
//   if (auto rc = cl.parseOrExit(argc, argv)) return *rc;
//
// -help is always accepted; it prints the usage and ends the program with exit code 0.
// A bad command line ends it with one message naming the program, the offending option
// and "see <program> -help", and exit code 1.
#include <boost/program_options.hpp>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace gcsph::core {

namespace po = boost::program_options;

// Which common options an executable accepts (-help always).
struct CommonOptions {
  bool caseDir = true;    // -case DIR (default: the current directory)
  bool times = false;     // -time RANGES and -latestTime
  bool backend = false;   // -backend cpu|cuda|auto
  bool threads = false;   // -threads N (OpenMP threads)
  bool noBanner = true;   // -noBanner
};

class CommandLine {
public:
  CommandLine(std::string application, std::string synopsis, CommonOptions common = {});

  const std::string& application() const { return application_; }

  // Adds the executable's own options, listed under "<application> options" in -help. Options
  // are named without dashes ("overwrite", "dict"); the user writes them with one.
  CommandLine& addOptions(const po::options_description& options);

  // Adds a positional argument. A required one must be given; `repeated` takes every
  // remaining positional word (zero or more unless required, then at least one). Only the
  // last positional argument may be repeated. Read them with argument()/arguments().
  CommandLine& addArgument(const std::string& name, const std::string& help, bool required = true,
                           bool repeated = false);

  // Parses argv. Throws core::Error on any defect, with a message naming the program
  // and the offending option or argument and ending in "(see <program> -help)".
  // After -help nothing else is checked (helpRequested() is true).
  void parse(int argc, const char* const argv[]);

  // What executables call from main: parses, prints the usage after -help (returns 0) or
  // the one-line error to `err` (returns 1); on success applies -threads to OpenMP and
  // returns nothing, and the program goes on.
  std::optional<int> parseOrExit(int argc, const char* const argv[], std::ostream& out, std::ostream& err);
  std::optional<int> parseOrExit(int argc, const char* const argv[]);
  std::optional<int> parseOrExit(int argc, char* argv[]);

  // The usage text printed by -help.
  std::string usage() const;

  bool helpRequested() const { return help_; }

  // Common options (valid after parse; an option the executable does not accept reads as
  // not given).
  std::filesystem::path casePath() const;               // -case, default "."
  std::optional<std::string> timeRanges() const;        // -time, OpenFOAM syntax, checked by CaseDirectory
  bool latestTime() const;                              // -latestTime
  std::optional<std::string> backend() const;           // -backend: "cpu" | "cuda" | "auto"
  std::optional<int> threads() const;                   // -threads, >= 1
  bool showBanner() const;                              // false after -noBanner

  // The executable's own options.
  bool given(const std::string& name) const { return vm_.count(name) > 0; }
  template <class T>
  T get(const std::string& name) const
  {
    return vm_[name].as<T>();
  }
  const po::variables_map& values() const { return vm_; }

  // Positional arguments by name: the single value (empty when optional and absent)
  // or all values of a repeated one.
  std::string argument(const std::string& name) const;
  std::vector<std::string> arguments(const std::string& name) const;

private:
  struct Argument {
    std::string name;
    std::string help;
    bool required;
    bool repeated;
  };

  std::string application_;
  std::string synopsis_;
  CommonOptions common_;
  po::options_description commonOptions_;
  std::vector<po::options_description> ownOptions_;
  std::vector<Argument> arguments_;
  po::variables_map vm_;
  bool help_ = false;
};

// The body of every executable's main:
//   int main(int argc, char* argv[]) { return gcsph::core::runMain(argc, argv, run); }
// Runs fn(argc, argv) and returns its exit code. A core::FatalIOError, core::Error or any
// other std::exception escaping fn is printed to `err` as an OpenFOAM-style block
//   --> gcsph FATAL IO ERROR (gcsphSolve):        (FATAL ERROR for other errors)
//   system/controlDict:12:10: error: keyword 'endTime': expected a number, found word 'abc'
// and runMain returns 1; so every error a user can cause ends the program with one clear
// message and a non-zero exit code, never with std::terminate.
int runMain(int argc, char* argv[], const std::function<int(int, char*[])>& fn, std::ostream& err);
int runMain(int argc, char* argv[], const std::function<int(int, char*[])>& fn);

}  // namespace gcsph::core
