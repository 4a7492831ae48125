#pragma once
// The walk's tetrahedra in one cache line each (internal to oracle/; walk.h): a walk step through
// a tetrahedron reads its vertex ids, its local triangles and the neighbours behind them from
// one record, and each vertex's point and scalar from one more, instead of the five tables of
// CellTable and the mesh (a step of the 1M-cell helix was ~10 cache misses, README.md "The walk").
// The records copy CellTable's data exactly: the walk computes the same signs and values.
#include "core/vec.h"
#include "mesh/mesh.h"
#include "oracle/cell_table.h"

#include <cstdint>
#include <vector>

namespace vo::oracle_detail {

struct alignas(64) TetLink {
    // next[k] through local triangle k: kExterior, (cell << 2 | k') for the neighbouring
    // walkable tetrahedron entered through its local triangle k', or kOther - tri for any other
    // neighbouring cell, entered through oracle triangle tri.
    static constexpr int32_t kExterior = -1;
    static constexpr int32_t kOther = -2;
    int32_t id[4]; // global vertex ids, in the mesh's local order
    int32_t next[4];
    int32_t across[4];  // where next[k] >= 0: that tetrahedron's vertex off the shared triangle
    uint32_t tri_begin; // the cell's first oracle triangle (CellGeom::tri_begin)
    uint8_t
        corners[4];   // local triangle k's corners (CellTable::tris[tri_begin + k].v), 2 bits each
    uint8_t walkable; // a convex cell of four vertices and four triangles, none of zero area

    int corner(int k, int q) const { return corners[k] >> (2 * q) & 3; }
};
static_assert(sizeof(TetLink) == 64);

// A vertex's point and scalar (0 when the mesh has none), as EndGeometry reads them.
struct WalkVertex {
    Vec3 p;
    double s;
};

struct TetLinks {
    std::vector<TetLink> cells; // one per mesh cell; walkable == 0 where it is no tetrahedron
    std::vector<WalkVertex> vertices;

    // Empty when the mesh has too many cells to code as (cell << 2 | k).
    TetLinks(const Mesh& mesh, const CellTable& table);
    bool empty() const { return cells.empty(); }
    const TetLink& cell(int32_t c) const { return cells[static_cast<std::size_t>(c)]; }
    const WalkVertex& vertex(int32_t v) const { return vertices[static_cast<std::size_t>(v)]; }
    // The cell that next code `n` (>= 0) enters, and the oracle triangle it enters through.
    static int32_t cell_of(int32_t n) { return n >> 2; }
    int32_t tri_of(int32_t n) const {
        return static_cast<int32_t>(cell(cell_of(n)).tri_begin) + (n & 3);
    }
};

} // namespace vo::oracle_detail
