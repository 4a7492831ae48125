#include "oracle/cell_table.h"

#include "core/check.h"
#include "core/error.h"

#include <algorithm>
#include <string>

namespace vo {

namespace {

// The largest triangle count whose edge-line EndCodes still fit in an int32.
constexpr std::size_t kMaxTriangles = (static_cast<std::size_t>(INT32_MAX) - 2) / 3;

std::array<int32_t, 3> sorted3(std::array<int32_t, 3> a) {
    if (a[0] > a[1]) std::swap(a[0], a[1]);
    if (a[1] > a[2]) std::swap(a[1], a[2]);
    if (a[0] > a[1]) std::swap(a[0], a[1]);
    return a;
}

uint8_t local_index(std::span<const int32_t> ids, int32_t v) {
    for (std::size_t k = 0; k < ids.size(); ++k)
        if (ids[k] == v) return static_cast<uint8_t>(k);
    VO_CHECK_MSG(false, "cell triangle uses a vertex outside its cell");
    return 0;
}

// Exact: (b - a) x (c - a) == 0.
bool zero_area(const Vec3& a, const Vec3& b, const Vec3& c, ExactContext& ctx) {
    return orient_dir(a, b, c, {1, 0, 0}, ctx) == Sign::zero &&
           orient_dir(a, b, c, {0, 1, 0}, ctx) == Sign::zero &&
           orient_dir(a, b, c, {0, 0, 1}, ctx) == Sign::zero;
}

// The geometric id of the cell's triangle q of Topology::cell_triangles (its links' interior
// triangles, then its exterior ones): its interior triangle index, or interior count plus its
// exterior triangle index.
int32_t geometric_id(const Topology& topo, std::size_t c, std::size_t q) {
    const std::size_t nl = topo.link_count(c);
    if (q < nl) return topo.links_begin(c)[q].tri();
    return static_cast<int32_t>(topo.interior_tris().size()) + topo.exterior_begin(c)[q - nl];
}

// Adds (or finds) the cell edge between local vertices a and b; returns its index within the
// cell and whether the triangle traverses it against its stored orientation.
uint8_t cell_edge(std::vector<LocalEdge>& edges, std::size_t begin, std::span<const int32_t> ids,
                  uint8_t a, uint8_t b, bool& flipped) {
    flipped = ids[a] > ids[b];
    if (flipped) std::swap(a, b);
    for (std::size_t k = begin; k < edges.size(); ++k)
        if (edges[k].a == a && edges[k].b == b) return static_cast<uint8_t>(k - begin);
    edges.push_back({a, b});
    return static_cast<uint8_t>(edges.size() - 1 - begin);
}

// Exact, as Topology: non-convex when a vertex lies strictly outside a triangle's plane.
bool cell_is_convex(const Mesh& m, std::size_t c, const LocalTri* t, int ntri, ExactContext& ctx) {
    if (m.cell_types[c] == CellType::tetra) return true;
    auto ids = m.cell(c);
    auto pt = [&](int k) {
        return m.points[static_cast<std::size_t>(ids[static_cast<std::size_t>(k)])];
    };
    for (int k = 0; k < ntri; ++k) {
        if (t[k].degenerate) continue;
        for (int v = 0; v < static_cast<int>(ids.size()); ++v) {
            if (v == t[k].v[0] || v == t[k].v[1] || v == t[k].v[2]) continue;
            if (orient3d(pt(t[k].v[0]), pt(t[k].v[1]), pt(t[k].v[2]), pt(v), ctx) == Sign::positive)
                return false;
        }
    }
    return true;
}

} // namespace

CellTable::CellTable(const Mesh& m, const Topology& topo) {
    VO_CHECK(topo.num_cells() == m.num_cells());
    ExactContext ctx;
    cells.resize(m.num_cells());
    const std::size_t expect = 2 * topo.interior_tris().size() + topo.exterior_tris().size();
    tris.reserve(expect), tri_cell.reserve(expect), tri_geo.reserve(expect);
    std::vector<std::array<int32_t, 3>> ctris;
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
        CellGeom& g = cells[c];
        g.tri_begin = static_cast<uint32_t>(tris.size());
        g.edge_begin = static_cast<uint32_t>(edges.size());
        if (topo.status(c) == CellStatus::degenerate) continue;
        topo.cell_triangles(c, ctris);
        if (tris.size() + ctris.size() > kMaxTriangles)
            throw ResourceError("oracle: more than " + std::to_string(kMaxTriangles) +
                                " cell triangles");
        auto ids = m.cell(c);
        const bool tet = m.cell_types[c] == CellType::tetra;
        for (std::size_t q = 0; q < ctris.size(); ++q) {
            const auto& t = ctris[q];
            LocalTri lt{};
            for (int k = 0; k < 3; ++k) lt.v[k] = local_index(ids, t[static_cast<std::size_t>(k)]);
            for (int k = 0; k < 3; ++k) {
                bool flipped;
                lt.e[k] = cell_edge(edges, g.edge_begin, ids, lt.v[k], lt.v[(k + 1) % 3], flipped);
                if (flipped) lt.flip = static_cast<uint8_t>(lt.flip | (1u << k));
            }
            // A tetrahedron of non-zero volume (exact, Topology) has no face of zero area.
            const auto& p = m.points;
            lt.degenerate = !tet && zero_area(p[static_cast<std::size_t>(t[0])],
                                              p[static_cast<std::size_t>(t[1])],
                                              p[static_cast<std::size_t>(t[2])], ctx);
            tris.push_back(lt);
            tri_cell.push_back(static_cast<int32_t>(c));
            tri_geo.push_back(geometric_id(topo, c, q));
        }
        g.ntri = static_cast<uint8_t>(ctris.size());
        g.nedge = static_cast<uint8_t>(edges.size() - g.edge_begin);
        g.convex = cell_is_convex(m, c, tris.data() + g.tri_begin, g.ntri, ctx);
        nonconvex += g.convex ? 0 : 1;
    }
    pair_twins(topo);
    build_stats = ctx.stats;
}

