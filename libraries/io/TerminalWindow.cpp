#include "io/TerminalWindow.hpp"

#include "core/Error.hpp"
#include "io/Table.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace gcsph::io {

namespace {

void checkSeries(const std::vector<double>& time, const std::vector<double>& speed)
{
  if (time.size() != speed.size())
    throw core::Error("terminal window: " + std::to_string(time.size()) + " times for " + std::to_string(speed.size()) +
                      " speeds");
  if (time.size() < 2)
    throw core::Error("terminal window: the series has " + std::to_string(time.size()) +
                      " row(s); at least 2 are needed");
  for (std::size_t i = 1; i < time.size(); ++i)
    if (!(time[i] > time[i - 1]))
      throw core::Error("terminal window: times must increase (row " + std::to_string(i) + ")");
}

// Spread and drift of rows first..last about `mean`.
void describe(TerminalWindow& w, const std::vector<double>& time, const std::vector<double>& speed)
{
  const std::size_t n = w.last - w.first + 1;
  double tBar = 0, sBar = 0;
  for (std::size_t i = w.first; i <= w.last; ++i) {
    tBar += time[i];
    sBar += speed[i];
  }
  tBar /= static_cast<double>(n);
  sBar /= static_cast<double>(n);
  double stt = 0, sts = 0, dev = 0;
  for (std::size_t i = w.first; i <= w.last; ++i) {
    stt += (time[i] - tBar) * (time[i] - tBar);
    sts += (time[i] - tBar) * (speed[i] - sBar);
    dev = std::max(dev, std::abs(speed[i] - w.meanSpeed));
  }
  const double slope = stt > 0 ? sts / stt : 0;
  const double scale = std::abs(w.meanSpeed) > 0 ? std::abs(w.meanSpeed) : 1;
  w.spread = dev / scale;
  w.drift = std::abs(slope) * (w.end - w.start) / scale;
}

std::string pct(double v)
{
  return formatNumber(std::round(v * 1e5) / 1e3) + " %";
}

} // namespace

double timeMean(const std::vector<double>& time, const std::vector<double>& values, std::size_t first, std::size_t last)
{
  if (!(last > first) || last >= time.size() || values.size() != time.size())
    throw core::Error("timeMean: needs rows first < last within the series");
  double integral = 0;
  for (std::size_t i = first; i < last; ++i)
    integral += 0.5 * (values[i] + values[i + 1]) * (time[i + 1] - time[i]);
  return integral / (time[last] - time[first]);
}

TerminalWindow findTerminalWindow(const std::vector<double>& time, const std::vector<double>& speed,
                                  const TerminalWindowSettings& settings)
{
  checkSeries(time, speed);
  const double tol = settings.tolerance;
  if (!(tol > 0 && tol < 1))
    throw core::Error("terminal window: the tolerance must be in (0, 1), found " + formatNumber(tol));
  const std::size_t n = time.size();
  // 1. The deceleration cut after the largest speed.
  const std::size_t k = static_cast<std::size_t>(std::max_element(speed.begin(), speed.end()) - speed.begin());
  const double top = speed[k];
  if (!(top > 0))
    throw core::Error("the body never moves along the settling direction (largest settling speed " + formatNumber(top) +
                      " m/s): no terminal velocity");
  std::size_t cut = n;
  for (std::size_t i = k + 1; i < n; ++i)
    if (speed[i] < (1 - tol) * top) {
      cut = i;
      break;
    }
  TerminalWindow w;
  if (cut < n)
    w.decelerationTime = time[cut];
  // 2. Grow backwards from the last row before the cut while every speed stays within the
  //    tolerance of the running time mean.
  const std::size_t b = cut - 1;
  std::size_t a = b;
  double integral = 0, lo = speed[b], hi = speed[b];
  for (std::size_t i = b; i-- > 0;) {
    const double nextIntegral = integral + 0.5 * (speed[i] + speed[i + 1]) * (time[i + 1] - time[i]);
    const double mean = nextIntegral / (time[b] - time[i]);
    const double nlo = std::min(lo, speed[i]), nhi = std::max(hi, speed[i]);
    if (!(mean > 0) || nhi > (1 + tol) * mean || nlo < (1 - tol) * mean)
      break;
    integral = nextIntegral;
    lo = nlo;
    hi = nhi;
    a = i;
  }
  w.first = a;
  w.last = b;
  w.start = time[a];
  w.end = time[b];
  const std::string where =
      "the longest stretch within " + pct(tol) + " of its mean that ends " +
      (w.decelerationTime ? "where the deceleration starts (t = " + formatNumber(*w.decelerationTime) + " s)"
                          : "at the end of the series");
  if (b - a + 1 < settings.minimumRows || b == a)
    throw core::Error("no plateau of the settling speed: " + where + " has " + std::to_string(b - a + 1) +
                      " row(s) (t = " + formatNumber(w.start) + " to " + formatNumber(w.end) + " s), fewer than " +
                      std::to_string(settings.minimumRows) +
                      "; the body is still accelerating (run longer), or the speed is noisier than the "
                      "tolerance (raise -tolerance), or give the window with -window T0 T1");
  w.meanSpeed = integral / (w.end - w.start);
  describe(w, time, speed);
  // 3. A plateau, not a ramp.
  if (w.drift > tol)
    throw core::Error("no plateau of the settling speed: over " + where + ", t = " + formatNumber(w.start) + " to " +
                      formatNumber(w.end) + " s, the speed's least-squares line changes by " + pct(w.drift) +
                      " of the mean " + formatNumber(w.meanSpeed) + " m/s, more than the tolerance " + pct(tol) +
                      ": the body is still " + (speed[b] > speed[a] ? "accelerating" : "slowing down") +
                      " (run longer, raise -tolerance, or give the window with -window T0 T1)");
  return w;
}

TerminalWindow terminalWindowBetween(const std::vector<double>& time, const std::vector<double>& speed, double t0,
                                     double t1)
{
  checkSeries(time, speed);
  if (!(t0 < t1))
    throw core::Error("-window T0 T1 needs T0 < T1, found " + formatNumber(t0) + " " + formatNumber(t1));
  TerminalWindow w;
  bool any = false;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double eps = 1e-9 * std::max(1.0, std::abs(time[i]));
    if (time[i] < t0 - eps || time[i] > t1 + eps)
      continue;
    if (!any)
      w.first = i;
    w.last = i;
    any = true;
  }
  if (!any || w.last == w.first)
    throw core::Error("the window " + formatNumber(t0) + " to " + formatNumber(t1) + " s holds " +
                      std::to_string(any ? 1 : 0) + " row(s) of the series (" + formatNumber(time.front()) + " to " +
                      formatNumber(time.back()) + " s); at least 2 are needed");
  w.start = time[w.first];
  w.end = time[w.last];
  w.meanSpeed = timeMean(time, speed, w.first, w.last);
  describe(w, time, speed);
  return w;
}

} // namespace gcsph::io
