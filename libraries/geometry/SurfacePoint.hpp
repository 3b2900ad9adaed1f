#pragma once
// The answer of a closest-surface-point query (Shape::closestSurfacePoint).
#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <limits>

namespace gcsph::geometry {

struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // the nearest point of the surface
  // Unit outward normal: the gradient of the signed distance at the query point, i.e.
  // +-(x - point)/|x - point| (out of the solid), and the face normal where x lies on the
  // surface. At an edge or corner it is the direction from the surface to x.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double signedDistance = 0.0;  // |x - point|, negative inside the solid
};

// The closest point of a surface made of n flat pieces (faces, patches, triangles):
// closest(k) is piece k's point nearest to x, pieceNormal(k) its outward unit normal;
// `inside` gives the sign. Where x lies on the surface (|x - point| <= tolerance) the
// normal is the nearest piece's, elsewhere the direction from the surface to x.
template <class Closest, class PieceNormal>
SurfacePoint nearestOnPieces(const Eigen::Vector3d& x, std::size_t n, Closest closest, PieceNormal pieceNormal,
                             bool inside, double tolerance)
{
  SurfacePoint r;
  double best = std::numeric_limits<double>::infinity();
  std::size_t bestPiece = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d p = closest(k);
    const double d2 = (x - p).squaredNorm();
    if (d2 < best) {
      best = d2;
      r.point = p;
      bestPiece = k;
    }
  }
  const double d = std::sqrt(best);
  r.signedDistance = inside ? -d : d;
  r.normal = d > tolerance ? Eigen::Vector3d((inside ? -1.0 : 1.0) * (x - r.point) / d)
                           : Eigen::Vector3d(pieceNormal(bestPiece));
  return r;
}

}  // namespace gcsph::geometry
