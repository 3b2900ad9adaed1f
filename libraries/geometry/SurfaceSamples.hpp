#pragma once
// The particles that sample a solid's surface (NUMERICS.md 2.6, "Surface meshing"), as
// structure of arrays in the layout of BoundaryLayer (BoxLattice.hpp): positions and
// normals as Vec3d because they go straight into the particle store, which kernels read
// as Vec3 (ARCHITECTURE.md, "One source for the CPU and the GPU").
#include "parallel/Vec3.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace gcsph::geometry {

struct SurfaceSamples {
  std::vector<Vec3d> position;
  std::vector<Vec3d> normal;  // unit, out of the solid into the fluid (the n of (31))
  std::vector<double> area;   // dS_i of (31)-(32): the patch of surface the particle stands for

  std::size_t size() const { return position.size(); }
  void add(const Eigen::Vector3d& x, const Eigen::Vector3d& n, double dS)
  {
    position.push_back(Vec3d{x.x(), x.y(), x.z()});
    normal.push_back(Vec3d{n.x(), n.y(), n.z()});
    area.push_back(dS);
  }
  double totalArea() const
  {
    double s = 0.0;
    for (double a : area) s += a;
    return s;
  }
};

}  // namespace gcsph::geometry
