// The walk's tetrahedron records (tet_links.h).
#include "oracle/tet_links.h"

#include "core/check.h"

namespace vo::oracle_detail {

namespace {

bool walkable(const Mesh& mesh, const CellTable& t, std::size_t c) {
    const CellGeom& g = t.cells[c];
    if (!g.convex || g.ntri != 4 || mesh.cell(c).size() != 4) return false;
    for (uint32_t k = 0; k < 4; ++k)
        if (t.tris[g.tri_begin + k].degenerate) return false;
    return true;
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
            r.corners[k] = static_cast<uint8_t>(lt.v[0] | lt.v[1] << 2 | lt.v[2] << 4);
            r.next[k] = TetLink::kExterior, r.across[k] = -1;
            const int32_t twin = table.twin[tri];
            if (twin < 0) continue;
            const auto nc =
                static_cast<std::size_t>(table.tri_cell[static_cast<std::size_t>(twin)]);
            if (!walkable(mesh, table, nc)) {
                r.next[k] = TetLink::kOther - twin;
                continue;
            }
            const auto k2 = static_cast<uint32_t>(twin) - table.cells[nc].tri_begin;
            r.next[k] = static_cast<int32_t>(nc << 2 | k2);
            const LocalTri& shared = table.tris[static_cast<std::size_t>(twin)];
            const int off = 6 - shared.v[0] - shared.v[1] - shared.v[2]; // local ids sum to 6
            r.across[k] = mesh.cell(nc)[static_cast<std::size_t>(off)];
        }
    }
    vertices.resize(mesh.points.size());
    for (std::size_t v = 0; v < vertices.size(); ++v)
        vertices[v] = {mesh.points[v], mesh.point_scalars.empty() ? 0.0 : mesh.point_scalars[v]};
}

} // namespace vo::oracle_detail
