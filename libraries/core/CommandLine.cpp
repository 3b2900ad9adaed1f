#include "core/CommandLine.hpp"

#include "core/Error.hpp"

#include <omp.h>

#include <algorithm>
#include <iostream>
#include <sstream>

namespace gcsph::core {

namespace {

// Positional arguments are hidden options of this prefix so that they never clash with
// an executable's own option of the same name.
const std::string positionalPrefix = "gcsph-positional-";

// One row of -help: "  -name PARAM" padded to a column, then the description.
void printOption(std::ostream& os, const po::option_description& o)
{
  std::string left = "  -" + o.long_name();
  const std::string param = o.format_parameter();
  if (!param.empty()) left += " " + param;
  constexpr std::size_t column = 28;
  os << left;
  if (left.size() + 2 > column)
    os << "\n" << std::string(column, ' ');
  else
    os << std::string(column - left.size(), ' ');
  os << o.description() << "\n";
}

}  // namespace

CommandLine::CommandLine(std::string application, std::string synopsis, CommonOptions common)
    : application_(std::move(application)), synopsis_(std::move(synopsis)), common_(common),
      commonOptions_()
{
  auto add = commonOptions_.add_options();
  add("help", "print this usage and exit");
  if (common_.caseDir)
    add("case", po::value<std::string>()->value_name("DIR")->default_value("."), "case directory");
  if (common_.times) {
    add("time", po::value<std::string>()->value_name("RANGES"),
        "times to process, OpenFOAM syntax: 0.5 | 0:1 | :1 | 1: | 0.1,0.5:1");
    add("latestTime", "process the latest time folder only");
  }
  if (common_.backend)
    add("backend", po::value<std::string>()->value_name("NAME"),
        "execution back-end: cpu | cuda | auto (overrides controlDict)");
  if (common_.threads) add("threads", po::value<int>()->value_name("N"), "OpenMP threads (default: all cores)");
  if (common_.noBanner) add("noBanner", "do not print the banner");
}

CommandLine& CommandLine::addOptions(const po::options_description& options)
{
  ownOptions_.emplace_back(options);
  return *this;
}

CommandLine& CommandLine::addArgument(const std::string& name, const std::string& help, bool required, bool repeated)
{
  if (!arguments_.empty() && arguments_.back().repeated)
    throw Error(application_ + ": argument <" + name + "> follows the repeated argument <" + arguments_.back().name +
                ">; only the last positional argument may be repeated");
  if (std::any_of(arguments_.begin(), arguments_.end(), [&](const Argument& a) { return a.name == name; }))
    throw Error(application_ + ": positional argument <" + name + "> is declared twice");
  if (required && !arguments_.empty() && !arguments_.back().required)
    throw Error(application_ + ": required argument <" + name + "> follows the optional argument <" +
                arguments_.back().name + ">");
  arguments_.push_back(Argument{name, help, required, repeated});
  return *this;
}

void CommandLine::parse(int argc, const char* const argv[])
{
  po::options_description all;
  all.add(commonOptions_);
  for (const auto& own : ownOptions_) all.add(own);
  po::options_description hidden;
  po::positional_options_description positional;
  for (const auto& a : arguments_) {
    const std::string key = positionalPrefix + a.name;
    if (a.repeated) {
      hidden.add_options()(key.c_str(), po::value<std::vector<std::string>>());
      positional.add(key.c_str(), -1);
    } else {
      hidden.add_options()(key.c_str(), po::value<std::string>());
      positional.add(key.c_str(), 1);
    }
  }
  all.add(hidden);

  const std::string seeHelp = " (see " + application_ + " -help)";
  vm_.clear();
  help_ = false;
  try {
    // Options must be spelt out, as in OpenFOAM: with Boost's prefix guessing a script's
    // "-lat" would change meaning the day an executable gains an option "-latitude".
    const int style = (po::command_line_style::default_style | po::command_line_style::allow_long_disguise) &
                      ~po::command_line_style::allow_guessing;
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).style(style).run(), vm_);
    if (vm_.count("help") > 0) {
      help_ = true;
      return;
    }
    po::notify(vm_);
  } catch (const po::too_many_positional_options_error&) {
    std::string expected = arguments_.empty() ? std::string("none") : std::to_string(arguments_.size());
    throw Error(application_ + ": too many arguments (expected " + expected + ")" + seeHelp);
  } catch (const po::error& e) {
    std::string what = e.what();
    // Boost names a disguised long option with the unix "--" prefix; users type one dash.
    for (std::size_t at = what.find("'--"); at != std::string::npos; at = what.find("'--", at + 1))
      what.erase(at + 1, 1);
    throw Error(application_ + ": " + what + seeHelp);
  }

  for (const auto& a : arguments_) {
    if (a.required && vm_.count(positionalPrefix + a.name) == 0)
      throw Error(application_ + ": missing argument <" + a.name + ">" + seeHelp);
  }
  if (common_.times && vm_.count("time") > 0 && vm_.count("latestTime") > 0)
    throw Error(application_ + ": give -time or -latestTime, not both" + seeHelp);
  if (common_.backend && vm_.count("backend") > 0) {
    const auto& b = vm_["backend"].as<std::string>();
    if (b != "cpu" && b != "cuda" && b != "auto")
      throw Error(application_ + ": -backend '" + b + "' is not a back-end: expected cpu, cuda or auto" + seeHelp);
  }
  if (common_.threads && vm_.count("threads") > 0 && vm_["threads"].as<int>() < 1)
    throw Error(application_ + ": -threads " + std::to_string(vm_["threads"].as<int>()) +
                ": the number of threads must be at least 1" + seeHelp);
}

