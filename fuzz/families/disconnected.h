#pragma once
// `disconnected`: many components at very different scales, some touching at a vertex or an
// edge without sharing a face.
#include "core/limits.h"
#include "families/registry.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vo::families {

// A slots x slots x slots rectilinear grid of slots whose sides are powers of two between
// min_scale and max_scale (log-uniform per layer), each holding one component inside the middle
// three quarters of its slot, or nothing (probability `empty`): a scattered tetrahedron, a
// cluster (a Kuhn-split grid block of up to 3^3 boxes), a single zoo cell (hexahedron, wedge or
// pyramid), a zoo sphere (`spheres` of the slots: tetrahedra, pyramids, wedges, hexahedra), or a
// touching pair of tetrahedra (one below the slot's mid plane, one above) that meet at a shared
// vertex, at two coincident but distinct vertices, along a shared edge, along coincident
// distinct edges, with a vertex or an edge inside the other's face, or with crossing edges, and
// share no face. Coordinates are exact dyadic values (sphere slots are those where the placement
// is exact). Acyclic from every view when spheres = 0: the slots form a binary space partition,
// each component is one convex cell, two convex cells separated by a plane, or a Kuhn grid block.
struct DisconnectedParams {
    int slots = 3;
    double min_scale = 1e-3, max_scale = 1e3;
    int spheres = 2;
    double empty = 0.15;
    uint64_t seed = 0; // slot sizes, what each slot holds and its shape, the scalars
};

// What a slot holds: "tet", "cluster", "hexahedron", "wedge", "pyramid", "sphere",
// "touch-vertex-shared", "touch-vertex-coincident", "touch-edge-shared",
// "touch-edge-coincident", "touch-vertex-in-face", "touch-edge-in-face", "touch-edges-crossing".
struct DisconnectedItem {
    std::string kind;
    Bounds3 slot;
    int64_t first_cell = 0, cells = 0;
};

// Deterministic. Throws UsageError for bad parameters, ResourceError beyond `limits`. `items`
// receives the occupied slots in cell order.
Mesh make_disconnected(const DisconnectedParams& p, const Limits& limits = default_limits(),
                       std::vector<DisconnectedItem>* items = nullptr);

FamilyInfo disconnected_family();

} // namespace vo::families
