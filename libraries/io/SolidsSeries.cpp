#include "io/SolidsSeries.hpp"

namespace gcsph::io {

namespace {

// The 3-vectors of a row after time, position and orientation, in column order.
template <class Row> auto vectorsOf(Row& r)
{
  return std::array{&r.velocity,     &r.angularVelocity, &r.pressureForce, &r.viscousForce,
                    &r.contactForce, &r.pressureMoment,  &r.viscousMoment, &r.contactMoment};
}

} // namespace

std::array<double, 32> rowValues(const SolidsSeriesRow& row)
{
  std::array<double, 32> v{};
  std::size_t k = 0;
  v[k++] = row.time;
  for (double x : row.position)
    v[k++] = x;
  for (double x : row.orientation)
    v[k++] = x;
  for (const core::Vector* vec : vectorsOf(row))
    for (double x : *vec)
      v[k++] = x;
  return v;
}

SolidsSeriesRow rowFromValues(const std::array<double, 32>& v)
{
  SolidsSeriesRow row;
  std::size_t k = 0;
  row.time = v[k++];
  for (double& x : row.position)
    x = v[k++];
  for (double& x : row.orientation)
    x = v[k++];
  for (core::Vector* vec : vectorsOf(row))
    for (double& x : *vec)
      x = v[k++];
  return row;
}

} // namespace gcsph::io
