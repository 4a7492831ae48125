#pragma once
// `slabs`: the bread-sliced tetrahedral grid of the paper's section 5.2 (Figs. 11-13).
#include "core/limits.h"
#include "families/registry.h"
#include "mesh/mesh.h"

#include <cstdint>

namespace vo::families {

// An nx x ny x nz grid of unit hexahedra (x, y across, z the long axis), each split into six
// Kuhn tetrahedra along its main diagonal (conforming: face diagonals of neighbours agree), cut
// across z into gaps + 1 slabs of as equal a number of layers as possible, separated by gaps of
// gap_width cells whose faces are parallel to the ends (section 5.2: 50 x 50 x 100 hexes, 1.5M
// tets, 0..95 gaps, each gap adding 10,000 exterior triangles). The grid is centred at the
// origin, jittered, then rotated (degrees about x, then y, then z), scaled and offset.
struct SlabsParams {
    int nx = 10, ny = 10, nz = 20;
    int gaps = 3;
    double gap_width = 0.5; // in cells; 0 makes the slabs touch (coincident, unshared faces)
    // Random displacement of the grid points, at most jitter cells per coordinate (z only for
    // points off the slab ends, which stay planar). jitter <= 0.09 keeps every tet positive:
    // the edge matrix of a Kuhn tet has smallest singular value 0.5549 and the displacement
    // perturbs it by at most 6 * jitter in Frobenius norm.
    double jitter = 0;
    double rx = 0, ry = 0, rz = 0; // degrees
    double scale = 1;              // edge length of a cell
    double ox = 0, oy = 0, oz = 0; // offset of the centre
    uint64_t seed = 0;             // the scalar field's coefficients and the jitter
};

// Deterministic (bit-identical on every IEEE platform). Throws UsageError for bad parameters,
// ResourceError beyond `limits`.
Mesh make_slabs(const SlabsParams& p, const Limits& limits = default_limits());

// The first layer of slab s (s = 0..gaps+1; slab s has layers [first(s), first(s + 1))).
int slab_first_layer(const SlabsParams& p, int s);
// Exterior triangles of the mesh, derived: each slab has 2 ends of nx*ny quads and four sides
// of (nx or ny) * layers quads, two triangles each: 4 nx ny (gaps + 1) + 4 (nx + ny) nz.
int64_t slabs_exterior_triangles(const SlabsParams& p);

FamilyInfo slabs_family();

} // namespace vo::families