std::optional<int> CommandLine::parseOrExit(int argc, const char* const argv[], std::ostream& out, std::ostream& err)
{
  try {
    parse(argc, argv);
  } catch (const Error& e) {
    err << e.what() << "\n";
    return 1;
  }
  if (help_) {
    out << usage();
    return 0;
  }
  // The OpenMP runtime's thread count is process state by nature; -threads sets it once,
  // here, before any parallel region runs.
  if (const auto n = threads()) omp_set_num_threads(*n);
  return std::nullopt;
}

std::optional<int> CommandLine::parseOrExit(int argc, const char* const argv[])
{
  return parseOrExit(argc, argv, std::cout, std::cerr);
}

std::optional<int> CommandLine::parseOrExit(int argc, char* argv[])
{
  return parseOrExit(argc, const_cast<const char* const*>(argv), std::cout, std::cerr);
}

std::string CommandLine::usage() const
{
  std::ostringstream os;
  os << "Usage: " << application_ << " [OPTIONS]";
  for (const auto& a : arguments_) {
    std::string word = "<" + a.name + ">" + (a.repeated ? " ..." : "");
    os << " " << (a.required ? word : "[" + word + "]");
  }
  os << "\n\n" << synopsis_ << "\n";
  if (!arguments_.empty()) {
    os << "\nArguments:\n";
    for (const auto& a : arguments_) {
      std::string left = "  <" + a.name + ">";
      os << left << std::string(left.size() + 2 > 28 ? 2 : 28 - left.size(), ' ') << a.help << "\n";
    }
  }
  const auto section = [&os](const po::options_description& d, const std::string& caption) {
    if (d.options().empty()) return;
    os << "\n" << caption << ":\n";
    for (const auto& o : d.options()) printOption(os, *o);
  };
  // Boost keeps an options_description's caption private: the sections get fixed titles.
  for (const auto& own : ownOptions_) section(own, application_ + " options");
  section(commonOptions_, "Common options");
  return os.str();
}

std::filesystem::path CommandLine::casePath() const
{
  if (!common_.caseDir || vm_.count("case") == 0) return ".";
  return vm_["case"].as<std::string>();
}

std::optional<std::string> CommandLine::timeRanges() const
{
  if (!common_.times || vm_.count("time") == 0) return std::nullopt;
  return vm_["time"].as<std::string>();
}

bool CommandLine::latestTime() const
{
  return common_.times && vm_.count("latestTime") > 0;
}

std::optional<std::string> CommandLine::backend() const
{
  if (!common_.backend || vm_.count("backend") == 0) return std::nullopt;
  return vm_["backend"].as<std::string>();
}

std::optional<int> CommandLine::threads() const
{
  if (!common_.threads || vm_.count("threads") == 0) return std::nullopt;
  return vm_["threads"].as<int>();
}

bool CommandLine::showBanner() const
{
  return !(common_.noBanner && vm_.count("noBanner") > 0);
}

std::string CommandLine::argument(const std::string& name) const
{
  const auto it = std::find_if(arguments_.begin(), arguments_.end(), [&](const Argument& a) { return a.name == name; });
  if (it == arguments_.end()) throw Error(application_ + ": no positional argument <" + name + "> is declared");
  const std::string key = positionalPrefix + name;
  if (vm_.count(key) == 0) return {};
  if (it->repeated) {
    const auto& v = vm_[key].as<std::vector<std::string>>();
    return v.empty() ? std::string() : v.front();
  }
  return vm_[key].as<std::string>();
}

std::vector<std::string> CommandLine::arguments(const std::string& name) const
{
  const auto it = std::find_if(arguments_.begin(), arguments_.end(), [&](const Argument& a) { return a.name == name; });
  if (it == arguments_.end()) throw Error(application_ + ": no positional argument <" + name + "> is declared");
  const std::string key = positionalPrefix + name;
  if (vm_.count(key) == 0) return {};
  if (it->repeated) return vm_[key].as<std::vector<std::string>>();
  return {vm_[key].as<std::string>()};
}

}  // namespace gcsph::core

namespace gcsph::core {

namespace {
std::string programName(int argc, char* argv[])
{
  if (argc < 1 || argv == nullptr || argv[0] == nullptr) return "gcsph";
  const std::string name = std::filesystem::path(argv[0]).filename().string();
  return name.empty() ? std::string("gcsph") : name;
}

void printFatal(std::ostream& err, const std::string& kind, const std::string& program, const std::string& message)
{
  err << "\n--> gcsph " << kind << " (" << program << "):\n" << message << "\n\nexiting with code 1\n";
  err.flush();
}
}  // namespace

int runMain(int argc, char* argv[], const std::function<int(int, char*[])>& fn, std::ostream& err)
{
  try {
    return fn(argc, argv);
  } catch (const FatalIOError& e) {
    printFatal(err, "FATAL IO ERROR", programName(argc, argv), e.what());
  } catch (const std::bad_alloc&) {
    printFatal(err, "FATAL ERROR", programName(argc, argv),
               "out of memory: the case needs more memory than this machine has (fewer particles, a coarser "
               "delta0, or float precision)");
  } catch (const std::exception& e) {
    // Error and the std::runtime_error of the back-ends carry messages a user can act on.
    printFatal(err, "FATAL ERROR", programName(argc, argv), e.what());
  } catch (...) {
    printFatal(err, "FATAL ERROR", programName(argc, argv), "unknown exception (a bug in gcsph: please report it)");
  }
  return 1;
}

int runMain(int argc, char* argv[], const std::function<int(int, char*[])>& fn)
{
  return runMain(argc, argv, fn, std::cerr);
}

}  // namespace gcsph::core
