#pragma once
// A sampled profile against reference points (gcsphCompareLines): the sample, a function
// tabulated at its points along a line, is interpolated linearly at each reference
// abscissa, and the deviation |value - reference| / scale is reported per point with its
// maximum and mean.
#include <array>
#include <cstddef>
#include <vector>

namespace gcsph::io {

struct ProfileComparison {
  // One entry per reference point used (file order; excluded ones left out).
  std::vector<double> abscissa;
  std::vector<double> reference;
  std::vector<double> sampled;
  std::vector<double> deviation;
  std::size_t excluded = 0;  // reference points left out by excludeEnds
  double maxDeviation = 0;
  double meanDeviation = 0;
  double worstAbscissa = 0;  // where the maximum is
};

// `sampleAbscissa` and `sampleValues` are the sample (any order, at least 2 points);
// reference points are (abscissa, value). With `excludeEnds`, reference points at the
// smallest or largest sample abscissa (within 1e-9 of the sampled range) are left out:
// they are the wall values a one-layer boundary fixes exactly. Throws a core::Error for
// a sample with fewer than 2 points, two points at one abscissa (the abscissa does not
// vary along the line: pick another), a NaN sample value used by the interpolation, a
// reference point outside the sampled range (no extrapolation), scale <= 0, or no
// reference point left to compare.
ProfileComparison compareProfile(const std::vector<double>& sampleAbscissa, const std::vector<double>& sampleValues,
                                 const std::vector<std::array<double, 2>>& reference, double scale, bool excludeEnds);

}  // namespace gcsph::io
