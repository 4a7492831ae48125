#include "families/disconnected.h"

#include "core/error.h"
#include "families/build.h"
#include "families/exact_ops.h"
#include "families/grid.h"
#include "families/rng.h"
#include "families/spheres.h"
#include "predicates/predicates.h"

#include <cmath>

namespace vo::families {

namespace {

constexpr const char* kName = "disconnected";

std::vector<ParamSpec> disconnected_specs() {
    using T = ParamType;
    return {
        {"slots", T::integer, "3", "slots per axis (slots^3 components at most)", 1, 8, false, {}},
        {"min-scale",
         T::real,
         "0.001",
         "smallest slot side (rounded to a power of two)",
         1e-6,
         1,
         false,
         {}},
        {"max-scale",
         T::real,
         "1000",
         "largest slot side (rounded to a power of two)",
         1,
         1e6,
         false,
         {}},
        {"spheres",
         T::integer,
         "2",
         "slots holding a zoo sphere (makes the truth unknown)",
         0,
         64,
         false,
         {}},
        {"empty", T::real, "0.15", "probability that a slot stays empty", 0, 0.9, false, {}},
    };
}

ParamValues to_values(const DisconnectedParams& p) {
    ParamValues v;
    v.set_integer("slots", p.slots), v.set_integer("spheres", p.spheres);
    v.set_real("min-scale", p.min_scale), v.set_real("max-scale", p.max_scale);
    v.set_real("empty", p.empty);
    return v;
}

DisconnectedParams from_values(const ParamValues& v, uint64_t seed) {
    DisconnectedParams p;
    p.slots = static_cast<int>(v.integer("slots"));
    p.spheres = static_cast<int>(v.integer("spheres"));
    p.min_scale = v.real("min-scale"), p.max_scale = v.real("max-scale");
    p.empty = v.real("empty");
    p.seed = seed;
    return p;
}

// A component in the unit slot [0, 1]^3: points and cells with local ids.
struct Part {
    std::vector<Vec3> pts;
    std::vector<CellType> types;
    std::vector<std::vector<int32_t>> cells;
    void cell(CellType t, std::vector<int32_t> ids) { types.push_back(t), cells.push_back(ids); }
    int32_t point(Vec3 p) {
        pts.push_back(p);
        return static_cast<int32_t>(pts.size() - 1);
    }
    // A positively oriented tetrahedron of the given local ids.
    void tet(int32_t a, int32_t b, int32_t c, int32_t d) {
        ExactContext ctx;
        if (orient3d(pts[a], pts[b], pts[c], pts[d], ctx) == Sign::negative) std::swap(c, d);
        cell(CellType::tetra, {a, b, c, d});
    }
};

double dyadic(Rng& rng, int lo64, int hi64) {
    return rng.range(lo64, hi64) / 64.0;
}
Vec3 dyadic(Rng& rng, int lo64, int hi64, int zlo64, int zhi64) {
    return {dyadic(rng, lo64, hi64), dyadic(rng, lo64, hi64), dyadic(rng, zlo64, zhi64)};
}

// Points strictly below (side -1) or above (+1) the mid plane z = 1/2, not coplanar with `base`.
void add_off_plane(Part& part, Rng& rng, const std::vector<int32_t>& base, int side, int count,
                   std::vector<int32_t>& out) {
    ExactContext ctx;
    for (;;) {
        std::vector<Vec3> cand;
        for (int k = 0; k < count; ++k)
            cand.push_back(side < 0 ? dyadic(rng, 8, 56, 8, 28) : dyadic(rng, 8, 56, 36, 56));
        std::vector<Vec3> all;
        for (int32_t id : base) all.push_back(part.pts[id]);
        all.insert(all.end(), cand.begin(), cand.end());
        if (orient3d(all[0], all[1], all[2], all[3], ctx) == Sign::zero) continue;
        for (const Vec3& c : cand) out.push_back(part.point(c));
        return;
    }
}

Part random_tet(Rng& rng) {
    Part part;
    ExactContext ctx;
    for (;;) {
        Vec3 p[4];
        for (Vec3& q : p) q = dyadic(rng, 8, 56, 8, 56);
        if (orient3d(p[0], p[1], p[2], p[3], ctx) == Sign::zero) continue;
        for (const Vec3& q : p) part.point(q);
        part.tet(0, 1, 2, 3);
        return part;
    }
}

// Two tetrahedra meeting in the mid plane: the contact points `a` (in A) and `b` (in B, equal to
// or inside A's contact set), each completed off the plane.
Part touching(Rng& rng, const std::vector<Vec3>& a, const std::vector<Vec3>& b, bool shared) {
    Part part;
    std::vector<int32_t> ia, ib;
    for (const Vec3& p : a) ia.push_back(part.point(p));
    if (shared) {
        ib = ia;
    } else {
        for (const Vec3& p : b) ib.push_back(part.point(p));
    }
    std::vector<int32_t> da = ia, db = ib;
    add_off_plane(part, rng, ia, -1, 4 - static_cast<int>(ia.size()), da);
    add_off_plane(part, rng, ib, +1, 4 - static_cast<int>(ib.size()), db);
    part.tet(da[0], da[1], da[2], da[3]);
    part.tet(db[0], db[1], db[2], db[3]);
    return part;
}

Vec3 on_plane(Rng& rng) {
    return {dyadic(rng, 16, 48), dyadic(rng, 16, 48), 0.5};
}

// A triangle in the mid plane, non-degenerate.
std::vector<Vec3> plane_triangle(Rng& rng) {
    ExactContext ctx;
    for (;;) {
        Vec3 t[3] = {on_plane(rng), on_plane(rng), on_plane(rng)};
        if (orient2d({t[0].x, t[0].y}, {t[1].x, t[1].y}, {t[2].x, t[2].y}, ctx) != Sign::zero)
            return {t[0], t[1], t[2]};
    }
}

Part touching_pair(Rng& rng, int variant, std::string& kind) {
    switch (variant) {
    case 0:
    case 1: {
        Vec3 p = on_plane(rng);
        kind = variant == 0 ? "touch-vertex-shared" : "touch-vertex-coincident";
        return touching(rng, {p}, {p}, variant == 0);
    }
    case 2:
    case 3: {
        Vec3 p = on_plane(rng), q = on_plane(rng);
        while (q == p) q = on_plane(rng);
        kind = variant == 2 ? "touch-edge-shared" : "touch-edge-coincident";
        return touching(rng, {p, q}, {p, q}, variant == 2);
    }
    case 4:
    case 5: {
        std::vector<Vec3> t = plane_triangle(rng);
        // Strict convex combinations (weights 1/4, 1/4, 1/2): inside the triangle, exact.
        Vec3 v1 = 0.25 * (t[0] + t[1]) + 0.5 * t[2];
        Vec3 v2 = 0.25 * (t[1] + t[2]) + 0.5 * t[0];
        kind = variant == 4 ? "touch-vertex-in-face" : "touch-edge-in-face";
        if (variant == 4) return touching(rng, t, {v1}, false);
        return touching(rng, t, {v1, v2}, false);
    }
    default: {
        Vec3 c{0.5, 0.5, 0.5};
        // |d1.x d2.y| >= 16 > 9 >= |d1.y d2.x| (in 1/64^2): never parallel.
        Vec3 d1{dyadic(rng, 4, 12), dyadic(rng, -3, 3), 0};
        Vec3 d2{dyadic(rng, -3, 3), dyadic(rng, 4, 12), 0};
        kind = "touch-edges-crossing";
        return touching(rng, {c - d1, c + d1}, {c - d2, c + d2}, false);
    }
    }
}

Part zoo_cell(Rng& rng, std::string& kind) {
    Part part;
    double x0 = dyadic(rng, 8, 24), x1 = dyadic(rng, 40, 56), y0 = dyadic(rng, 8, 24),
           y1 = dyadic(rng, 40, 56), z0 = dyadic(rng, 8, 24), z1 = dyadic(rng, 40, 56);
    int which = static_cast<int>(rng.below(3));
    if (which == 0) {
        kind = "hexahedron";
        for (double z : {z0, z1}) {
            part.point({x0, y0, z}), part.point({x1, y0, z});
            part.point({x1, y1, z}), part.point({x0, y1, z});
        }
        part.cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
    } else if (which == 1) {
        kind = "wedge"; // bottom (0, 1, 2) clockwise from above: its face normal points down
        for (double z : {z0, z1}) {
            part.point({x0, y0, z}), part.point({x0, y1, z}), part.point({x1, y0, z});
        }
        part.cell(CellType::wedge, {0, 1, 2, 3, 4, 5});
    } else {
        kind = "pyramid"; // base counterclockwise from the apex above
        part.point({x0, y0, z0}), part.point({x1, y0, z0});
        part.point({x1, y1, z0}), part.point({x0, y1, z0});
        part.point({dyadic(rng, 24, 40), dyadic(rng, 24, 40), z1});
        part.cell(CellType::pyramid, {0, 1, 2, 3, 4});
    }
    return part;
}

// A small zoo sphere centred in the unit slot, radius 3/8 (its shells scaled by 1/4).
Part sphere_part(uint64_t seed) {
    SpheresParams sp;
    sp.count = 1, sp.longitudes = 8, sp.latitudes = 4, sp.layers = 1, sp.seed = seed;
    Mesh s = make_spheres(sp);
    Part part;
    const Vec3 c = s.points[0];
    for (const Vec3& p : s.points) part.point(Vec3{0.5, 0.5, 0.5} + 0.25 * (p - c));
    for (std::size_t k = 0; k < s.num_cells(); ++k) {
        auto ids = s.cell(k);
        part.cell(s.cell_types[k], std::vector<int32_t>(ids.begin(), ids.end()));
    }
    return part;
}

struct Slot {
    Vec3 lo, size;
    Vec3 place(const Vec3& u) const {
        return {lo.x + size.x * u.x, lo.y + size.y * u.y, lo.z + size.z * u.z};
    }
    bool exact_for(const Part& part) const {
        for (const Vec3& u : part.pts) {
            Vec3 s{size.x * u.x, size.y * u.y, size.z * u.z};
            if (!sum_is_exact(lo, s) || s.x / size.x != u.x || s.y / size.y != u.y ||
                s.z / size.z != u.z)
                return false;
        }
        return true;
    }
};

std::vector<double> slot_coordinates(const DisconnectedParams& p, Rng& rng) {
    int lo = static_cast<int>(std::lround(std::log2(nearest_power_of_two(p.min_scale))));
    int hi = static_cast<int>(std::lround(std::log2(nearest_power_of_two(p.max_scale))));
    std::vector<double> c{0.0};
    for (int i = 0; i < p.slots; ++i)
        c.push_back(c.back() + std::ldexp(1.0, static_cast<int>(rng.range(lo, hi))));
    return c;
}

void append_part(Mesh& m, const Part& part, const Slot& slot, double base) {
    const int32_t first = static_cast<int32_t>(m.points.size());
    for (const Vec3& u : part.pts) push_point(m, slot.place(u), base + 0.1 * (u.x - 0.5));
    for (std::size_t c = 0; c < part.cells.size(); ++c) {
        std::vector<int32_t> ids = part.cells[c];
        for (int32_t& id : ids) id += first;
        push_cell(m, part.types[c], ids.data(), static_cast<int>(ids.size()));
    }
}

Mesh make_from_values(const ParamValues& v, uint64_t seed, const Limits& limits) {
    return make_disconnected(from_values(v, seed), limits);
}

GroundTruth disconnected_truth(const ParamValues& v, uint64_t, const Mesh&) {
    if (v.integer("spheres") > 0) return {};
    return {Acyclicity::acyclic,
            "components in the boxes of a rectilinear grid (a binary space partition), each one "
            "convex cell, two convex cells on either side of a plane, or a Kuhn grid block",
            {},
            {},
            {}};
}

} // namespace

Mesh make_disconnected(const DisconnectedParams& p, const Limits& limits,
                       std::vector<DisconnectedItem>* items) {
    check_params(kName, disconnected_specs(), to_values(p));
    const uint64_t slots = uint64_t(p.slots) * p.slots * p.slots;
    check_mesh_size(kName, slots * 170, slots * 170, slots * 800, limits); // sphere: 160 cells
    Rng rng(p.seed, 40);
    std::vector<double> xs = slot_coordinates(p, rng), ys = slot_coordinates(p, rng),
                        zs = slot_coordinates(p, rng);
    Part sphere = sphere_part(p.seed);
    int spheres_left = p.spheres;
    Mesh m;
    for (uint64_t s = 0; s < slots; ++s) {
        int i = static_cast<int>(s % p.slots), j = static_cast<int>(s / p.slots % p.slots),
            k = static_cast<int>(s / p.slots / p.slots);
        Slot slot{{xs[i], ys[j], zs[k]}, {xs[i + 1] - xs[i], ys[j + 1] - ys[j], zs[k + 1] - zs[k]}};
        double base = rng.uniform(0.1, 0.9);
        uint64_t choice = rng.below(10);
        bool empty = rng.coin(p.empty) && !(s + 1 == slots && m.num_cells() == 0);
        DisconnectedItem item{"", {}, static_cast<int64_t>(m.num_cells()), 0};
        item.slot.extend(slot.lo), item.slot.extend(slot.lo + slot.size);
        Part part;
        if (spheres_left > 0 && slot.exact_for(sphere)) {
            part = sphere, item.kind = "sphere", --spheres_left;
        } else if (empty) {
            continue;
        } else if (choice < 3) {
            part = random_tet(rng), item.kind = "tet";
        } else if (choice < 5) {
            part = zoo_cell(rng, item.kind);
        } else if (choice < 7) {
            GridMaps maps;
            maps.place = [&](const Vec3& u) { return slot.place(u); };
            maps.scalar = [&](const Vec3& u) { return base + 0.1 * (u.x - 0.5); };
            int n = static_cast<int>(rng.range(1, 3));
            RectGrid g;
            for (int t = 0; t <= n; ++t) {
                double c = 0.125 + 0.75 * t / n;
                g.x.push_back(c), g.y.push_back(c), g.z.push_back(c);
            }
            append_grid(m, g, GridCell::tet, maps);
            item.kind = "cluster";
        } else {
            part = touching_pair(rng, static_cast<int>(rng.below(7)), item.kind);
        }
        if (item.kind != "cluster") append_part(m, part, slot, base);
        item.cells = static_cast<int64_t>(m.num_cells()) - item.first_cell;
        if (items) items->push_back(item);
    }
    if (spheres_left > 0)
        throw UsageError(std::string(kName) + ": parameter spheres: only " +
                         std::to_string(p.spheres - spheres_left) +
                         " slots can hold a sphere exactly (narrow the scales or add slots)");
    finish_mesh(m, kName, p.seed, "generated: a level per component plus a small gradient");
    return m;
}

FamilyInfo disconnected_family() {
    FamilyInfo f{kName,
                 "many components at scales 1e-3 .. 1e3, some touching at a vertex or an edge",
                 "A slots^3 rectilinear grid of slots with sides that are powers of two between "
                 "min-scale and max-scale, each holding one component inside the middle of its "
                 "slot (or nothing, with probability empty): a scattered tetrahedron, a cluster "
                 "(a Kuhn-split block of up to 3^3 boxes), a single hexahedron, wedge or pyramid, "
                 "a zoo sphere (in `spheres` slots), or a touching pair of tetrahedra meeting at "
                 "a shared vertex, at coincident but distinct vertices, along a shared edge or "
                 "coincident edges, with a vertex or an edge inside the other's face, or with "
                 "crossing edges, sharing no face. Coordinates are exact dyadic values. The "
                 "scalar is a level per component plus a small gradient, in [0.05, 0.95].",
                 "the slot sides, what each slot holds, every shape and the scalars",
                 disconnected_specs(),
                 &make_from_values};
    f.truth = &disconnected_truth;
    f.truth_doc = "acyclic from every view when spheres = 0 (components in a binary space "
                  "partition), unknown otherwise";
    return f;
}

} // namespace vo::families
