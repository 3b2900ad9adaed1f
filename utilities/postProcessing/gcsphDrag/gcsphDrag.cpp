// gcsphDrag: the terminal velocity and drag coefficient of settling bodies (DESIGN.md,
// Executables; the paper, 4.1-4.2, Tables 2 and 5), from the series the solver writes,
// postProcessing/solids/<startTime>/<body>.dat (io/SolidsSeries.hpp).
//
// Bodies: -body NAME, or every body of the latest start-time folder. Series: every
// start-time folder's file of the body merged in time order (a restart at T supersedes what
// earlier runs wrote after T: io/SolidsSeriesReader.hpp), or with -startTime T that
// folder's file alone.
// Window: found automatically (io/TerminalWindow.hpp says exactly how: the deceleration cut
// after the largest speed, the longest stretch before it within -tolerance of its mean,
// and the test that it is a plateau, not a ramp), or given with -window T0 T1.
// Results (io/DragCoefficient.hpp): U_t, Re = U_t l_c / nu, C_D by (36) from the measured
// hydrodynamic force, C_D from the force balance (37) and the residual of (37), and
// Morrison's sphere correlation (38) at Re for reference. One table on stdout, one file per
// body postProcessing/drag/<startTime>/<body>.dat (<startTime>: the series' first folder).
// A body without a plateau, a missing or malformed series: one message each, exit 1 (the
// other bodies are still written).
#include "core/Banner.hpp"
#include "core/CaseDirectory.hpp"
#include "core/CommandLine.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/DragCoefficient.hpp"
#include "io/SolidsSeriesReader.hpp"
#include "io/Table.hpp"
#include "io/TerminalWindow.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

using namespace gcsph;

