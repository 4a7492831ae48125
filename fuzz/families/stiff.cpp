#include "families/stiff.h"

#include "core/error.h"
#include "families/build.h"
#include "families/detmath.h"
#include "families/exact_ops.h"
#include "families/grid.h"
#include "families/rng.h"
#include "families/views.h"
#include "predicates/predicates.h"

#include <cmath>

namespace vo::families {

namespace {

constexpr const char* kName = "stiff";
using Shape = StiffParams::Shape;

std::vector<ParamSpec> stiff_specs() {
    using T = ParamType;
    return {
        {"shape",
         T::choice,
         "sliver",
         "grid (thin boxes: flat, needle, tiny tets), sliver, coplanar (faces ulps apart) or tiny "
         "(cells covering no pixel centre)",
         0,
         0,
         false,
         {"grid", "sliver", "coplanar", "tiny"}},
        {"count", T::integer, "4", "slivers, coplanar pairs or tiny cells", 1, 64, false, {}},
        {"n", T::integer, "4", "grid: boxes per axis", 2, 16, false, {}},
        {"thin",
         T::real,
         "1e-06",
         "grid: the thin box side (rounded to a power of two)",
         1e-12,
         0.5,
         false,
         {}},
        {"angle",
         T::real,
         "0.001",
         "sliver: smallest dihedral angle in degrees",
         1e-4,
         10,
         false,
         {}},
        {"ulps",
         T::integer,
         "1",
         "coplanar: distance of the near-coplanar faces in ulps of 1",
         0,
         64,
         false,
         {}},
        {"pixel",
         T::real,
         "0.0625",
         "tiny: pixel size of the lattice view (rounded to a power of two)",
         1e-6,
         1,
         false,
         {}},
        {"scale",
         T::real,
         "1",
         "scale of all coordinates (rounded to a power of two)",
         1e-9,
         1e9,
         false,
         {}},
        {"ox", T::real, "0", "offset x (must keep every coordinate exact)", -1e9, 1e9, false, {}},
        {"oy", T::real, "0", "offset y (must keep every coordinate exact)", -1e9, 1e9, false, {}},
        {"oz", T::real, "0", "offset z (must keep every coordinate exact)", -1e9, 1e9, false, {}},
    };
}

const char* shape_text(Shape s) {
    return s == Shape::grid       ? "grid"
           : s == Shape::sliver   ? "sliver"
           : s == Shape::coplanar ? "coplanar"
                                  : "tiny";
}

ParamValues to_values(const StiffParams& p) {
    ParamValues v;
    v.set_choice("shape", shape_text(p.shape));
    v.set_integer("count", p.count), v.set_integer("n", p.n), v.set_integer("ulps", p.ulps);
    v.set_real("thin", p.thin), v.set_real("angle", p.angle), v.set_real("pixel", p.pixel);
    v.set_real("scale", p.scale);
    v.set_real("ox", p.ox), v.set_real("oy", p.oy), v.set_real("oz", p.oz);
    return v;
}

StiffParams from_values(const ParamValues& v, uint64_t seed) {
    StiffParams p;
    const std::string& s = v.choice("shape");
    p.shape = s == "grid"       ? Shape::grid
              : s == "sliver"   ? Shape::sliver
              : s == "coplanar" ? Shape::coplanar
                                : Shape::tiny;
    p.count = static_cast<int>(v.integer("count"));
    p.n = static_cast<int>(v.integer("n"));
    p.ulps = static_cast<int>(v.integer("ulps"));
    p.thin = v.real("thin"), p.angle = v.real("angle"), p.pixel = v.real("pixel");
    p.scale = v.real("scale");
    p.ox = v.real("ox"), p.oy = v.real("oy"), p.oz = v.real("oz");
    p.seed = seed;
    return p;
}

void fix_orientation(Mesh& m, std::size_t first_cell) {
    ExactContext ctx;
    for (std::size_t c = first_cell; c < m.num_cells(); ++c) {
        int32_t* v = m.connectivity.data() + m.offsets[c];
        if (orient3d(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]], ctx) ==
            Sign::negative)
            std::swap(v[2], v[3]);
    }
}

