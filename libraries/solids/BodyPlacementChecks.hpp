#pragma once
// Checks of the bodies' initial placement (gcsphMeshSolids): every body inside the domain
// box with at least the fluid gap to each face, and no two bodies overlapping. Each error
// is a core::FatalIOError at the body's entry of constant/solidsDict naming the body and
// the face or the other body.
#include "geometry/BoxDomain.hpp"
#include "solids/SolidsDict.hpp"

#include <vector>

namespace gcsph::solids {

// The distance from the solid to each face plane (exact extent: PlacedBody::support) must
// be at least `gap`, less a round-off of 1e-9 of the domain size. gcsphMeshSolids passes
// delta0/2, the gap the fill keeps between fluid and walls (BoxLattice.hpp) and bodies
// (FluidCarving.hpp): a body closer to a wall would leave no room for the first fluid
// layer, one touching or crossing it is not a case at all. Periodic faces get the same
// rule (a body across a periodic face is not supported).
void checkInsideDomain(const std::vector<BodyDefinition>& bodies, const geometry::BoxDomain& domain, double gap);

// No two bodies overlap in volume (touching is fine). Broad phase: world bounding boxes;
// then exact where the geometry allows: sphere-sphere by the centres' distance,
// sphere-polyhedron by the signed distance of the centre to each convex part, polyhedron
// and compound parts pairwise by the separating-axis test (geometry/ConvexOverlap.hpp);
// a triangle mesh against anything by the signed distances of each body's surface
// samples (spacing delta0) to the other (a sample more than the tolerance inside the
// other body is an overlap). The tolerance is 1e-9 of the pair's size.
void checkNoOverlap(const std::vector<BodyDefinition>& bodies, double delta0);

}  // namespace gcsph::solids
