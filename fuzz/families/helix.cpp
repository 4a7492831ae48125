#include "families/helix.h"

#include "core/error.h"
#include "families/build.h"
#include "families/detmath.h"
#include "families/rng.h"
#include "predicates/predicates.h"

#include <cmath>

namespace vo::families {

namespace {

constexpr const char* kName = "helix";
constexpr double kBlend = 0.5; // cross-section: halfway between a square and a disk

std::vector<ParamSpec> helix_specs() {
    using T = ParamType;
    return {
        {"cells",
         T::integer,
         "100000",
         "target cell count (sets ring and segments when they are 0)",
         12,
         1e9,
         false,
         {}},
        {"ring",
         T::integer,
         "0",
         "cross-section quads per side (0: near-cubic cells)",
         0,
         64,
         false,
         {}},
        {"segments",
         T::integer,
         "0",
         "hexahedra per turn along each tube (0: from cells)",
         0,
         1e6,
         false,
         {}},
        {"turns", T::real, "3", "turns of each helix", 0, 1000, true, {}},
        {"inner-radius", T::real, "2", "helix radius of the inner (green) tube", 0, 1e6, true, {}},
        {"outer-radius", T::real, "3.5", "helix radius of the outer (pink) tube", 0, 1e6, true, {}},
        {"tube-radius",
         T::real,
         "0.5",
         "half the side of the tube cross-section",
         0,
         1e6,
         true,
         {}},
        {"pitch", T::real, "2.5", "rise per turn", 0, 1e6, true, {}},
    };
}

ParamValues to_values(const HelixParams& p) {
    ParamValues v;
    v.set_integer("cells", p.cells), v.set_integer("ring", p.ring);
    v.set_integer("segments", p.segments);
    v.set_real("turns", p.turns), v.set_real("inner-radius", p.inner_radius);
    v.set_real("outer-radius", p.outer_radius), v.set_real("tube-radius", p.tube_radius);
    v.set_real("pitch", p.pitch);
    return v;
}

HelixParams from_values(const ParamValues& v, uint64_t seed) {
    HelixParams p;
    p.cells = v.integer("cells");
    p.ring = static_cast<int>(v.integer("ring"));
    p.segments = static_cast<int>(v.integer("segments"));
    p.turns = v.real("turns"), p.inner_radius = v.real("inner-radius");
    p.outer_radius = v.real("outer-radius"), p.tube_radius = v.real("tube-radius");
    p.pitch = v.real("pitch");
    p.seed = seed;
    return p;
}

[[noreturn]] void fail(const std::string& what) {
    throw UsageError(std::string(kName) + ": " + what);
}

std::string num(double v) {
    return format_number(v);
}

// The smallest ring with near-cubic cells for the target: 6 k^3 turns L / (2 r) >= cells / 2,
// with L the length of one turn of the mean helix.
int auto_ring(const HelixParams& p) {
    double mean_r = 0.5 * (p.inner_radius + p.outer_radius);
    double turn_length = std::sqrt(4 * kPi * kPi * mean_r * mean_r + p.pitch * p.pitch);
    double per_k3 = 6 * p.turns * turn_length / (2 * p.tube_radius);
    int k = 1;
    while (k < 64 && per_k3 * k * k * k < 0.5 * static_cast<double>(p.cells)) ++k;
    return k;
}

void check_geometry(const HelixParams& p, int segments) {
    double S = segments;
    if (p.tube_radius >= p.inner_radius)
        fail("tube-radius " + num(p.tube_radius) + " must be less than inner-radius " +
             num(p.inner_radius));
    if (!(p.inner_radius + p.tube_radius < (p.outer_radius - p.tube_radius) * det_cos(kPi / S)))
        fail("the tubes could touch: need inner-radius + tube-radius < (outer-radius - "
             "tube-radius) cos(pi / segments), but " +
             num(p.inner_radius) + " + " + num(p.tube_radius) + " >= (" + num(p.outer_radius) +
             " - " + num(p.tube_radius) + ") cos(pi / " + std::to_string(segments) + ")");
    if (!(p.pitch * (1 - 1 / S) > 2 * p.tube_radius))
        fail("successive turns could touch: need pitch (1 - 1 / segments) > 2 tube-radius, but "
             "pitch = " +
             num(p.pitch) + ", tube-radius = " + num(p.tube_radius) +
             ", segments = " + std::to_string(segments));
}

struct TubeFrame {
    double radius, phase; // helix radius and angle offset
    double scalar_lo;     // the tube's scalar range [lo, lo + 0.4]
};

void add_tube_points(const HelixParams& p, const HelixLayout& l, const TubeFrame& t, double w,
                     double phi, Mesh& m) {
    const int k = l.ring;
    const double S = l.segments_per_turn;
    const double z0 = -0.5 * p.pitch * static_cast<double>(l.segments_total) / S;
    for (int64_t s = 0; s <= l.segments_total; ++s) {
        double theta = 2 * kPi * static_cast<double>(s) / S;
        double sn, cs;
        det_sincos(theta + t.phase, sn, cs);
        double z = z0 + p.pitch * static_cast<double>(s) / S;
        double wave = 0.25 * det_sin(w * theta + phi);
        for (int j = 0; j <= k; ++j) {     // radial
            for (int i = 0; i <= k; ++i) { // vertical (fastest)
                double ur = -1 + 2.0 * j / k, uz = -1 + 2.0 * i / k;
                double xr = (1 - kBlend) * ur + kBlend * ur * std::sqrt(1 - 0.5 * uz * uz);
                double xz = (1 - kBlend) * uz + kBlend * uz * std::sqrt(1 - 0.5 * ur * ur);
                double rho = t.radius + p.tube_radius * xr;
                m.points.push_back({rho * cs, rho * sn, z + p.tube_radius * xz});
                double f = 0.5 + wave + 0.25 * (1 - (xr * xr + xz * xz));
                m.point_scalars.push_back(t.scalar_lo + 0.4 * f);
            }
        }
    }
}

void add_tube_cells(const HelixLayout& l, int32_t first_point, Mesh& m) {
    const int32_t row = l.ring + 1, section = row * row;
    int32_t corner[8];
    for (int64_t s = 0; s < l.segments_total; ++s) {
        int32_t base = first_point + static_cast<int32_t>(s) * section;
        for (int j = 0; j < l.ring; ++j) {
            for (int i = 0; i < l.ring; ++i) {
                // Bits: 0 vertical, 1 radial, 2 along the helix: a right-handed frame.
                for (int b = 0; b < 8; ++b)
                    corner[b] =
                        base + ((b >> 2) & 1) * section + (j + ((b >> 1) & 1)) * row + i + (b & 1);
                append_kuhn_tets(m, corner);
            }
        }
    }
}

// Every tetrahedron positively oriented (exact orient3d), else UsageError. The cross-section lies
// in the meridian plane, not across the tube: with a pitch that is steep for the section's size
// (or a thick tube near the axis) consecutive sections are no longer transversal to the tube
// and Kuhn tetrahedra invert (campaign seed 2: ring 2, pitch 827300; Topology then found
// overlapping cells).
void check_orientation(const HelixParams& p, const HelixLayout& l, const Mesh& m) {
    ExactContext ctx;
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
        auto v = m.cell(c);
        const Sign s =
            orient3d(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]], ctx);
        if (s == Sign::positive) continue;
        fail("cell " + std::to_string(c) + (s == Sign::zero ? " is flat" : " is inverted") +
             ": the cross-section (ring " + std::to_string(l.ring) + ", tube-radius " +
             num(p.tube_radius) + ") is not transversal to a tube of pitch " + num(p.pitch) +
             " with " + std::to_string(l.segments_per_turn) +
             " segments per turn; use more segments, a smaller pitch or a thinner tube");
    }
}