void make_grid_shape(const StiffParams& p, Rng& rng, Mesh& m, StiffLayout& l) {
    l.part_first_cell.push_back(0);
    const double thin = nearest_power_of_two(p.thin);
    RectGrid g;
    for (std::vector<double>* axis : {&g.x, &g.y, &g.z}) {
        std::vector<bool> is_thin(static_cast<std::size_t>(p.n));
        for (int i = 0; i < p.n; ++i) is_thin[i] = rng.coin(0.5);
        // Each axis has both sizes: one forced thin box, one forced wide box elsewhere.
        uint64_t n = static_cast<uint64_t>(p.n), t = rng.below(n);
        is_thin[t] = true;
        is_thin[(t + 1 + rng.below(n - 1)) % n] = false;
        axis->push_back(0);
        for (int i = 0; i < p.n; ++i) axis->push_back(axis->back() + (is_thin[i] ? thin : 1.0));
    }
    GridMaps maps;
    maps.scalar = [](const Vec3& u) { return 0.1 + 0.8 * (u.x + u.y + u.z) / 3; };
    append_grid(m, g, GridCell::tet, maps);
}

// A random signed permutation of the axes.
struct AxisMap {
    int perm[3];
    double sign[3];
    Vec3 operator()(const Vec3& q) const {
        return {sign[0] * q[perm[0]], sign[1] * q[perm[1]], sign[2] * q[perm[2]]};
    }
};
AxisMap random_axis_map(Rng& rng) {
    static constexpr int kPerms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                         {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    AxisMap a{};
    const int* pm = kPerms[rng.below(6)];
    for (int i = 0; i < 3; ++i) a.perm[i] = pm[i], a.sign[i] = rng.coin(0.5) ? 1.0 : -1.0;
    return a;
}

void make_sliver_shape(const StiffParams& p, Rng& rng, Mesh& m, StiffLayout& l) {
    const double h = sliver_height(p.angle);
    // Each bipyramid's box starts 1 beyond the previous one's along x, so that the planes
    // between them separate them (campaign seed 3: with fixed slots 3 apart, an axis map that
    // puts the local z (extent up to h + 4) on x made neighbours overlap). Every coordinate is a
    // multiple of 2^-32 below 2^20: the sums are exact.
    double cursor = 0;
    for (int k = 0; k < p.count; ++k) {
        const double lo = 1 + 0.25 * static_cast<double>(rng.range(0, 4)); // L in [1, 2]
        const double hi = 1 + 0.25 * static_cast<double>(rng.range(0, 4));
        const Vec3 local[6] = {{0, 0, 0}, {1, 1, 0},       {1, 0, h},
                               {0, 1, h}, {0.5, 0.5, -lo}, {0.5, 0.5, h + hi}};
        AxisMap map = random_axis_map(rng);
        Bounds3 box;
        for (const Vec3& q : local) box.extend(map(q));
        const Vec3 slot{cursor, 0, 0};
        cursor += box.hi.x - box.lo.x + 1;
        const int32_t base = static_cast<int32_t>(m.points.size());
        for (int i = 0; i < 6; ++i)
            push_point(m, map(local[i]) - box.lo + slot, i < 4 ? 0.2 + 0.6 * (i % 2) : 0.5);
        const std::size_t first = m.num_cells();
        l.part_first_cell.push_back(static_cast<int64_t>(first));
        const int a = base, b = base + 1, c = base + 2, d = base + 3, e = base + 4, f = base + 5;
        push_tet(m, a, b, c, d);                          // the sliver
        push_tet(m, e, a, b, c), push_tet(m, e, a, b, d); // caps on its faces through ab
        push_tet(m, f, c, d, a), push_tet(m, f, c, d, b); // and through cd
        fix_orientation(m, first);
    }
}

// Pair k in the slot y in [2k, 2k + 1]: two blocks sheared by z += s x.
void make_coplanar_shape(const StiffParams& p, Rng& rng, Mesh& m, StiffLayout& l) {
    const double delta = std::ldexp(static_cast<double>(p.ulps), -52);
    for (int k = 0; k < p.count; ++k) {
        int kexp = static_cast<int>(rng.range(1, 30));
        double s = kexp == 30 ? 0.0 : std::ldexp(1.0, -kexp);
        l.shears.push_back(s);
        const double y0 = 2.0 * k;
        for (int block = 0; block < 2; ++block) {
            l.part_first_cell.push_back(static_cast<int64_t>(m.num_cells()));
            int n = 1 << rng.range(0, 2);
            RectGrid g;
            for (int i = 0; i <= n; ++i) g.x.push_back(double(i) / n), g.y.push_back(double(i) / n);
            g.z = block == 0 ? std::vector<double>{0, 0.5, 1}
                             : std::vector<double>{1 + delta, 1.5, 2};
            GridMaps maps;
            maps.place = [&](const Vec3& q) {
                VO_CHECK(sum_is_exact(q.z, s * q.x) && sum_is_exact(q.y, y0));
                return Vec3{q.x, q.y + y0, q.z + s * q.x};
            };
            maps.scalar = [block](const Vec3& u) { return 0.2 + 0.5 * block + 0.2 * u.x; };
            append_grid(m, g, GridCell::tet, maps);
        }
    }
}

void make_tiny_shape(const StiffParams& p, Rng& rng, Mesh& m, StiffLayout& l) {
    const double px = nearest_power_of_two(p.pixel);
    ExactContext ctx;
    for (int t = 0; t < p.count; ++t) {
        const double i = t % 8, j = t / 8;
        const bool right = rng.coin(0.5), up = rng.coin(0.5);
        auto coord = [&](bool flip) {
            double u = static_cast<double>(rng.range(4, 24)) / 64; // [1/16, 3/8]
            return flip ? 1 - u : u;
        };
        Vec3 q[4];
        do {
            for (Vec3& v : q)
                v = {(i + coord(right)) * px, (j + coord(up)) * px,
                     static_cast<double>(rng.range(0, 16)) / 64 * px};
        } while (orient3d(q[0], q[1], q[2], q[3], ctx) == Sign::zero);
        const int32_t base = static_cast<int32_t>(m.points.size());
        for (const Vec3& v : q) push_point(m, v, 0.9);
        const std::size_t first = m.num_cells();
        l.part_first_cell.push_back(static_cast<int64_t>(first));
        push_tet(m, base, base + 1, base + 2, base + 3);
        fix_orientation(m, first);
    }
    l.part_first_cell.push_back(static_cast<int64_t>(m.num_cells()));
    RectGrid g; // ordinary cells, 2 pixels wide, left of the plane x = -pixel
    for (int i = 0; i <= 4; ++i) g.x.push_back((2.0 * i - 10) * px), g.y.push_back(2.0 * i * px);
    g.z = {0, 2 * px};
    GridMaps maps;
    maps.scalar = [](const Vec3& u) { return 0.1 + 0.5 * u.y; };
    append_grid(m, g, GridCell::tet, maps);
}

// Scales by a power of two and offsets, exactly, or refuses.
void transform(const StiffParams& p, Mesh& m) {
    const double s = nearest_power_of_two(p.scale);
    const Vec3 o{p.ox, p.oy, p.oz};
    for (Vec3& q : m.points) {
        Vec3 r = q * s;
        if (!(r / s == q) || !sum_is_exact(r, o))
            throw UsageError(std::string(kName) + ": scale " + format_number(s) + " and offset (" +
                             format_number(p.ox) + ", " + format_number(p.oy) + ", " +
                             format_number(p.oz) + ") would round the coordinate (" +
                             format_number(q.x) + ", " + format_number(q.y) + ", " +
                             format_number(q.z) + "); use a larger scale or a smaller offset");
        q = r + o;
    }
}

Mesh make_from_values(const ParamValues& v, uint64_t seed, const Limits& limits) {
    return make_stiff(from_values(v, seed), limits);
}

GroundTruth stiff_truth(const ParamValues& v, uint64_t seed, const Mesh&) {
    StiffParams p = from_values(v, seed);
    GroundTruth t;
    t.kind = Acyclicity::acyclic;
    switch (p.shape) {
    case Shape::grid:
        t.reason = "a rectilinear grid (Kuhn tetrahedra refine its boxes)";
        break;
    case Shape::sliver:
        t.reason = "bipyramids in slots along x (a binary space partition), each a Delaunay "
                   "tetrahedralization of its six points";
        break;
    case Shape::coplanar:
        t.reason = "sheared rectilinear blocks (affine images of grids) separated by the planes "
                   "y = 2k + 1.5 and by their near-coplanar faces' planes";
        break;
    case Shape::tiny:
        t.reason = "each tiny cell in its own pixel square (a rectilinear partition), the block "
                   "beyond the plane x = -pixel";
        try {
            t.notable_views.push_back(
                {"tiny-cells-between-centres",
                 "cells 0.." + std::to_string(p.count - 1) +
                     " lie strictly inside quadrants of pixel squares away from the pixel "
                     "centres: none covers a pixel centre",
                 stiff_tiny_view(p)});
        } catch (const UsageError&) {
        }
        break;
    }
    return t;
}

} // namespace

