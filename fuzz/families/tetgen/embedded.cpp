// The embedded variant of `cyclic`: a ring of tetrahedral sticks inside a box filled by TetGen.
#include "families/build.h"
#include "families/cyclic_embedded.h"
#include "families/detmath.h"
#include "families/tetgen/tetgen_run.h"

#include <cmath>

namespace vo::families {

namespace {

constexpr const char* kName = "cyclic";

// The box corners, outward to multiples of 1/8 (exact), VTK hexahedron order.
std::vector<Vec3> box_corners(const Bounds3& b, double margin) {
    auto down = [&](double x) { return std::floor((x - margin) * 8) / 8; };
    auto up = [&](double x) { return std::ceil((x + margin) * 8) / 8; };
    Vec3 lo{down(b.lo.x), down(b.lo.y), down(b.lo.z)}, hi{up(b.hi.x), up(b.hi.y), up(b.hi.z)};
    std::vector<Vec3> c;
    for (double z : {lo.z, hi.z}) {
        c.push_back({lo.x, lo.y, z}), c.push_back({hi.x, lo.y, z});
        c.push_back({hi.x, hi.y, z}), c.push_back({lo.x, hi.y, z});
    }
    return c;
}

TetgenInput plc_of(const Mesh& sticks, double margin) {
    TetgenInput in;
    in.points = sticks.points;
    const int32_t b = static_cast<int32_t>(in.points.size());
    for (const Vec3& c : box_corners(sticks.bounds(), margin)) in.points.push_back(c);
    const CellFaceTable& hex = face_table(CellType::hexahedron);
    for (int f = 0; f < 6; ++f) {
        std::vector<int32_t> q;
        for (int k = 0; k < 4; ++k) q.push_back(b + hex.face[f][k]);
        in.facets.push_back(q);
    }
    const CellFaceTable& tet = face_table(CellType::tetra);
    for (std::size_t c = 0; c < sticks.num_cells(); ++c) {
        auto ids = sticks.cell(c);
        Vec3 g{};
        for (int f = 0; f < 4; ++f)
            in.facets.push_back({ids[tet.face[f][0]], ids[tet.face[f][1]], ids[tet.face[f][2]]});
        for (int32_t id : ids) g += sticks.points[id];
        in.holes.push_back(g / 4.0);
    }
    return in;
}

} // namespace

Mesh make_embedded_cycle(const CyclicParams& p, const Limits& limits) {
    Mesh sticks = make_sticks(p.sticks, limits);
    TetgenOutput out = run_tetgen(kName, plc_of(sticks, p.margin), "pY", limits.max_points);
    uint64_t cells = out.tets.size() + sticks.num_cells();
    check_mesh_size(kName, out.points.size(), cells, 4 * cells, limits);
    Mesh m;
    reserve_mesh(m, out.points.size(), cells, 4 * cells);
    const Bounds3 box = sticks.bounds();
    for (std::size_t i = 0; i < out.points.size(); ++i) {
        const Vec3& q = out.points[i];
        double f = i < sticks.num_points()
                       ? sticks.point_scalars[i]
                       : 0.5 + 0.4 * det_sin(0.7 * q.x + 0.5 * q.y + 0.9 * (q.z - box.lo.z));
        m.points.push_back(q), m.point_scalars.push_back(f);
    }
    for (const auto& t : out.tets) push_tet(m, t[0], t[1], t[2], t[3]);
    for (std::size_t c = 0; c < sticks.num_cells(); ++c)
        push_cell(m, sticks.cell_types[c], sticks.cell(c).data(), 4);
    finish_mesh(m, kName, p.sticks.seed,
                "generated: the sticks' values, a smooth function of the position elsewhere");
    return m;
}

} // namespace vo::families