namespace {

std::string num(double v, int digits = 5)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

struct Options {
  std::optional<std::string> startTime;
  std::optional<std::array<double, 2>> window;
  io::TerminalWindowSettings settings;
  std::optional<double> characteristicLength;
  std::optional<double> projectedArea;
};

struct BodyResult {
  std::string body;
  io::TerminalWindow window;
  io::DragResult drag;
};

std::string joined(const std::vector<std::string>& words, const char* sep)
{
  std::string s;
  for (const auto& w : words)
    s += (s.empty() ? "" : sep) + w;
  return s;
}

BodyResult analyse(const std::filesystem::path& root, const std::string& body, const Options& o, core::Log& log)
{
  const io::SolidsSeries series =
      o.startTime ? io::readSolidsSeries(io::solidsSeriesRoot(root) / *o.startTime / (body + ".dat"))
                  : io::readMergedSolidsSeries(root, body);
  const std::string files = joined(series.files, ", ");
  for (const auto& note : series.notes)
    log.warning(note);
  if (series.header.body != body)
    throw core::Error(files + " is the series of body '" + series.header.body + "', not of '" + body + "'");
  try {
    const io::SolidsSeriesHeader& h = series.header;
    std::vector<double> time;
    for (const auto& r : series.rows)
      time.push_back(r.time);
    const auto speed = io::settlingSpeeds(series, io::settlingDirection(h));
    BodyResult r{body, {}, {}};
    if (o.window) {
      r.window = io::terminalWindowBetween(time, speed, (*o.window)[0], (*o.window)[1]);
      if (r.window.spread > o.settings.tolerance)
        log.warning("body " + body + ": in the given window the settling speed strays " +
                    num(100 * r.window.spread, 3) + " % from its mean, more than the tolerance " +
                    num(100 * o.settings.tolerance, 3) + " %");
    } else {
      r.window = io::findTerminalWindow(time, speed, o.settings);
    }
    const double lc = o.characteristicLength.value_or(h.characteristicLength);
    const double ap = o.projectedArea.value_or(h.projectedArea);
    r.drag = io::dragOverWindow(series, r.window, lc, ap);
    if (r.drag.contactForce > 1e-3 * std::abs(r.drag.dragForce))
      log.warning("body " + body + ": a contact force acts in the window (mean |F_c| " + num(r.drag.contactForce) +
                  " N against F_D " + num(r.drag.dragForce) + " N): (37) does not hold there");

    const std::string start = std::filesystem::path(series.files.front()).parent_path().filename().string();
    io::Table out;
    out.comments = {
        "gcsphDrag body " + body + " from " + files,
        std::string("window ") +
            (o.window ? "given (-window)"
                      : "found automatically, tolerance " + io::formatNumber(o.settings.tolerance)) +
            ", row indices (from 0) " + std::to_string(r.window.first) + " to " + std::to_string(r.window.last) +
            (r.window.decelerationTime ? ", deceleration from t = " + io::formatNumber(*r.window.decelerationTime)
                                       : ", no deceleration"),
        "spread " + io::formatNumber(r.window.spread) + " drift " + io::formatNumber(r.window.drift) +
            " (relative to U_t)",
        "motion direction " + io::formatNumber(r.drag.motionDirection[0]) + " " +
            io::formatNumber(r.drag.motionDirection[1]) + " " + io::formatNumber(r.drag.motionDirection[2]) + ", " +
            io::formatNumber(r.drag.driftAngle) + " degrees from the settling direction",
        "C_D36 = F_D / (1/2 rho_f A_p U_t^2) (36); C_D37 = 2 |rho_s - rho_f| V_s |g| / (rho_f A_p U_t^2) (37); "
        "residual37 = C_D36 / C_D37 - 1; C_DMorrison: (38) at Re",
        "rho_s " + io::formatNumber(h.density) + " rho_f " + io::formatNumber(h.fluidDensity) + " V_s " +
            io::formatNumber(h.volume) + " nu " + io::formatNumber(h.nu) + " |g| " +
            io::formatNumber(
                std::sqrt(h.gravity[0] * h.gravity[0] + h.gravity[1] * h.gravity[1] + h.gravity[2] * h.gravity[2]))};
    out.columns = {"t0",         "t1",    "rows",  "U_t",        "Re",          "F_D", "F_Dpressure",
                   "F_Dviscous", "C_D36", "C_D37", "residual37", "C_DMorrison", "l_c", "A_p"};
    out.rows.push_back({r.window.start, r.window.end, static_cast<double>(r.window.last - r.window.first + 1),
                        r.drag.terminalVelocity, r.drag.reynolds, r.drag.dragForce, r.drag.pressureDrag,
                        r.drag.viscousDrag, r.drag.dragCoefficient, r.drag.balanceDragCoefficient,
                        r.drag.balanceResidual, r.drag.morrisonDragCoefficient, lc, ap});
    const auto file = root / "postProcessing" / "drag" / start / (body + ".dat");
    io::writeTable(file, out);
    log.info("body " + body + ": window " + num(r.window.start) + " to " + num(r.window.end) + " s (" +
             std::to_string(r.window.last - r.window.first + 1) + " rows), U_t " + num(r.drag.terminalVelocity) +
             " m/s, Re " + num(r.drag.reynolds) + ", C_D (36) " + num(r.drag.dragCoefficient) + ", (37) " +
             num(r.drag.balanceDragCoefficient) + "; wrote " + file.string());
    return r;
  } catch (const core::FatalIOError&) {
    throw;
  } catch (const core::Error& e) {
    throw core::Error("body '" + body + "' (" + files + "): " + e.what());
  }
}

int run(int argc, char* argv[])
{
  core::CommandLine cl("gcsphDrag",
                       "Terminal velocity, Reynolds number and drag coefficient (36), (37) of settling bodies from "
                       "postProcessing/solids/<time>/<body>.dat; a table on stdout and postProcessing/drag/<time>/.");
  core::po::options_description own("gcsphDrag options");
  own.add_options()("body", core::po::value<std::string>(),
                    "the body (default: every body of the latest postProcessing/solids/<time>/ folder)")(
      "startTime", core::po::value<std::string>(),
      "read only postProcessing/solids/<startTime>/ (default: every start-time folder, merged in time order)")(
      "window", core::po::value<std::vector<double>>()->multitoken(),
      "T0 T1: the terminal window, instead of finding it")(
      "tolerance", core::po::value<double>()->default_value(0.01),
      "relative tolerance of the settling speed about its mean on the plateau")(
      "minimumRows", core::po::value<int>()->default_value(5), "fewest rows a plateau may have")(
      "characteristicLength", core::po::value<double>(), "l_c of Re (default: the series header's)")(
      "projectedArea", core::po::value<double>(), "A_p of (36), (37) (default: the series header's)");
  cl.addOptions(own);
  if (auto rc = cl.parseOrExit(argc, argv))
    return *rc;

  Options o;
  o.settings.tolerance = cl.get<double>("tolerance");
  if (!(o.settings.tolerance > 0 && o.settings.tolerance < 1))
    throw core::Error("-tolerance must be in (0, 1), found " + io::formatNumber(o.settings.tolerance) +
                      " (see gcsphDrag -help)");
  if (cl.get<int>("minimumRows") < 2)
    throw core::Error("-minimumRows must be at least 2 (see gcsphDrag -help)");
  o.settings.minimumRows = static_cast<std::size_t>(cl.get<int>("minimumRows"));
  if (cl.given("window")) {
    const auto w = cl.get<std::vector<double>>("window");
    if (w.size() != 2)
      throw core::Error("-window takes two times T0 T1, found " + std::to_string(w.size()) + " (see gcsphDrag -help)");
    o.window = std::array<double, 2>{w[0], w[1]};
  }
  for (const char* key : {"characteristicLength", "projectedArea"})
    if (cl.given(key) && !(cl.get<double>(key) > 0))
      throw core::Error(std::string("-") + key + " must be positive (see gcsphDrag -help)");
  if (cl.given("characteristicLength"))
    o.characteristicLength = cl.get<double>("characteristicLength");
  if (cl.given("projectedArea"))
    o.projectedArea = cl.get<double>("projectedArea");

  const core::CaseDirectory caseDir(cl.casePath());
  const auto root = caseDir.root();
  if (cl.showBanner())
    std::cout << core::Banner::collect("gcsphDrag", root).str();
  core::Log log(std::cout);

  const auto starts = io::solidsSeriesStartTimes(root);
  if (starts.empty())
    throw core::Error(io::solidsSeriesRoot(root).string() +
                      " has no start-time folders: no body series to read (gcsphSolve writes them for the bodies of "
                      "constant/solidsDict)");
  if (cl.given("startTime")) {
    o.startTime = cl.get<std::string>("startTime");
    if (std::find(starts.begin(), starts.end(), *o.startTime) == starts.end())
      throw core::Error("-startTime " + *o.startTime + ": no folder " +
                        (io::solidsSeriesRoot(root) / *o.startTime).string() + "; the start times are " +
                        joined(starts, ", "));
  }
  std::vector<std::string> bodies;
  if (cl.given("body")) {
    bodies = {cl.get<std::string>("body")};
  } else {
    const std::string folder = o.startTime.value_or(starts.back());
    bodies = io::solidsSeriesBodies(root, folder);
    if (bodies.empty())
      throw core::Error((io::solidsSeriesRoot(root) / folder).string() + " holds no <body>.dat series");
  }
  log.info("Bodies: " + joined(bodies, " ") + "; series " +
           (o.startTime ? "of start time " + *o.startTime : "of start times " + joined(starts, ", ") + " merged") +
           "; window " +
           (o.window ? "given, " + num((*o.window)[0]) + " to " + num((*o.window)[1]) + " s"
                     : "found, tolerance " + num(o.settings.tolerance) + ", at least " +
                           std::to_string(o.settings.minimumRows) + " rows"));

  std::vector<BodyResult> results;
  std::vector<std::string> failures;
  for (const auto& body : bodies) {
    try {
      results.push_back(analyse(root, body, o, log));
    } catch (const core::Error& e) {
      failures.emplace_back(e.what());
    }
  }
  if (!results.empty()) {
    std::ostringstream table;
    char line[512];
    std::snprintf(line, sizeof line, "%-16s %12s %12s %12s %12s %12s %12s %12s %12s %12s\n", "body", "t0", "t1", "U_t",
                  "Re", "F_D", "C_D(36)", "C_D(37)", "residual(37)", "Morrison(38)");
    table << line;
    for (const auto& r : results) {
      std::snprintf(line, sizeof line, "%-16s %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g %12.4g %12.6g\n",
                    r.body.c_str(), r.window.start, r.window.end, r.drag.terminalVelocity, r.drag.reynolds,
                    r.drag.dragForce, r.drag.dragCoefficient, r.drag.balanceDragCoefficient, r.drag.balanceResidual,
                    r.drag.morrisonDragCoefficient);
      table << line;
    }
    log.raw("\n" + table.str() + "\n");
  }
  if (!failures.empty())
    throw core::Error(std::to_string(failures.size()) + " of " + std::to_string(bodies.size()) + " bodies failed:\n  " +
                      joined(failures, "\n  "));
  log.info("End");
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  return core::runMain(argc, argv, run);
}
