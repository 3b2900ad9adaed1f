#pragma once
// Mirror images of a body's surface particles across the symmetry planes its end lies on
// (NUMERICS.md and the paper are silent; SymmetryPlaneFaces.hpp says why such a face has no
// particles). A symmetry plane stands for the mirrored domain, so a body through it has a
// mirror half beyond it. The fluid's operators see the space beyond a plane only through the
// one layer of symmetry particles ON the plane (with (27)'s values, or the covered
// particles' body values, CoveredSymmetryParticles.hpp): next to the body's side that
// layer does not mirror the body's surface, and the fluid layer nearest the plane gets sums
// that the fluid at mid-slab does not. The images fill that in: gcsphMeshSolids adds, for
// each surface particle within `reach` (the support radius) of such a plane, its reflection
// in the plane (position and normal reflected), as a solid-surface particle of the same
// body with dS = 0: it moves rigidly with the body (33), it takes its partner's pressure and
// density (below), it is summed by the fluid, the shifting and the covered test like any surface particle, and it
// carries no load in (31)-(32) (the body's surface inside the box carries all of it), and
// the penetration guard at the bodies (SolidSurfaceGuard.hpp, which acts within a surface
// particle's patch dS) does not act through it: fluid lies on the box's side only.
// An image's own (25) would be summed over a cut support (a fluid particle's mirror image
// can lie within R of a particle beyond the plane while the fluid particle does not, and
// the walk over the list misses it: the images 2.5 delta0 beyond the planes of the quick
// case saw no fluid and kept p = 0 while their partners had +-0.89 Pa), so each image takes
// its partner's p and rho after every stage's boundary values (sph/MirrorPartners.hpp,
// found through the cell list after each sort); then no image falls back (the quick case's
// boundary fallback count 48 -> 0), the case's mirror symmetry in x holds to round-off
// again (|U_x| / |U_y| 7e-16; 7e-10 while the images had their own (25)), and a covered
// symmetry particle that takes an image's values (CoveredSymmetryParticles.hpp keeps the
// first of equally near surface particles) takes its partner's.
// Images are made only for a body whose motion keeps the reflection: `motion fixed`, or
// free with planarMotion along the plane's normal (it moves in the plane and turns about
// its normal, so the reflected points stay the mirror of the moved ones); other bodies get
// none (their end could not stay on the plane anyway).
//
// Measured (2026-12-25): tutorials/settlingCylinder's prism at delta0 5e-4 in a 10 x 15 mm
// box, 10 layers between symmetry z planes, dt 2.5e-5, float, CPU. Without images a 3-D
// motion grew beside the prism from the planes inwards: the rms U_z of the fluid within 2 mm
// of the axis was 0.00081 m/s at 20 ms and 0.0022 at 30 ms (0.0054 at 50 ms) against the
// body's 0.013 and 0.017 m/s, and the fastest fluid moved at twice the body's speed; with the
// images (and their images in the shifting, sph/Shifting.hpp) 0.00049 and 0.00077 m/s, the
// fastest fluid at 1.07 times the body's speed (the same with and without the partners'
// values). On the GPU (H200; the images with their own (25) then) the paper's coarse case
// (-coarse, delta0 2.5e-4) stopped at 84 ms without them (rho/rho0 = 1.10 beside the
// prism's end, the guard acting at the box faces from 40 ms) and ran smoothly to 0.2 s with
// them (stopped at 0.228 s at a corner of the box); tutorials/dkt stopped in the closing gap
// between its two prisms either way (0.257 s without, 0.2445 s with them), but without them
// its density range and fastest fluid had grown from 0.15 s on (rho/rho0 in [0.92, 1.03] and
// 0.20 m/s at 0.25 s, the bodies at 0.04 m/s), with them [0.9987, 1.0016] and the bodies'
// speed up to 0.24 s.
#include "geometry/BoxDomain.hpp"
#include "geometry/SurfaceSamples.hpp"
#include "solids/PlacedBody.hpp"
#include "solids/SymmetryPlaneFaces.hpp"

namespace gcsph::solids {

// Whether body's motion keeps its mirror image across a plane normal to `axis` (see the
// header).
bool keepsMirrorImage(const RigidBody& body, int axis);

// The images (shape coordinates, area 0) of `sampling.kept` across each symmetry face of
// `domain` on which the body has left out a face (sampling.droppedArea > 0), for the kept
// samples within `reach` of that plane; none for a body that does not keep its mirror image.
geometry::SurfaceSamples symmetryPlaneImages(const PlacedBody& placed, const RigidBody& body,
                                             const SymmetryPlaneSampling& sampling, const geometry::BoxDomain& domain,
                                             double reach);

} // namespace gcsph::solids
