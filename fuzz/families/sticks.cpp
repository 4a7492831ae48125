#include "families/sticks.h"

#include "families/build.h"
#include "families/detmath.h"
#include "families/rng.h"

#include <cmath>

namespace vo::families {

namespace {

constexpr const char* kName = "sticks";
constexpr double kEdge = 4;      // edge length of the polygon
constexpr double kExtend = 0.25; // each stick runs a quarter edge beyond both corners
constexpr double kRise = 2.5;    // height gained from one corner to the next

std::vector<ParamSpec> sticks_specs() {
    using T = ParamType;
    return {
        {"count", T::integer, "3", "number of sticks around the ring", 3, 12, false, {}},
        {"cell", T::choice, "hex", "cell type of the sticks", 0, 0, false, {"hex", "tet"}},
        {"thickness", T::real, "0.25", "vertical size of a stick", 0.001, 1, false, {}},
        {"width", T::real, "0.5", "horizontal size of a stick", 0.001, 1, false, {}},
    };
}

ParamValues to_values(const SticksParams& p) {
    ParamValues v;
    v.set_integer("count", p.count);
    v.set_choice("cell", p.hex ? "hex" : "tet");
    v.set_real("thickness", p.thickness), v.set_real("width", p.width);
    return v;
}

SticksParams from_values(const ParamValues& v, uint64_t seed) {
    SticksParams p;
    p.count = static_cast<int>(v.integer("count"));
    p.hex = v.choice("cell") == "hex";
    p.thickness = v.real("thickness"), p.width = v.real("width");
    p.seed = seed;
    return p;
}

// Rounds to a multiple of 2^-20: every coordinate below is such a multiple of magnitude < 2^6,
// so the sums forming the corners are exact and the parallelepipeds exactly planar.
double dyadic(double x) {
    return std::nearbyint(x * 0x1.0p20) * 0x1.0p-20;
}
Vec3 dyadic(Vec3 v) {
    return {dyadic(v.x), dyadic(v.y), dyadic(v.z)};
}

// Stick i: from `start` to `end` (end - start = axis), `w` horizontal across, `t` vertical.
struct Stick {
    Vec3 start, axis, w, t;
    Vec3 next_corner; // the polygon corner shared with stick i + 1
};

Stick make_stick(const SticksParams& p, int i) {
    double phase = Rng(p.seed, 4).uniform(0, 2 * kPi / p.count);
    double circum = kEdge / (2 * det_sin(kPi / p.count));
    auto corner = [&](int k) {
        double s, c;
        det_sincos(phase + 2 * kPi * (k % p.count) / p.count, s, c);
        return dyadic(Vec3{circum * c, circum * s, 0});
    };
    Vec3 a = corner(i), b = corner(i + 1), d = b - a; // exact differences
    Stick st;
    st.start = a - kExtend * d + Vec3{0, 0, -0.5 * kRise - kExtend * kRise};
    st.axis = (1 + 2 * kExtend) * d + Vec3{0, 0, (1 + 2 * kExtend) * kRise};
    st.w = dyadic(Vec3{-d.y, d.x, 0} * (p.width / length(d)));
    st.t = Vec3{0, 0, dyadic(p.thickness)};
    st.next_corner = b;
    return st;
}

int32_t add_point(Mesh& m, Vec3 q, double scalar) {
    m.points.push_back(q);
    m.point_scalars.push_back(scalar);
    return static_cast<int32_t>(m.points.size() - 1);
}

// (axis, w, t) is right-handed: hexahedron 0..3 at the bottom (0 + axis, + w), 4..7 = + t.
void add_hex(Mesh& m, const Stick& s, double lo, double hi) {
    Vec3 o = s.start - 0.5 * s.w - 0.5 * s.t;
    int32_t ids[8];
    const Vec3 bottom[4] = {o, o + s.axis, o + s.axis + s.w, o + s.w};
    for (int k = 0; k < 4; ++k) {
        double f = (k == 1 || k == 2) ? hi : lo;
        ids[k] = add_point(m, bottom[k], f);
        ids[k + 4] = add_point(m, bottom[k] + s.t, f);
    }
    push_cell(m, CellType::hexahedron, ids, 8);
}

// A horizontal edge across the start and a vertical edge across the end; det(w, axis, t) < 0,
// so the end's vertices come top first.
void add_tet(Mesh& m, const Stick& s, double lo, double hi) {
    Vec3 end = s.start + s.axis;
    int32_t a = add_point(m, s.start - 0.5 * s.w, lo), b = add_point(m, s.start + 0.5 * s.w, lo);
    int32_t c = add_point(m, end + 0.5 * s.t, hi), d = add_point(m, end - 0.5 * s.t, hi);
    push_tet(m, a, b, c, d);
}

Mesh make_from_values(const ParamValues& v, uint64_t seed, const Limits& limits) {
    return make_sticks(from_values(v, seed), limits);
}

} // namespace

Mesh make_sticks(const SticksParams& p, const Limits& limits) {
    check_params(kName, sticks_specs(), to_values(p));
    int nv = p.hex ? 8 : 4;
    uint64_t n = static_cast<uint64_t>(p.count);
    check_mesh_size(kName, n * nv, n, n * nv, limits);
    Mesh m;
    reserve_mesh(m, n * nv, n, n * nv);
    for (int i = 0; i < p.count; ++i) {
        Stick s = make_stick(p, i);
        double lo = double(i) / p.count, hi = (i + 0.5) / p.count;
        if (p.hex)
            add_hex(m, s, lo, hi);
        else
            add_tet(m, s, lo, hi);
    }
    finish_mesh(m, kName, p.seed, "generated: stick index / count, rising along each stick");
    return m;
}

std::vector<Vec3> sticks_cyclic_view_dirs() {
    return {{0, 0, -1}, {0, 0, 1}};
}

std::vector<StickCrossing> sticks_crossings(const SticksParams& p) {
    check_params(kName, sticks_specs(), to_values(p));
    std::vector<StickCrossing> out;
    for (int i = 0; i < p.count; ++i) {
        // Above the corner between stick i and i + 1, 5/6 along stick i and 1/6 along stick
        // i + 1, their axes pass at heights +rise/2 and -rise/2, the centres of their
        // cross-sections (a tetrahedron's spans 1/6 of its start edge and 5/6 of its end edge
        // there, or the reverse).
        Vec3 c = make_stick(p, i).next_corner;
        Vec3 upper{c.x, c.y, 0.5 * kRise}, lower{c.x, c.y, -0.5 * kRise};
        out.push_back({i, (i + 1) % p.count, upper, lower});
    }
    return out;
}

FamilyInfo sticks_family() {
    return {kName,
            "three or more long cells overlapping cyclically: the smallest visibility cycle",
            "count sticks (one hexahedron or tetrahedron each) along the extended edges of a "
            "regular count-gon in the plane z = 0, each rising by 2.5 from one corner to the "
            "next, so that at each corner the high end of stick i passes above the low start of "
            "stick i + 1 (mod count). Seen from above (orthographic along -z) or below (along +z)"
            " every stick occludes the next one around the ring: a visibility cycle by "
            "construction, which no order resolves. Sticks are disjoint; coordinates are dyadic "
            "(hexahedra are exact parallelepipeds). All cells are positively oriented; the "
            "scalar rises along each stick and with its index.",
            "the rotation of the ring about z",
            sticks_specs(),
            &make_from_values};
}

} // namespace vo::families
