#pragma once
// `carved`: a structured grid with random cells carved out (no TetGen needed).
#include "core/limits.h"
#include "families/grid.h"
#include "families/registry.h"
#include "mesh/mesh.h"

#include <cstdint>

namespace vo::families {

// An nx x ny x nz grid of boxes (hexahedra, or six Kuhn tetrahedra each) from which boxes are
// removed: at random (pattern random: each with probability carve), along straight tunnels
// through the grid (tunnels: until the fraction carve is gone), or only inside (cavities: closed
// internal voids, each interior box with probability carve). What remains is nonconvex, often
// disconnected, with edges and vertices where kept boxes only touch diagonally. Box sides along
// each axis are powers of two in [1, stretch] (random per layer), so coordinates are exact and
// every hexahedron face is exactly planar. Acyclic from every view: a subset of a rectilinear
// grid (grid.h). At least one box is always kept.
struct CarvedParams {
    enum class Pattern : uint8_t { random, tunnels, cavities };
    int nx = 6, ny = 6, nz = 6;
    GridCell cell = GridCell::tet;
    Pattern pattern = Pattern::random;
    double carve = 0.35;
    double stretch = 1; // largest ratio of box sides
    uint64_t seed = 0;  // which boxes go, the spacings and the scalar field
};

// Deterministic. Throws UsageError for bad parameters, ResourceError beyond `limits`.
Mesh make_carved(const CarvedParams& p, const Limits& limits = default_limits());
// The boxes kept, as a mask indexed (k * ny + j) * nx + i.
std::vector<uint8_t> carved_mask(const CarvedParams& p);

FamilyInfo carved_family();

} // namespace vo::families