double sliver_height(double angle_deg) {
    double s, c;
    det_sincos(angle_deg * kPi / 180, s, c);
    double t = s / c; // tan(angle) = 2 h sqrt(1 + h^2): h^2 = (sqrt(1 + t^2) - 1) / 2
    double h = t / std::sqrt(2 * (1 + std::sqrt(1 + t * t)));
    return std::ldexp(std::nearbyint(std::ldexp(h, 32)), -32);
}

double sliver_angle_deg(double h) {
    return std::atan(2 * h * std::sqrt(1 + h * h)) * 180 / kPi;
}

View stiff_tiny_view(const StiffParams& p) {
    const double px = nearest_power_of_two(p.pixel) * nearest_power_of_two(p.scale);
    if (std::fmod(p.ox, px) != 0 || std::fmod(p.oy, px) != 0)
        throw UsageError(std::string(kName) + ": offsets are not multiples of the pixel");
    Mesh m = make_stiff(p);
    return lattice_view(m.bounds(), 2, -1, px, 0.5);
}

Mesh make_stiff(const StiffParams& p, const Limits& limits, StiffLayout* layout) {
    check_params(kName, stiff_specs(), to_values(p));
    uint64_t cells = p.shape == Shape::grid       ? 6ull * p.n * p.n * p.n
                     : p.shape == Shape::coplanar ? 2ull * 6 * 16 * 2 * p.count
                                                  : 5ull * p.count + 96;
    check_mesh_size(kName, 4 * cells, cells, 4 * cells, limits);
    Rng rng(p.seed, 50);
    Mesh m;
    StiffLayout l;
    switch (p.shape) {
    case Shape::grid:
        make_grid_shape(p, rng, m, l);
        break;
    case Shape::sliver:
        make_sliver_shape(p, rng, m, l);
        break;
    case Shape::coplanar:
        make_coplanar_shape(p, rng, m, l);
        break;
    case Shape::tiny:
        make_tiny_shape(p, rng, m, l);
        break;
    }
    l.part_first_cell.push_back(static_cast<int64_t>(m.num_cells()));
    if (layout) *layout = l;
    transform(p, m);
    finish_mesh(m, kName, p.seed, "generated: simple functions of the position per part");
    return m;
}

