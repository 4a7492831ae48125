// The walk's tetrahedron records (tet_links.h).
#include "oracle/tet_links.h"

#include "core/check.h"

namespace vo::oracle_detail {

namespace {

bool walkable(const Mesh& mesh, const CellTable& t, std::size_t c) {
    const CellGeom& g = t.cells[c];
    return g.convex && g.ntri == 4 && mesh.cell(c).size() == 4;
}

} // namespace

TetLinks::TetLinks(const Mesh& mesh, const CellTable& table) {
    const std::size_t n = table.cells.size();
    if (n >= (std::size_t{1} << 29)) return; // (cell << 2 | k) must fit an int32
    cells.resize(n);
    for (std::size_t c = 0; c < n; ++c) {
        TetLink& r = cells[c];
        const CellGeom& g = table.cells[c];
        r = TetLink{};
        r.tri_begin = g.tri_begin;
        if (!walkable(mesh, table, c)) continue;
        r.walkable = 1;
        auto ids = mesh.cell(c);
        for (int k = 0; k < 4; ++k) r.id[k] = ids[static_cast<std::size_t>(k)];
        for (int k = 0; k < 4; ++k) {
            const std::size_t tri = g.tri_begin + static_cast<uint32_t>(k);
            const LocalTri& lt = table.tris[tri];
            for (int q = 0; q < 3; ++q) r.v[k][q] = lt.v[q];
            if (lt.degenerate) r.degenerate = static_cast<uint8_t>(r.degenerate | (1u << k));
            const int32_t twin = table.twin[tri];
            if (twin < 0) {
                r.next[k] = TetLink::kExterior;
                continue;
            }
            const auto nc =
                static_cast<std::size_t>(table.tri_cell[static_cast<std::size_t>(twin)]);
            r.next[k] = walkable(mesh, table, nc)
                            ? static_cast<int32_t>(nc << 2) |
                                  (twin - static_cast<int32_t>(table.cells[nc].tri_begin))
                            : TetLink::kOther - twin;
        }
    }
    vertices.resize(mesh.points.size());
    for (std::size_t v = 0; v < vertices.size(); ++v)
        vertices[v] = {mesh.points[v], mesh.point_scalars.empty() ? 0.0 : mesh.point_scalars[v]};
}

} // namespace vo::oracle_detail