Mesh make_from_values(const ParamValues& v, uint64_t seed, const Limits& limits) {
    return make_helix(from_values(v, seed), limits);
}

} // namespace

HelixLayout helix_layout(const HelixParams& p) {
    check_params(kName, helix_specs(), to_values(p));
    HelixLayout l;
    l.ring = p.ring > 0 ? p.ring : auto_ring(p);
    if (p.segments > 0) {
        l.segments_per_turn = p.segments;
    } else {
        double per_turn = static_cast<double>(p.cells) / (12.0 * l.ring * l.ring * p.turns);
        l.segments_per_turn = static_cast<int>(std::fmin(1e6, std::fmax(8, std::round(per_turn))));
    }
    if (l.segments_per_turn < 8)
        fail("segments " + std::to_string(l.segments_per_turn) + " is too coarse (at least 8)");
    l.segments_total =
        std::max<int64_t>(1, static_cast<int64_t>(std::llround(l.segments_per_turn * p.turns)));
    l.cells = 12 * static_cast<int64_t>(l.ring) * l.ring * l.segments_total;
    check_geometry(p, l.segments_per_turn);
    return l;
}

int64_t helix_exterior_triangles(const HelixLayout& l) {
    int64_t k = l.ring;
    return 2 * (8 * k * l.segments_total + 4 * k * k);
}

Mesh make_helix(const HelixParams& p, const Limits& limits) {
    HelixLayout l = helix_layout(p);
    uint64_t per_tube = static_cast<uint64_t>(l.ring + 1) * (l.ring + 1) *
                        static_cast<uint64_t>(l.segments_total + 1);
    uint64_t cells = static_cast<uint64_t>(l.cells);
    check_mesh_size(kName, 2 * per_tube, cells, 4 * cells, limits);
    Mesh m;
    reserve_mesh(m, 2 * per_tube, cells, 4 * cells);
    Rng rng(p.seed, 3);
    double w = rng.uniform(0.5, 2), phi = rng.uniform(0, 2 * kPi);
    add_tube_points(p, l, {p.inner_radius, 0, 0.0}, w, phi, m);
    add_tube_points(p, l, {p.outer_radius, kPi, 0.6}, w, phi, m);
    add_tube_cells(l, 0, m);
    add_tube_cells(l, static_cast<int32_t>(per_tube), m);
    VO_CHECK(m.num_cells() == cells);
    check_orientation(p, l, m);
    finish_mesh(m, kName, p.seed, "generated: inner tube in [0, 0.4], outer tube in [0.6, 1]");
    return m;
}

FamilyInfo helix_family() {
    return {kName,
            "two intertwined helical tubes, green inner and pink outer (paper Fig. 8)",
            "Two coaxial helical tubes about the z axis with the same pitch and turns: an inner "
            "tube (helix radius inner-radius, scalar in [0, 0.4], green in the paper's Fig. 8) "
            "and an outer tube (outer-radius, half a turn out of phase, scalar in [0.6, 1], "
            "pink). Two disjoint, nonconvex, intertwined components: the classic case where a "
            "centroid sort (MPVONC) fails. Each tube sweeps a rounded-square cross-section of "
            "ring x ring quads in the meridian plane along its helix; consecutive sections bound "
            "hexahedra split into six tetrahedra each (conforming, all positively oriented). "
            "Cells: 12 ring^2 round(segments turns); exterior triangles per tube: "
            "8 ring segments_total + 4 ring^2.",
            "the phase and frequency of the scalar field along the tubes",
            helix_specs(),
            &make_from_values};
}

} // namespace vo::families
