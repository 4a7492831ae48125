#pragma once
// Small literal and generated meshes for tests (the full families live in fuzz/families).
#include "mesh/mesh.h"

#include <array>
#include <cmath>
#include <functional>
#include <map>

namespace vo::test {

// Two tets sharing triangle (0 1 2): apex 3 above, apex 4 below.
inline Mesh two_tets() {
    Mesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 1}, {0.2, 0.2, -1}};
    m.add_cell(CellType::tetra, {0, 1, 2, 3});
    m.add_cell(CellType::tetra, {0, 2, 1, 4});
    m.source = "two_tets";
    return m;
}

// An nx x ny x nz grid of cubes (side h, origin o), each split into 6 tets along its main
// diagonal (Kuhn), conforming; keep(i, j, k) selects the cubes present, shift(i, j, k) moves a
// cube's vertices (slabs: a gap between groups of layers).
inline Mesh tet_grid(int nx, int ny, int nz, double h = 1.0, Vec3 o = {0, 0, 0},
                     std::function<bool(int, int, int)> keep = nullptr,
                     std::function<Vec3(int, int, int)> shift = nullptr) {
    Mesh m;
    m.source = "tet_grid";
    std::map<std::array<double, 3>, int32_t> ids; // vertices merged by position
    auto point_id = [&](Vec3 p) {
        auto [it, fresh] = ids.try_emplace({p.x, p.y, p.z}, static_cast<int32_t>(m.points.size()));
        if (fresh) m.points.push_back(p);
        return it->second;
    };
    static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                    {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                if (keep && !keep(i, j, k)) continue;
                Vec3 s = shift ? shift(i, j, k) : Vec3{0, 0, 0};
                int32_t id[8];
                for (int b = 0; b < 8; ++b)
                    id[b] = point_id(o + s +
                                     h * Vec3{double(i + (b & 1)), double(j + ((b >> 1) & 1)),
                                              double(k + ((b >> 2) & 1))});
                for (const auto& pm : perms) {
                    int v1 = 1 << pm[0], v2 = v1 | (1 << pm[1]);
                    m.add_cell(CellType::tetra, {id[0], id[v1], id[v2], id[7]});
                }
            }
    return m;
}

// n disjoint tets stacked along z (PN relations only).
inline Mesh tet_stack(int n) {
    Mesh m;
    m.source = "tet_stack";
    for (int k = 0; k < n; ++k) {
        double z = 2.0 * k;
        auto b = static_cast<int32_t>(m.points.size());
        m.points.insert(m.points.end(), {{0, 0, z}, {1, 0, z}, {0, 1, z}, {0.3, 0.3, z + 1}});
        m.add_cell(CellType::tetra, {b, b + 1, b + 2, b + 3});
    }
    return m;
}

// Three hexahedral sticks around a triangle, each resting on the next at one crossing: the
// smallest visibility cycle, seen from above (+z) or below.
inline Mesh three_sticks() {
    Mesh m;
    m.source = "three_sticks";
    const double R = 2.0, w = 0.3, h = 0.2, ext = 0.6;
    Vec3 T[3];
    for (int k = 0; k < 3; ++k)
        T[k] = {R * std::cos(2 * M_PI * k / 3), R * std::sin(2 * M_PI * k / 3), 0};
    for (int k = 0; k < 3; ++k) {
        Vec3 d = normalize(T[(k + 1) % 3] - T[k]);
        Vec3 A = T[k] - ext * d, B = T[(k + 1) % 3] + ext * d;
        A.z = 0.0, B.z = 1.0; // low at its start, high where it crosses the next stick
        Vec3 side{-d.y * w / 2, d.x * w / 2, 0}, up{0, 0, h / 2};
        auto b = static_cast<int32_t>(m.points.size());
        m.points.insert(m.points.end(),
                        {A - side - up, B - side - up, B + side - up, A + side - up, A - side + up,
                         B - side + up, B + side + up, A + side + up});
        m.add_cell(CellType::hexahedron, {b, b + 1, b + 2, b + 3, b + 4, b + 5, b + 6, b + 7});
    }
    return m;
}

} // namespace vo::test
