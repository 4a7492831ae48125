#include "families/pixelgaps.h"

#include "core/error.h"
#include "families/build.h"
#include "families/detmath.h"
#include "families/rng.h"

#include <cmath>

namespace vo::families {

namespace {

constexpr const char* kName = "pixelgaps";
constexpr int kUnitBits = 28; // lattice units per cell in [2^28, 2^29)
constexpr int kMaxGapCells = 16;

std::vector<ParamSpec> pixelgaps_specs() {
    using T = ParamType;
    return {
        {"nx", T::integer, "6", "boxes across the first in-slab axis", 1, 256, false, {}},
        {"ny", T::integer, "6", "boxes across the second in-slab axis", 1, 256, false, {}},
        {"layers", T::integer, "2", "box layers per slab", 1, 64, false, {}},
        {"slabs", T::integer, "4", "number of slabs", 2, 64, false, {}},
        {"gap",
         T::real,
         "0.01",
         "gap between slabs in world units (0 touches; see views.h framed_pixel_size for a "
         "pixel's world size; at most 16 cells)",
         0,
         1e9,
         false,
         {}},
        {"cell", T::real, "1", "edge length of a box in world units", 1e-9, 1e9, false, {}},
        {"orient",
         T::choice,
         "random",
         "random (exact rotation from the seed) or axis",
         0,
         0,
         false,
         {"random", "axis"}},
        {"cell-type",
         T::choice,
         "tet",
         "tet (six Kuhn tetrahedra per box) or hex",
         0,
         0,
         false,
         {"tet", "hex"}},
    };
}

ParamValues to_values(const PixelGapsParams& p) {
    ParamValues v;
    v.set_integer("nx", p.nx), v.set_integer("ny", p.ny);
    v.set_integer("layers", p.layers), v.set_integer("slabs", p.slabs);
    v.set_real("gap", p.gap), v.set_real("cell", p.cell);
    v.set_choice("orient", p.random_orientation ? "random" : "axis");
    v.set_choice("cell-type", p.cell_type == GridCell::tet ? "tet" : "hex");
    return v;
}

PixelGapsParams from_values(const ParamValues& v, uint64_t seed) {
    PixelGapsParams p;
    p.nx = static_cast<int>(v.integer("nx")), p.ny = static_cast<int>(v.integer("ny"));
    p.layers = static_cast<int>(v.integer("layers"));
    p.slabs = static_cast<int>(v.integer("slabs"));
    p.gap = v.real("gap"), p.cell = v.real("cell");
    p.random_orientation = v.choice("orient") == "random";
    p.cell_type = v.choice("cell-type") == "tet" ? GridCell::tet : GridCell::hex;
    p.seed = seed;
    return p;
}

std::array<int64_t, 4> random_quaternion(uint64_t seed) {
    Rng rng(seed, 30);
    for (;;) {
        std::array<int64_t, 4> q;
        for (int64_t& c : q) c = rng.range(-12, 12);
        if (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] >= 3) return q;
    }
}

void set_matrix(PixelGapsLayout& l) {
    auto [w, x, y, z] = l.quaternion;
    l.norm = w * w + x * x + y * y + z * z;
    int64_t m[3][3] = {{w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
                       {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
                       {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) l.matrix[i][j] = m[i][j];
    double n = static_cast<double>(l.norm);
    l.normal = {m[0][2] / n, m[1][2] / n, m[2][2] / n};
}

void fail(const std::string& what) {
    throw UsageError(std::string(kName) + ": " + what);
}

Mesh make_from_values(const ParamValues& v, uint64_t seed, const Limits& limits) {
    return make_pixelgaps(from_values(v, seed), limits);
}

GroundTruth pixelgaps_truth(const ParamValues&, uint64_t, const Mesh&) {
    return {Acyclicity::acyclic,
            "an exactly rotated rectilinear grid cut into parallel slabs: the grid and slab "
            "planes are a binary space partition ordering the boxes from every viewpoint",
            {},
            {},
            {}};
}

} // namespace

PixelGapsLayout pixelgaps_layout(const PixelGapsParams& p) {
    check_params(kName, pixelgaps_specs(), to_values(p));
    PixelGapsLayout l;
    if (p.random_orientation) l.quaternion = random_quaternion(p.seed);
    set_matrix(l);
    // unit = norm 2^e with cell / unit in [2^28, 2^29).
    double n = static_cast<double>(l.norm);
    int e = 0;
    std::frexp(p.cell / n, &e); // cell / n = m 2^e, m in [0.5, 1)
    l.exponent = e - 1 - kUnitBits;
    double unit = std::ldexp(n, l.exponent);
    l.unit_cells = static_cast<int64_t>(std::nearbyint(p.cell / unit));
    l.unit_gap = static_cast<int64_t>(std::nearbyint(p.gap / unit));
    l.cell = static_cast<double>(l.unit_cells) * unit;
    l.gap = static_cast<double>(l.unit_gap) * unit;
    if (p.gap > kMaxGapCells * p.cell)
        fail("parameter gap: " + format_number(p.gap) + " is more than 16 cells (cell " +
             format_number(p.cell) + ")");
    if (p.gap > 0 && l.unit_gap == 0)
        fail("parameter gap: " + format_number(p.gap) + " is below the resolution " +
             format_number(unit) + " (cell 2^-28)");
    return l;
}

Mesh make_pixelgaps(const PixelGapsParams& p, const Limits& limits) {
    const PixelGapsLayout l = pixelgaps_layout(p);
    const int nz = p.layers * p.slabs;
    uint64_t boxes = uint64_t(p.nx) * p.ny * nz;
    uint64_t cells = boxes * (p.cell_type == GridCell::tet ? 6 : 1);
    uint64_t points = uint64_t(p.nx + 1) * (p.ny + 1) * (p.layers + 1) * p.slabs;
    check_mesh_size(kName, points, cells, cells * (p.cell_type == GridCell::tet ? 4 : 8), limits);
    // Lattice coordinates relative to an integer centre; |M x| < 2^53 by the parameter ranges.
    const int64_t u = l.unit_cells, g = l.unit_gap;
    const int64_t cx = u * p.nx / 2, cy = u * p.ny / 2, cz = (u * nz + g * (p.slabs - 1)) / 2;
    Rng rng(p.seed, 31);
    double a = rng.uniform(0.5, 2), b = rng.uniform(0.5, 2), c = rng.uniform(1, 3);
    double phase = rng.uniform(0, 2 * kPi);
    Mesh m;
    reserve_mesh(m, points, cells, cells * 4);
    for (int s = 0; s < p.slabs; ++s) {
        RectGrid grid;
        for (int i = 0; i <= p.nx; ++i) grid.x.push_back(static_cast<double>(u * i - cx));
        for (int j = 0; j <= p.ny; ++j) grid.y.push_back(static_cast<double>(u * j - cy));
        for (int k = 0; k <= p.layers; ++k)
            grid.z.push_back(static_cast<double>(u * (s * p.layers + k) + g * s - cz));
        GridMaps maps;
        maps.place = [&](const Vec3& q) {
            const int64_t x[3] = {static_cast<int64_t>(q.x), static_cast<int64_t>(q.y),
                                  static_cast<int64_t>(q.z)};
            Vec3 out;
            for (int r = 0; r < 3; ++r) {
                int64_t v = l.matrix[r][0] * x[0] + l.matrix[r][1] * x[1] + l.matrix[r][2] * x[2];
                out[r] = std::ldexp(static_cast<double>(v), l.exponent);
            }
            return out;
        };
        const double w0 = double(s) / p.slabs, dw = 1.0 / p.slabs;
        maps.scalar = [&](const Vec3& t) {
            double w = w0 + dw * t.z;
            return 0.5 + 0.3 * det_sin(2 * kPi * (a * t.x + b * t.y) + phase) +
                   0.15 * det_sin(2 * kPi * c * w);
        };
        append_grid(m, grid, p.cell_type, maps);
    }
    VO_CHECK(m.num_cells() == cells && m.num_points() == points);
    finish_mesh(m, kName, p.seed, "generated: smooth function of the grid position");
    return m;
}

FamilyInfo pixelgaps_family() {
    FamilyInfo f{kName,
                 "parallel slabs at a random exact orientation with gaps down to a pixel and below",
                 "slabs slabs of nx x ny x layers boxes (six Kuhn tetrahedra or one hexahedron "
                 "each) stacked along the slab normal with gaps of `gap` world units between them "
                 "(0 makes them touch along coincident, unshared faces), boxes of edge `cell`, at "
                 "a random orientation from the seed. The rotation is exact: an integer "
                 "quaternion q gives the integer matrix |q|^2 R and every point is that matrix "
                 "times an integer lattice point times a power of two, so the slabs are exact "
                 "parallelepipeds with exactly parallel faces; gap and cell are rounded to "
                 "multiples of about cell 2^-28. For gaps in pixels, multiply by the pixel size "
                 "of the intended view (views.h framed_pixel_size). The scalar is a smooth "
                 "function of the position in [0.05, 0.95].",
                 "the orientation (an integer quaternion with components in [-12, 12]) and the "
                 "scalar field",
                 pixelgaps_specs(),
                 &make_from_values};
    f.truth = &pixelgaps_truth;
    f.truth_doc = "acyclic from every view (an exactly rotated rectilinear grid cut into slabs)";
    return f;
}

} // namespace vo::families
