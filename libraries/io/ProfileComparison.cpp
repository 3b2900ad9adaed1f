#include "io/ProfileComparison.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace gcsph::io {

namespace {
std::string num(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

ProfileComparison compareProfile(const std::vector<double>& sampleAbscissa, const std::vector<double>& sampleValues,
                                 const std::vector<std::array<double, 2>>& reference, double scale, bool excludeEnds)
{
  const std::size_t n = sampleAbscissa.size();
  if (n != sampleValues.size())
    throw core::Error("sample has " + std::to_string(n) + " abscissae but " + std::to_string(sampleValues.size()) +
                      " values");
  if (n < 2) throw core::Error("a sampled line needs at least 2 points to be interpolated, found " + std::to_string(n));
  if (!(scale > 0)) throw core::Error("the reference scale must be > 0, found " + num(scale));
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return sampleAbscissa[a] < sampleAbscissa[b]; });
  std::vector<double> x(n), f(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = sampleAbscissa[order[k]];
    f[k] = sampleValues[order[k]];
    if (!std::isfinite(x[k])) throw core::Error("sample abscissa " + num(x[k]) + " is not finite");
    if (k > 0 && !(x[k] > x[k - 1]))
      throw core::Error("two sample points at abscissa " + num(x[k]) +
                        ": the chosen abscissa does not vary along the line (choose the coordinate the line runs along)");
  }
  const double lo = x.front(), hi = x.back();
  const double eps = 1e-9 * (hi - lo);

  ProfileComparison c;
  double sum = 0;
  for (const auto& [xr, fr] : reference) {
    if (excludeEnds && (std::abs(xr - lo) <= eps || std::abs(xr - hi) <= eps)) {
      ++c.excluded;
      continue;
    }
    if (xr < lo - eps || xr > hi + eps)
      throw core::Error("reference point at " + num(xr) + " lies outside the sampled range [" + num(lo) + ", " +
                        num(hi) + "] (no extrapolation)");
    // The interval [x[k], x[k+1]] holding xr.
    std::size_t k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), xr) - x.begin());
    k = std::clamp<std::size_t>(k, 1, n - 1) - 1;
    const double t = std::clamp((xr - x[k]) / (x[k + 1] - x[k]), 0.0, 1.0);
    const double v = t == 0 ? f[k] : (t == 1 ? f[k + 1] : f[k] + t * (f[k + 1] - f[k]));
    if (!std::isfinite(v))
      throw core::Error("the sample has no value (NaN) near abscissa " + num(xr) + ", needed by a reference point");
    const double d = std::abs(v - fr) / scale;
    c.abscissa.push_back(xr);
    c.reference.push_back(fr);
    c.sampled.push_back(v);
    c.deviation.push_back(d);
    if (c.deviation.size() == 1 || d > c.maxDeviation) {
      c.maxDeviation = d;
      c.worstAbscissa = xr;
    }
    sum += d;
  }
  if (c.deviation.empty())
    throw core::Error("no reference point left to compare (" + std::to_string(c.excluded) + " excluded by excludeEnds)");
  c.meanDeviation = sum / static_cast<double>(c.deviation.size());
  return c;
}

}  // namespace gcsph::io
