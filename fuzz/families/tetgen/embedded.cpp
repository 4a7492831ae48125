// The embedded variant of `cyclic`: a ring of tetrahedral sticks inside a box filled by TetGen.
#include "core/error.h"
#include "families/build.h"
#include "families/cyclic_embedded.h"
#include "families/detmath.h"
#include "families/tetgen/tetgen_run.h"
#include "mesh/topology.h"

#include <cmath>
#include <string>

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

// TetGen's tetrahedra (in `out`) and the sticks as one mesh.
Mesh assemble(const Mesh& sticks, const TetgenOutput& out) {
    const uint64_t cells = out.tets.size() + sticks.num_cells();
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
    return m;
}

// The triangle lies in one face of the box (all three vertices on its plane; exact).
bool in_box_face(const Vec3& a, const Vec3& b, const Vec3& c, const Bounds3& box) {
    for (int k = 0; k < 3; ++k)
        for (double x : {box.lo[k], box.hi[k]})
            if (a[k] == x && b[k] == x && c[k] == x) return true;
    return false;
}

// Empty when the mesh fills the box exactly once, else what is wrong. Every cell is positively
// oriented (exact), Topology accepts the face matching (no face of three cells, neighbours on
// opposite sides), and every exterior triangle lies in one face of the box: the boundary of the
// cells, as a chain, is the box's surface, so every point of the box not on a face lies in
// exactly one cell (its winding number is 1). TetGen's Steiner points on the sticks' facets
// (campaign seed 9: the filler overlapped the sticks) break the exterior condition.
std::string fill_defect(const Mesh& m, const Bounds3& box) {
    try {
        Topology topo(m);
        if (topo.report().degenerate > 0) return "zero-volume tetrahedra";
        for (const ExteriorTri& t : topo.exterior_tris())
            if (!in_box_face(m.points[t.v[0]], m.points[t.v[1]], m.points[t.v[2]], box))
                return "an exterior triangle inside the box (TetGen split a stick's face)";
    } catch (const InputError& e) {
        return e.what();
    }
    return {};
}

} // namespace

// When TetGen crashes or its mesh does not fill the box exactly once, the generator tries again
// with the box grown by 1/8 (pYY, no Steiner points on interior facets, crashed TetGen more
// often); after kAttempts it refuses with UsageError (about 1 seed in 100).
Mesh make_embedded_cycle(const CyclicParams& p, const Limits& limits) {
    constexpr int kAttempts = 4;
    Mesh sticks = make_sticks(p.sticks, limits);
    std::string why;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
        TetgenInput in = plc_of(sticks, p.margin + attempt / 8.0);
        Bounds3 box;
        for (std::size_t i = sticks.num_points(); i < in.points.size(); ++i)
            box.extend(in.points[i]);
        TetgenOutput out;
        try {
            out = run_tetgen(kName, in, "pY", limits.max_points);
        } catch (const UsageError& e) {
            why = e.what();
            continue;
        }
        uint64_t cells = out.tets.size() + sticks.num_cells();
        check_mesh_size(kName, out.points.size(), cells, 4 * cells, limits);
        Mesh m = assemble(sticks, out);
        why = out.zero_volume > 0 ? "zero-volume tetrahedra" : fill_defect(m, box);
        if (!why.empty()) continue;
        finish_mesh(m, kName, p.sticks.seed,
                    "generated: the sticks' values, a smooth function of the position elsewhere");
        return m;
    }
    throw UsageError("gen cyclic: the embedded variant failed " + std::to_string(kAttempts) +
                     " times (last: " + why + "); try another seed or margin");
}

} // namespace vo::families
