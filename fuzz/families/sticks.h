#pragma once
// `sticks`: the smallest visibility cycle, three or more long cells overlapping cyclically.
#include "core/limits.h"
#include "core/vec.h"
#include "families/registry.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace vo::families {

// count long cells (one cell each, hexahedra or tetrahedra) along the extended edges of a
// regular count-gon in the plane z = 0, each rising along its length, so that near each corner
// the high end of stick i passes above the low start of stick (i + 1) mod count: seen from
// above or below, every stick occludes the next one around the ring, the classic visibility
// cycle that no ordering can resolve (paper section 2 defines visibility cycles, section 3.2 has
// MPVO's DFS report them, section 4 requires acyclic meshes). Sticks are pairwise disjoint;
// coordinates are dyadic, so the hexahedra are exact parallelepipeds with planar faces. All
// cells are positively oriented.
struct SticksParams {
    int count = 3;
    bool hex = true;         // hexahedra (parallelepipeds) or tetrahedra
    double thickness = 0.25; // vertical size of a stick
    double width = 0.5;      // horizontal size of a stick
    uint64_t seed = 0;       // only the rotation of the ring about z
};

// Deterministic. Throws UsageError for bad parameters.
Mesh make_sticks(const SticksParams& p, const Limits& limits = default_limits());

// The view directions from which the cycle is visible by construction: orthographic views
// along -z (from above) and +z (from below), any up vector not parallel to z. From these, the
// ray through each crossings()[i].upper meets stick i before stick (i + 1) mod count (from
// above; the reverse from below), so every order violates one relation of the cycle.
std::vector<Vec3> sticks_cyclic_view_dirs();

// Evidence of the cycle: for each i, a point strictly inside stick i directly above (same x and
// y, larger z) a point strictly inside stick (i + 1) mod count. Exact dyadic coordinates.
struct StickCrossing {
    int upper_cell, lower_cell;
    Vec3 upper, lower;
};
std::vector<StickCrossing> sticks_crossings(const SticksParams& p);

FamilyInfo sticks_family();

} // namespace vo::families
