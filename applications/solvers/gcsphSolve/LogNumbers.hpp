#pragma once
// How gcsphSolve's log prints numbers and vectors (the coupled run, gcsphSolve.cpp, and the
// pure DEM run, DemRun.cpp): %g with `digits` significant digits.
#include <Eigen/Core>

#include <cstdio>
#include <string>

namespace gcsph::solve {

inline std::string num(double v, int digits = 6)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

inline std::string vec(const Eigen::Vector3d& v, int digits = 6)
{
  // Appended piece by piece (GCC 12 warns falsely, -Wrestrict, on "literal" + string&&).
  std::string s(1, '(');
  s += num(v.x(), digits);
  s += ' ';
  s += num(v.y(), digits);
  s += ' ';
  s += num(v.z(), digits);
  s += ')';
  return s;
}

} // namespace gcsph::solve
