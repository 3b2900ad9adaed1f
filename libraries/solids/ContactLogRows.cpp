#include "solids/ContactLogRows.hpp"

namespace gcsph::solids {

std::vector<io::ContactLogRow> contactLogRows(const DemScene& scene, const DemState& state, double time)
{
  std::vector<io::ContactLogRow> rows;
  for (const ContactRecord& r : state.contacts) {
    if (!(r.geometry.depth > 0.0))
      continue;
    io::ContactLogRow row;
    row.time = time;
    row.first = r.withWall() ? io::contactLogWallName(scene.walls[r.wall()].name) : scene.bodies[r.first].name;
    row.second = scene.bodies[r.second].name;
    row.featureA = r.geometry.featureA;
    row.featureB = r.geometry.featureB;
    row.overlap = r.geometry.depth;
    row.normalForce = r.normalForce;
    row.tangentialForce = r.tangentialForce.norm();
    for (int k = 0; k < 3; ++k) {
      row.point[k] = r.geometry.point[k];
      row.normal[k] = r.geometry.normal[k];
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

} // namespace gcsph::solids
