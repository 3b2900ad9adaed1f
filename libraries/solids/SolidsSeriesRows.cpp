#include "solids/SolidsSeriesRows.hpp"

namespace gcsph::solids {

namespace {

core::Vector row3(const Eigen::Vector3d& v)
{
  return {v.x(), v.y(), v.z()};
}

} // namespace

io::SolidsSeriesRow seriesRow(double time, const BodyRecord& r)
{
  const RigidBodyState& s = r.body.state;
  io::SolidsSeriesRow row;
  row.time = time;
  row.position = row3(s.position);
  row.orientation = {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()};
  row.velocity = row3(s.velocity);
  row.angularVelocity = row3(s.angularVelocity);
  row.pressureForce = row3(r.loads.pressureForce);
  row.viscousForce = row3(r.loads.viscousForce);
  row.contactForce = row3(r.loads.contactForce);
  row.pressureMoment = row3(r.loads.pressureMoment);
  row.viscousMoment = row3(r.loads.viscousMoment);
  row.contactMoment = row3(r.loads.contactMoment);
  return row;
}

io::SolidsSeriesHeader seriesHeader(const BodyRecord& r, double fluidDensity, double nu, const Eigen::Vector3d& g)
{
  io::SolidsSeriesHeader h;
  h.body = r.body.name;
  h.density = r.body.density;
  h.volume = r.body.volume;
  h.mass = r.body.mass;
  h.projectedArea = r.projectedArea;
  h.characteristicLength = r.characteristicLength;
  h.fluidDensity = fluidDensity;
  h.nu = nu;
  h.gravity = row3(g);
  return h;
}

} // namespace gcsph::solids
