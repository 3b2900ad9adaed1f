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
//
// Off by default (particleDict `wallImages yes` turns them on): without the fluid's own
// mirror images beyond the plane (the fluid's operators see the space beyond only through
// the one symmetry layer) the images populate the far side at the wall only, and a
// checkerboard grows in the first fluid cells along the wall/symmetry edges. Measured
// (2026-12-25, CPU, float): multiParticle's spheres at delta0 5e-4 in the quick 10 x 14 x 8
// mm box, dt 2e-5: with the images an odd-even mode in x, y and z at the x = 0 / z = 0
// edges (p +6.8, -1.6, -1.7, +2.8 Pa over the corner's 2 x 2 cells at 20 ms, the corner
// cell moving into the plane and the wall at 4e-3 m/s), rho/rho0 within [0.9949, 1.0067]
// at 20 ms and a stop at 30 ms; without them [0.9983, 1.0028] at 20 ms and a stop only at
// 51 ms beneath a sphere; the first image row alone (reach 0.6 delta0) gave the images'
// run; Gamma 0 made it grow faster ([0.987, 1.015] at 15 ms), shifting off changed nothing,
// Gamma 10 damped it (the images' run then as the layer's to 40 ms, the run's end:
// rho/rho0 within [0.9999, 1.0053] for both).
// On the GPU (H200, delta0 2.5e-4) the images carried tutorials/settlingCylinder -coarse
// from its stop at 0.228 s (the corner of the x = 0 wall, the top wall and the z = 0 plane)
// to 0.258 s, where it stopped at such an edge (x = L wall, z = B plane), and stopped
// multiParticle's spheres at 0.163 s at one. Whole mirror images (every neighbour of a
// fluid particle near a plane reflected: sphSchemes symmetryPlanes mirror,
// sph/MirroredNeighbourView.hpp) did no better there (a stop at 21 ms).
#include "geometry/BoxDomain.hpp"
#include "geometry/BoxLattice.hpp"

namespace gcsph::geometry {

// The images of layer's wall sites (see above); none when the box has no symmetry face.
// reach must be positive (core::Error otherwise).
BoundaryLayer wallImages(const BoxDomain& domain, const BoundaryLayer& layer, double reach);

// layer followed by its wallImages (gcsphFillFluid's boundary layer).
BoundaryLayer withWallImages(const BoxDomain& domain, const BoundaryLayer& layer, double reach);

}  // namespace gcsph::geometry
