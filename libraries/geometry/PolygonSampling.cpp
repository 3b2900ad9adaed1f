#include "geometry/PolygonSampling.hpp"

#include <algorithm>
#include <cmath>

namespace gcsph::geometry {

namespace {

int cellsAlong(double length, double delta0)
{
  return std::max(1, static_cast<int>(std::lround(length / delta0)));
}

void addCell(const Polygon& cell, const Eigen::Vector3d& normal, SurfaceSamples& out)
{
  const AreaCentroid ac = areaCentroid(cell, normal);
  if (ac.area > 0.0) out.add(ac.centroid, normal, ac.area);
}

}  // namespace

void sampleQuadrilateral(const Polygon& quad, const Eigen::Vector3d& normal, double delta0, SurfaceSamples& out)
{
  // Rows run along the pair of opposite sides that differ more in length (for a
  // trapezoid: along its parallel sides), so that counting the cells row by row keeps the
  // spacing where the face narrows.
  const double d01 = (quad[1] - quad[0]).norm(), d32 = (quad[2] - quad[3]).norm();
  const double d03 = (quad[3] - quad[0]).norm(), d12 = (quad[2] - quad[1]).norm();
  const bool turn = std::abs(d03 - d12) > std::abs(d01 - d32);
  const Polygon q = turn ? Polygon{quad[1], quad[2], quad[3], quad[0]} : quad;
  auto map = [&](double u, double v) {
    return Eigen::Vector3d((1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + u * v * q[2] + (1 - u) * v * q[3]);
  };
  const int rows = cellsAlong(std::max((q[3] - q[0]).norm(), (q[2] - q[1]).norm()), delta0);
  for (int j = 0; j < rows; ++j) {
    const double v0 = static_cast<double>(j) / rows;
    const double v1 = static_cast<double>(j + 1) / rows;
    const double vm = 0.5 * (v0 + v1);
    const int cells = cellsAlong((map(1.0, vm) - map(0.0, vm)).norm(), delta0);
    for (int i = 0; i < cells; ++i) {
      const double u0 = static_cast<double>(i) / cells;
      const double u1 = static_cast<double>(i + 1) / cells;
      addCell({map(u0, v0), map(u1, v0), map(u1, v1), map(u0, v1)}, normal, out);
    }
  }
}

void sampleByBands(const Polygon& p, const Eigen::Vector3d& normal, double delta0, SurfaceSamples& out)
{
  const std::size_t nv = p.size();
  const AreaCentroid ac = areaCentroid(p, normal);
  const Eigen::Vector3d c = ac.centroid;
  // Arc length along the boundary: vertex k at s[k], s[nv] = perimeter.
  std::vector<double> s(nv + 1, 0.0);
  for (std::size_t k = 0; k < nv; ++k) s[k + 1] = s[k] + (p[(k + 1) % nv] - p[k]).norm();
  const double perimeter = s[nv];
  auto boundaryPoint = [&](double arc) {
    arc = std::fmod(arc, perimeter);
    std::size_t k = std::upper_bound(s.begin(), s.end(), arc) - s.begin() - 1;
    k = std::min(k, nv - 1);
    const double len = s[k + 1] - s[k];
    const double t = len > 0.0 ? (arc - s[k]) / len : 0.0;
    return Eigen::Vector3d(p[k] + t * (p[(k + 1) % nv] - p[k]));
  };
  // The boundary from arc a to arc b (a < b <= a + perimeter): end points and the corners
  // between them.
  auto boundaryArc = [&](double a, double b) {
    Polygon arc{boundaryPoint(a)};
    for (std::size_t i = 0; i < 2 * nv; ++i) {
      const double si = s[i % nv] + (i >= nv ? perimeter : 0.0);
      if (si > a && si < b) arc.push_back(p[i % nv]);
    }
    arc.push_back(boundaryPoint(b));
    return arc;
  };
  const int bands = cellsAlong(2.0 * ac.area / perimeter, delta0);
  for (int k = 0; k < bands; ++k) {
    const double t0 = static_cast<double>(k) / bands;
    const double t1 = static_cast<double>(k + 1) / bands;
    const int cells = cellsAlong(perimeter * 0.5 * (t0 + t1), delta0);
    const double step = perimeter / cells;
    const double start = (k % 2 == 1) ? 0.5 * step : 0.0;
    for (int j = 0; j < cells; ++j) {
      const double a = start + j * step;
      const Polygon arc = boundaryArc(a, a + step);
      Polygon cell;
      for (const auto& x : arc) cell.push_back(c + t1 * (x - c));
      if (k == 0) {
        cell.push_back(c);
      } else {
        for (auto it = arc.rbegin(); it != arc.rend(); ++it) cell.push_back(c + t0 * (*it - c));
      }
      addCell(cell, normal, out);
    }
  }
}

void samplePolygon(const Polygon& polygon, const Eigen::Vector3d& normal, double delta0, SurfaceSamples& out)
{
  if (polygon.size() == 4)
    sampleQuadrilateral(polygon, normal, delta0, out);
  else
    sampleByBands(polygon, normal, delta0, out);
}

}  // namespace gcsph::geometry
