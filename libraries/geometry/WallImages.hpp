#pragma once
// Mirror images of the wall layer beyond the box's symmetry planes (gcsphFillFluid; the
// paper and NUMERICS.md are silent). A symmetry plane stands for the mirrored domain, so the
// walls that meet it go on beyond it. Without images, a fluid particle near a wall/symmetry
// edge sees the wall's particles on its side of the plane only: the layer of
// BoxLattice.hpp ends on the plane, and the fluid there sums a wall cut at the plane where
// the mirrored domain has it whole (the settling cylinder's coarse case stopped at 0.228 s at
// the top corner of the x = 0 wall, the top wall and the z = 0 plane, 2026-12-25, H200).
//
// wallImages gives, for each wall site of the layer (BoundarySiteKind::wall), its images
// under the reflections in the symmetry faces that fall within `reach` (the support radius)
// of the box: along each axis with a symmetry face the coordinate is reflected again and
// again in that axis' symmetry faces (in a slab thinner than the reach, an image of an image
// is within reach too), the axes combined, and an image kept when it lies off the site and
// within `reach` of the box (Euclidean). Each image has the site's normal and velocity with
// the reflected axes' components negated, area 0 (the faces inside the box tile the walls:
// no image carries a wall integral), and kind wall. In the solver each image takes its
// partner's p and rho (sph/MirrorPartners.hpp: the site inside the box that the image
// reflects back to); its own (25) would be summed over a cut support (tried, 2026-12-25:
// an image of an edge site in a 2 delta0 slab got p = -17,628 Pa in the first step).
// Symmetry sites have no images (they lie on their plane; across another plane they are
// the edge of two planes, which the layer holds as one site).
#include "geometry/BoxDomain.hpp"
#include "geometry/BoxLattice.hpp"

namespace gcsph::geometry {

// The images of layer's wall sites (see above); none when the box has no symmetry face.
// reach must be positive (core::Error otherwise).
BoundaryLayer wallImages(const BoxDomain& domain, const BoundaryLayer& layer, double reach);

// layer followed by its wallImages (gcsphFillFluid's boundary layer).
BoundaryLayer withWallImages(const BoxDomain& domain, const BoundaryLayer& layer, double reach);

}  // namespace gcsph::geometry
