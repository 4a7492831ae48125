#pragma once
// `helix`: two intertwined helical tubes, the paper's Fig. 8 and Table 1 helix data sets.
#include "core/limits.h"
#include "families/registry.h"
#include "mesh/mesh.h"

#include <cstdint>

namespace vo::families {

// Two coaxial helical tubes about the z axis with the same pitch, a green inner one (helix
// radius inner_radius, scalar in [0, 0.4]) and a pink outer one (outer_radius, half a turn out of
// phase, scalar in [0.6, 1]), as the paper's Fig. 8 (3.57M cells; Table 1: 450K, 1.0M, 1.5M):
// two disjoint, nonconvex, intertwined components, where centroid sorts (MPVONC) fail. Each
// tube sweeps a rounded-square cross-section of ring x ring quads, lying in the meridian plane,
// along its helix by a screw motion; consecutive sections bound hexahedra that are split into
// six Kuhn tetrahedra each (conforming, all positively oriented).
struct HelixParams {
    int64_t cells = 100000; // target total cell count (used for what is 0 below)
    int ring = 0;           // cross-section quads per side; 0 = chosen for near-cubic cells
    int segments = 0;       // hexahedra per turn along each tube; 0 = chosen from cells
    double turns = 3;
    double inner_radius = 2, outer_radius = 3.5; // helix radii of the tube centre lines
    double tube_radius = 0.5;                    // half the side of the cross-section
    double pitch = 2.5;                          // rise per turn
    uint64_t seed = 0;                           // only the scalar field's phase
};

// The resolution actually used: cells = 12 ring^2 segments_total.
struct HelixLayout {
    int ring = 0;
    int segments_per_turn = 0;
    int64_t segments_total = 0; // per tube: round(segments_per_turn * turns)
    int64_t cells = 0;
};
// Throws UsageError for bad parameters, including tubes that could touch: it requires
// inner + tube < (outer - tube) cos(pi / segments) and pitch (1 - 1 / segments) > 2 tube.
HelixLayout helix_layout(const HelixParams& p);

// Deterministic. Throws UsageError for bad parameters, ResourceError beyond `limits`.
Mesh make_helix(const HelixParams& p, const Limits& limits = default_limits());

// Exterior triangles, derived: per tube 4 sides of ring x segments quads and 2 ends of
// ring^2 quads, two triangles each.
int64_t helix_exterior_triangles(const HelixLayout& layout);

FamilyInfo helix_family();

} // namespace vo::families