// The two copies of every interior triangle point at each other; the rest are exterior.
void CellTable::pair_twins(const Topology& topo) {
    const auto ninterior = static_cast<int32_t>(topo.interior_tris().size());
    std::vector<int32_t> first(static_cast<std::size_t>(ninterior), -1);
    twin.assign(tris.size(), -1);
    for (std::size_t t = 0; t < tris.size(); ++t) {
        const int32_t g = tri_geo[t];
        if (g >= ninterior) {
            exterior.push_back(static_cast<int32_t>(t));
            continue;
        }
        int32_t& f = first[static_cast<std::size_t>(g)];
        if (f < 0) {
            f = static_cast<int32_t>(t);
        } else {
            twin[t] = f;
            twin[static_cast<std::size_t>(f)] = static_cast<int32_t>(t);
        }
    }
}

std::array<int32_t, 3> CellTable::vertex_ids(const Mesh& m, int32_t tri) const {
    const LocalTri& t = tris[static_cast<std::size_t>(tri)];
    auto ids = m.cell(static_cast<std::size_t>(tri_cell[static_cast<std::size_t>(tri)]));
    return {ids[t.v[0]], ids[t.v[1]], ids[t.v[2]]};
}

std::array<int32_t, 3> CellTable::canonical_ids(const Mesh& m, int32_t tri) const {
    return sorted3(vertex_ids(m, tri));
}

void CellTable::validate(const Mesh& m) const {
    VO_CHECK(cells.size() == m.num_cells());
    VO_CHECK(tri_cell.size() == tris.size() && tri_geo.size() == tris.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
        const CellGeom& g = cells[c];
        auto nv = m.cell(c).size();
        VO_CHECK(g.tri_begin + g.ntri <= tris.size() && g.edge_begin + g.nedge <= edges.size());
        for (uint32_t k = g.tri_begin; k < g.tri_begin + g.ntri; ++k) {
            VO_CHECK(tri_cell[k] == static_cast<int32_t>(c));
            for (int e = 0; e < 3; ++e) {
                const LocalTri& t = tris[k];
                VO_CHECK(t.v[e] < nv && t.e[e] < g.nedge);
                const LocalEdge& ed = edges[g.edge_begin + t.e[e]];
                bool flipped = (t.flip >> e) & 1u;
                uint8_t from = flipped ? ed.b : ed.a, to = flipped ? ed.a : ed.b;
                VO_CHECK(from == t.v[e] && to == t.v[(e + 1) % 3]);
            }
        }
    }
}

} // namespace vo
