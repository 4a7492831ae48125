#include "families/slabs.h"

#include "core/error.h"
#include "families/build.h"
#include "families/detmath.h"
#include "families/rng.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace vo::families {

namespace {

constexpr const char* kName = "slabs";

std::vector<ParamSpec> slabs_specs() {
    using T = ParamType;
    return {
        {"nx", T::integer, "10", "hexahedra across x", 1, 4096, false, {}},
        {"ny", T::integer, "10", "hexahedra across y", 1, 4096, false, {}},
        {"nz",
         T::integer,
         "20",
         "hexahedra along z, the long axis that is sliced",
         1,
         4096,
         false,
         {}},
        {"gaps",
         T::integer,
         "3",
         "gaps between slabs (gaps + 1 slabs; at most nz - 1)",
         0,
         4095,
         false,
         {}},
        {"gap-width",
         T::real,
         "0.5",
         "width of each gap in cells (tiny values give sub-pixel gaps; 0 makes slabs touch)",
         0,
         1e3,
         false,
         {}},
        {"jitter",
         T::real,
         "0",
         "random displacement of the grid points in cells (slab ends stay planar)",
         0,
         0.09,
         false,
         {}},
        {"rx", T::real, "0", "rotation about x in degrees (applied first)", -360, 360, false, {}},
        {"ry", T::real, "0", "rotation about y in degrees (second)", -360, 360, false, {}},
        {"rz", T::real, "0", "rotation about z in degrees (last)", -360, 360, false, {}},
        {"scale", T::real, "1", "edge length of a cell", 0, 1e6, true, {}},
        {"ox", T::real, "0", "x of the centre", -1e9, 1e9, false, {}},
        {"oy", T::real, "0", "y of the centre", -1e9, 1e9, false, {}},
        {"oz", T::real, "0", "z of the centre", -1e9, 1e9, false, {}},
    };
}

ParamValues to_values(const SlabsParams& p) {
    ParamValues v;
    v.set_integer("nx", p.nx), v.set_integer("ny", p.ny), v.set_integer("nz", p.nz);
    v.set_integer("gaps", p.gaps);
    v.set_real("gap-width", p.gap_width), v.set_real("jitter", p.jitter);
    v.set_real("rx", p.rx), v.set_real("ry", p.ry), v.set_real("rz", p.rz);
    v.set_real("scale", p.scale);
    v.set_real("ox", p.ox), v.set_real("oy", p.oy), v.set_real("oz", p.oz);
    return v;
}

SlabsParams from_values(const ParamValues& v, uint64_t seed) {
    SlabsParams p;
    p.nx = static_cast<int>(v.integer("nx"));
    p.ny = static_cast<int>(v.integer("ny"));
    p.nz = static_cast<int>(v.integer("nz"));
    p.gaps = static_cast<int>(v.integer("gaps"));
    p.gap_width = v.real("gap-width"), p.jitter = v.real("jitter");
    p.rx = v.real("rx"), p.ry = v.real("ry"), p.rz = v.real("rz");
    p.scale = v.real("scale");
    p.ox = v.real("ox"), p.oy = v.real("oy"), p.oz = v.real("oz");
    p.seed = seed;
    return p;
}

std::string shortest(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

void validate(const SlabsParams& p) {
    check_params(kName, slabs_specs(), to_values(p));
    if (p.gaps > p.nz - 1)
        throw UsageError(std::string(kName) + ": parameter gaps: " + std::to_string(p.gaps) +
                         " gaps need nz >= " + std::to_string(p.gaps + 1) +
                         " (every slab needs a layer), but nz = " + std::to_string(p.nz));
    // A rotated point is off by at most about 3 * 2^-53 * |q| (three products and two sums per
    // coordinate, |q| <= the grid's extent in cells); gaps narrower than kMinRotatedGap times
    // the extent could close up and the slabs overlap, so they are refused.
    constexpr double kMinRotatedGap = 1e-12;
    const double extent = std::max({p.nx, p.ny, p.nz}) + p.gaps * p.gap_width;
    const bool rotated = p.rx != 0 || p.ry != 0 || p.rz != 0;
    if (rotated && p.gaps > 0 && p.gap_width > 0 && p.gap_width < kMinRotatedGap * extent)
        throw UsageError(std::string(kName) + ": parameter gap-width: " + shortest(p.gap_width) +
                         " is below the rounding of the rotation; rotated slabs need gaps of 0 or "
                         "at least 1e-12 x the grid's extent");
}

// Row-major 3x3 rotation Rz * Ry * Rx from degrees (deterministic sine and cosine).
struct Rotation {
    double m[3][3];
    bool identity;
};

Rotation make_rotation(double rx, double ry, double rz) {
    Rotation r{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, rx == 0 && ry == 0 && rz == 0};
    double sx, cx, sy, cy, sz, cz;
    det_sincos(rx * kPi / 180, sx, cx);
    det_sincos(ry * kPi / 180, sy, cy);
    det_sincos(rz * kPi / 180, sz, cz);
    double x[3][3] = {{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}};
    double y[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
    double z[3][3] = {{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}};
    double yx[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            yx[i][j] = y[i][0] * x[0][j] + y[i][1] * x[1][j] + y[i][2] * x[2][j];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r.m[i][j] = z[i][0] * yx[0][j] + z[i][1] * yx[1][j] + z[i][2] * yx[2][j];
    return r;
}

Vec3 apply(const Rotation& r, Vec3 p) {
    if (r.identity) return p;
    return {r.m[0][0] * p.x + r.m[0][1] * p.y + r.m[0][2] * p.z,
            r.m[1][0] * p.x + r.m[1][1] * p.y + r.m[1][2] * p.z,
            r.m[2][0] * p.x + r.m[2][1] * p.y + r.m[2][2] * p.z};
}

// A smooth field in [0, 1] of the grid coordinates (u, v, w in [0, 1]), from the seed.
struct Field {
    double a[4], phase[2];
    explicit Field(uint64_t seed) {
        Rng rng(seed, 2);
        a[0] = rng.uniform(0.25, 1), a[1] = rng.uniform(0.25, 1);
        a[2] = rng.uniform(0.5, 2), a[3] = rng.uniform(1, 3);
        phase[0] = rng.uniform(0, 2 * kPi), phase[1] = rng.uniform(0, 2 * kPi);
    }
    double operator()(double u, double v, double w) const {
        return 0.5 + 0.3 * det_sin(2 * kPi * (a[0] * u + a[1] * v + a[2] * w) + phase[0]) +
               0.2 * det_sin(2 * kPi * a[3] * w + phase[1]);
    }
};

void add_points(const SlabsParams& p, Mesh& m) {
    Rotation rot = make_rotation(p.rx, p.ry, p.rz);
    Field field(p.seed);
    Rng jitter(p.seed, 1);
    Vec3 centre{0.5 * p.nx, 0.5 * p.ny, 0.5 * (p.nz + p.gaps * p.gap_width)};
    Vec3 offset{p.ox, p.oy, p.oz};
    const std::size_t row = std::size_t(p.nx) + 1, plane = row * (std::size_t(p.ny) + 1);
    for (int s = 0; s <= p.gaps; ++s) {
        int k0 = slab_first_layer(p, s), k1 = slab_first_layer(p, s + 1);
        for (int k = k0; k <= k1; ++k) {
            bool end_plane = k == k0 || k == k1;
            for (int j = 0; j <= p.ny; ++j) {
                for (int i = 0; i <= p.nx; ++i) {
                    Vec3 q{double(i), double(j), k + s * p.gap_width};
                    if (p.jitter > 0) {
                        double dx = jitter.uniform(-1, 1), dy = jitter.uniform(-1, 1),
                               dz = jitter.uniform(-1, 1);
                        q += p.jitter * Vec3{dx, dy, end_plane ? 0.0 : dz};
                    }
                    // Touching slabs (gap-width 0): the bottom plane of slab s is the top
                    // plane of slab s - 1, point for point (the same coordinates, other ids),
                    // so that jitter and rotation cannot make them cross (campaign case 106).
                    if (s > 0 && k == k0 && p.gap_width == 0) {
                        const std::size_t below = std::size_t(k + s - 1) * plane + j * row + i;
                        m.points.push_back(m.points[below]);
                    } else {
                        m.points.push_back(apply(rot, (q - centre) * p.scale) + offset);
                    }
                    m.point_scalars.push_back(
                        field(double(i) / p.nx, double(j) / p.ny, double(k) / p.nz));
                }
            }
        }
    }
}

void add_cells(const SlabsParams& p, Mesh& m) {
    const int32_t row = p.nx + 1, plane = (p.nx + 1) * (p.ny + 1);
    int32_t corner[8];
    for (int s = 0; s <= p.gaps; ++s) {
        for (int k = slab_first_layer(p, s); k < slab_first_layer(p, s + 1); ++k) {
            int32_t base = (k + s) * plane; // planes of earlier slabs: one extra per gap
            for (int j = 0; j < p.ny; ++j) {
                for (int i = 0; i < p.nx; ++i) {
                    for (int b = 0; b < 8; ++b)
                        corner[b] = base + ((b >> 2) & 1) * plane + (j + ((b >> 1) & 1)) * row + i +
                                    (b & 1);
                    append_kuhn_tets(m, corner);
                }
            }
        }
    }
}

Mesh make_from_values(const ParamValues& v, uint64_t seed, const Limits& limits) {
    return make_slabs(from_values(v, seed), limits);
}

} // namespace

int slab_first_layer(const SlabsParams& p, int s) {
    return static_cast<int>(static_cast<int64_t>(s) * p.nz / (p.gaps + 1));
}

int64_t slabs_exterior_triangles(const SlabsParams& p) {
    int64_t nx = p.nx, ny = p.ny, nz = p.nz;
    return 4 * nx * ny * (p.gaps + 1) + 4 * (nx + ny) * nz;
}

Mesh make_slabs(const SlabsParams& p, const Limits& limits) {
    validate(p);
    uint64_t planes = static_cast<uint64_t>(p.nz) + p.gaps + 1;
    uint64_t points = planes * (p.nx + 1) * (p.ny + 1);
    uint64_t cells = 6ull * p.nx * p.ny * p.nz;
    check_mesh_size(kName, points, cells, 4 * cells, limits);
    Mesh m;
    reserve_mesh(m, points, cells, 4 * cells);
    add_points(p, m);
    add_cells(p, m);
    VO_CHECK(m.num_points() == points && m.num_cells() == cells);
    finish_mesh(m, kName, p.seed, "generated: smooth function of the grid position");
    return m;
}

FamilyInfo slabs_family() {
    return {kName,
            "tetrahedral grid sliced like bread into slabs separated by gaps (paper 5.2)",
            "An nx x ny x nz grid of hexahedra, each split into six tetrahedra along its main "
            "diagonal (conforming), cut across the long axis z into gaps + 1 slabs separated by "
            "planar gaps parallel to the ends, as the paper's section 5.2 test (50 x 50 x 100 "
            "hexes = 1.5M tets, 0..95 gaps, each gap adding 4 nx ny exterior triangles). Every "
            "tet is positively oriented. Exterior triangles: 4 nx ny (gaps + 1) + 4 (nx + ny) nz."
            " The scalar is a smooth function of the grid position in [0, 1].",
            "the scalar field's coefficients and the jitter displacements",
            slabs_specs(),
            &make_from_values};
}

} // namespace vo::families
