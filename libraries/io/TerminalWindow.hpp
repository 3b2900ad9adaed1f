#pragma once
// The terminal-velocity window of a settling body (gcsphDrag; the paper, 4.1: "averaged over
// the period where the velocity is seen to remain constant"), found from its settling
// speed s(t) (the velocity along the direction the net weight pulls it), in three steps:
//
//  1. Deceleration cut. M = the largest speed of the series, first reached at row k. The
//     series ends for the window at the first row after k whose speed is more than
//     `tolerance` below M (the body nears the bottom, touches it, or a run of noise is larger
//     than the tolerance); without such a row it ends at the last row. Noise before the
//     maximum (acoustic transients of the start) cuts nothing.
//  2. Plateau. From the last row b before the cut, the window grows backwards row by row
//     while every speed in it stays within `tolerance` of the window's mean:
//     |s_i - mean| <= tolerance * mean. The mean is the time mean (trapezoidal rule: rows
//     need not be evenly spaced). A settling speed approaches U_t from below, so this is the
//     longest such stretch that ends where the deceleration starts.
//  3. Plateau or ramp. A body that is still accelerating at b also gives a stretch within
//     the tolerance of its mean: a ramp from about (1 - tolerance) to (1 + tolerance) times
//     its mean. The stretch is a plateau when the least-squares line through it changes by
//     at most `tolerance` * mean across it (a ramp changes by about twice that), and it has
//     at least `minimumRows` rows. Otherwise there is no plateau: an Error says which test
//     failed, with the numbers.
#include <cstddef>
#include <optional>
#include <vector>

namespace gcsph::io {

struct TerminalWindowSettings {
  double tolerance = 0.01; // relative, of the mean speed
  std::size_t minimumRows = 5;
};

struct TerminalWindow {
  std::size_t first = 0; // rows first..last, inclusive
  std::size_t last = 0;
  double start = 0; // their times
  double end = 0;
  double meanSpeed = 0;                   // time mean of s over the window (U_t)
  double spread = 0;                      // max |s_i - mean| / mean
  double drift = 0;                       // |least-squares slope| * (end - start) / mean
  std::optional<double> decelerationTime; // time of the first row cut by step 1
};

// The window by steps 1-3. `time` strictly increasing, `speed` of the same length (at least
// 2 rows). Throws a core::Error when the body never moves along the direction (largest
// speed <= 0) or no plateau exists.
TerminalWindow findTerminalWindow(const std::vector<double>& time, const std::vector<double>& speed,
                                  const TerminalWindowSettings& settings);

// The rows with t0 <= t <= t1 (widened by 1e-9 * max(1, |t|)) as the window, no tests
// (the user chose it); spread and drift are filled in to be reported. Throws a core::Error
// when fewer than 2 rows fall in it or t0 >= t1.
TerminalWindow terminalWindowBetween(const std::vector<double>& time, const std::vector<double>& speed, double t0,
                                     double t1);

// The time mean of values over rows first..last (last > first), trapezoidal rule.
double timeMean(const std::vector<double>& time, const std::vector<double>& values, std::size_t first,
                std::size_t last);

} // namespace gcsph::io
