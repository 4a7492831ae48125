#pragma once
// Random closed surfaces for the `nonconvex` family, built as OpenMesh triangle meshes (which
// checks that each is a closed, consistently oriented 2-manifold: add_face refuses complex edges,
// and no halfedge may stay on a boundary), returned as plain arrays. Compiled only with
// VISORDER_HAVE_OPENMESH. Coordinates come from the portable sine (detmath.h) and rng.h, so the
// surfaces are the same on every platform.
#include "core/vec.h"

#include <array>
#include <cstdint>
#include <vector>

namespace vo::families {

struct Surface {
    std::vector<Vec3> points;
    std::vector<std::array<int32_t, 3>> tris; // outward (positive enclosed volume)
};

enum class SurfaceShape : uint8_t { torus, tube, blob, shells };

struct SurfaceSet {
    std::vector<Surface> surfaces; // disjoint; a point is inside the solid when a ray from it
                                   // crosses them an odd number of times
    std::vector<Vec3> holes;       // a point strictly inside each empty cavity
};

// torus: a torus with a wavy tube radius. tube: a tube bent along 200..300 degrees of a rising
// arc, closed by flat caps (deeply nonconvex). blob: a star-shaped surface r(d) = 0.35 +
// sum of narrow lobes, with deep valleys between them. shells: a blob, a smaller blob inside it
// bounding a cavity, and a core blob inside the cavity (nested radial graphs over the same
// sphere triangulation, hence disjoint). `resolution` sets the grid (about 2 resolution^2
// triangles per surface). Deterministic in the seed.
SurfaceSet make_surfaces(SurfaceShape shape, int resolution, uint64_t seed);

} // namespace vo::families
