#pragma once
// `cyclic`: meshes with visibility cycles built in, and the views from which the cycle is visible.
#include "core/limits.h"
#include "families/registry.h"
#include "families/sticks.h"
#include "mesh/mesh.h"

#include <cstdint>

namespace vo::families {

// variant ring: count interlocking sticks (the `sticks` construction, 3 to 12 cells) alone.
// variant embedded (with TetGen only): the same ring of tetrahedral sticks inside a box filled
// with a conforming constrained Delaunay tetrahedralization (TetGen 'pY': the stick faces are
// kept exactly as they are, no Steiner points on them), so the cycle hides inside an otherwise
// ordinary connected mesh. From the views of cyclic_truth_views no order is image-space correct.
struct CyclicParams {
    enum class Variant : uint8_t { ring, embedded };
    Variant variant = Variant::ring;
    SticksParams sticks; // count, hex, thickness, width, seed
    double margin = 1.5; // embedded: the box's clearance around the ring
};

// Deterministic. Throws UsageError for bad parameters (embedded without TetGen, embedded with
// hexahedra), ResourceError beyond `limits`.
Mesh make_cyclic(const CyclicParams& p, const Limits& limits = default_limits());

// The radius of a disc about each ring corner, in the plane z = 0, inside the horizontal
// footprints of both sticks that cross there (the parallelogram's half width for hexahedra, the
// distance from the corner to the tetrahedron's footprint sides for tetrahedra), less 10%.
double sticks_crossing_radius(const SticksParams& p);

// The ground truth of a ring of sticks inside a mesh with bounding box `box`:
// cyclic_views are orthographic views exactly along -z and +z (views.h axis_view) whose pixel
// spacing is the crossing radius r, so every point of the plane is within r / sqrt 2 of a pixel
// centre and some pixel ray runs through each crossing disc, through the interiors of both sticks:
// stick i occludes stick i + 1 for every i, a cycle. Empty when such a view would need more than
// 8192 pixels per side.
// acyclic_views (ring alone, thickness and width at most 0.5): perspective views from the ring's
// centre (the origin) along +-x and +-y. Near each corner the upper stick lies above z = 0 and
// the lower one below it (checked by the tests with the sorter), so no ray from a point of the
// plane z = 0 meets both, and no other pair of sticks overlaps as seen from there.
GroundTruth sticks_ring_truth(const SticksParams& p, const Bounds3& box, bool ring_alone);

FamilyInfo cyclic_family();

} // namespace vo::families

namespace vo::families {
// The ground truth of a `sticks` family mesh (registered with that family): its ring alone.
GroundTruth sticks_family_truth(const ParamValues& values, uint64_t seed, const Mesh& mesh);
} // namespace vo::families