FamilyInfo stiff_family() {
    FamilyInfo f{
        kName,
        "slivers, needles, scales 1e-9 .. 1e9, offsets, faces 1 ulp apart, sub-pixel cells",
        "Numerically stiff meshes, all acyclic by construction and exact. shape=grid: a "
        "rectilinear n^3 grid whose box sides are 1 or thin, six Kuhn tetrahedra per box "
        "(flat tetrahedra, needles, tiny cells). shape=sliver: count bipyramids of five "
        "tetrahedra around a sliver whose four small dihedral angles equal angle "
        "(degrees, down to 1e-4), in Delaunay position, each under a random signed axis "
        "permutation. shape=coplanar: count pairs of sheared grid blocks whose facing "
        "faces lie in parallel planes ulps ulps of 1 apart (0: coincident, unshared), "
        "triangulated differently. shape=tiny: count tetrahedra inside quadrants of the "
        "pixel squares of an orthographic lattice view (views.h), covering no pixel "
        "centre, next to a block of ordinary cells. Then every coordinate is scaled by "
        "scale (a power of two) and offset by (ox, oy, oz), exactly: parameters that "
        "would round a coordinate are refused.",
        "the grid's thin layers, the slivers' apexes and orientations, the coplanar "
        "shears and triangulations, the tiny cells' shapes and quadrants",
        stiff_specs(),
        &make_from_values};
    f.truth = &stiff_truth;
    f.truth_doc = "acyclic from every view; shape=tiny adds the lattice view whose pixel centres "
                  "the tiny cells miss";
    return f;
}

} // namespace vo::families
