#include "families/grid.h"

#include "core/check.h"
#include "families/build.h"

namespace vo::families {

std::vector<double> unit_coordinates(int n) {
    std::vector<double> c(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) c[static_cast<std::size_t>(i)] = i;
    return c;
}

int32_t push_point(Mesh& m, const Vec3& p, double scalar) {
    m.points.push_back(p);
    m.point_scalars.push_back(scalar);
    return static_cast<int32_t>(m.points.size() - 1);
}

namespace {

struct GridPoints {
    const RectGrid& g;
    const GridMaps& maps;
    Mesh& m;
    std::vector<int32_t> id; // -1 until used
    int32_t at(int i, int j, int k) {
        const std::size_t sx = g.x.size(), sy = g.y.size();
        std::size_t key = (static_cast<std::size_t>(k) * sy + j) * sx + i;
        if (id[key] >= 0) return id[key];
        Vec3 q{g.x[i], g.y[j], g.z[k]};
        Vec3 unit{(q.x - g.x.front()) / (g.x.back() - g.x.front()),
                  (q.y - g.y.front()) / (g.y.back() - g.y.front()),
                  (q.z - g.z.front()) / (g.z.back() - g.z.front())};
        Vec3 p = maps.place ? maps.place(q) : q;
        return id[key] = push_point(m, p, maps.scalar ? maps.scalar(unit) : 0.5);
    }
};

} // namespace

int64_t append_grid(Mesh& m, const RectGrid& g, GridCell kind, const GridMaps& maps) {
    VO_CHECK(g.nx() >= 1 && g.ny() >= 1 && g.nz() >= 1);
    GridPoints pts{g, maps, m, std::vector<int32_t>(g.x.size() * g.y.size() * g.z.size(), -1)};
    int64_t added = 0;
    for (int k = 0; k < g.nz(); ++k)
        for (int j = 0; j < g.ny(); ++j)
            for (int i = 0; i < g.nx(); ++i) {
                if (maps.keep && !maps.keep(i, j, k)) continue;
                int32_t corner[8]; // bit 0: +x, bit 1: +y, bit 2: +z
                for (int b = 0; b < 8; ++b)
                    corner[b] = pts.at(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
                if (kind == GridCell::tet) {
                    append_kuhn_tets(m, corner);
                    added += 6;
                } else {
                    const int32_t hex[8] = {corner[0], corner[1], corner[3], corner[2],
                                            corner[4], corner[5], corner[7], corner[6]};
                    push_cell(m, CellType::hexahedron, hex, 8);
                    added += 1;
                }
            }
    return added;
}

} // namespace vo::families
