#pragma once
// `pixelgaps`: parallel slabs at any orientation separated by gaps down to a pixel and below.
#include "core/limits.h"
#include "families/grid.h"
#include "families/registry.h"
#include "mesh/mesh.h"

#include <array>
#include <cstdint>

namespace vo::families {

// slabs slabs of nx x ny x layers boxes (hexahedra or six Kuhn tetrahedra each) stacked along the
// slab normal with gaps of `gap` world units between them (0 makes them touch: coincident,
// unshared faces), boxes of edge `cell`, rotated by a random rotation from the seed. The rotation
// is exact: an integer quaternion q gives the integer matrix M = |q|^2 R, and every point is
// M (integer lattice point) 2^e, computed in int64 and converted exactly, so the slabs are exact
// parallelepipeds with exactly parallel faces, and the gap and cell are exact multiples of the
// unit |q|^2 2^e (about cell 2^-28). Acyclic from every view: the grid and slab planes form a
// binary space partition. With orient = axis the rotation is the identity.
struct PixelGapsParams {
    int nx = 6, ny = 6, layers = 2, slabs = 4;
    double gap = 0.01; // world units; at most 16 cells
    double cell = 1;   // world units
    bool random_orientation = true;
    GridCell cell_type = GridCell::tet;
    uint64_t seed = 0; // the rotation and the scalar field
};

// The exact construction behind a mesh.
struct PixelGapsLayout {
    std::array<int64_t, 4> quaternion{1, 0, 0, 0}; // w, x, y, z
    int64_t norm = 1;                              // w^2 + x^2 + y^2 + z^2
    int64_t matrix[3][3] = {};                     // norm * R
    int64_t unit_cells = 0;                        // lattice units per cell
    int64_t unit_gap = 0;                          // lattice units per gap
    int exponent = 0;                              // world = M * lattice * 2^exponent
    double cell = 0, gap = 0;                      // exact world sizes
    Vec3 normal;                                   // R e_z (rounded): the slabs' normal
};
// Throws UsageError for bad parameters (a gap of more than 16 cells, or a positive gap below
// the unit).
PixelGapsLayout pixelgaps_layout(const PixelGapsParams& p);

// Deterministic. Throws UsageError for bad parameters, ResourceError beyond `limits`.
Mesh make_pixelgaps(const PixelGapsParams& p, const Limits& limits = default_limits());

FamilyInfo pixelgaps_family();

} // namespace vo::families
