#include "families/spheres.h"

#include "families/build.h"
#include "families/detmath.h"
#include "families/rng.h"

#include <cmath>

namespace vo::families {

namespace {

constexpr const char* kName = "spheres";
using Inverted = SpheresParams::Inverted;

std::vector<ParamSpec> spheres_specs() {
    using T = ParamType;
    return {
        {"count", T::integer, "6", "number of spheres", 1, 64, false, {}},
        {"longitudes", T::integer, "20", "longitude bands", 3, 256, false, {}},
        {"latitudes",
         T::integer,
         "10",
         "latitude bands (the two polar ones are triangular)",
         2,
         128,
         false,
         {}},
        {"layers",
         T::integer,
         "5",
         "layers of wedges and hexahedra around the central layer",
         0,
         64,
         false,
         {}},
        {"inverted",
         T::choice,
         "none",
         "cells written mirrored: none, alternate (odd band + longitude + layer) or all",
         0,
         0,
         false,
         {"none", "alternate", "all"}},
    };
}

const char* to_text(Inverted v) {
    return v == Inverted::none ? "none" : v == Inverted::alternate ? "alternate" : "all";
}

ParamValues to_values(const SpheresParams& p) {
    ParamValues v;
    v.set_integer("count", p.count), v.set_integer("longitudes", p.longitudes);
    v.set_integer("latitudes", p.latitudes), v.set_integer("layers", p.layers);
    v.set_choice("inverted", to_text(p.inverted));
    return v;
}

SpheresParams from_values(const ParamValues& v, uint64_t seed) {
    SpheresParams p;
    p.count = static_cast<int>(v.integer("count"));
    p.longitudes = static_cast<int>(v.integer("longitudes"));
    p.latitudes = static_cast<int>(v.integer("latitudes"));
    p.layers = static_cast<int>(v.integer("layers"));
    const std::string& inv = v.choice("inverted");
    p.inverted = inv == "none"  ? Inverted::none
                 : inv == "all" ? Inverted::all
                                : Inverted::alternate;
    p.seed = seed;
    return p;
}

// Rounds to a multiple of 2^-bits. Unit-shell coordinates: x and y are rho (14 bits) times a
// longitude's cosine or sine (22 bits), z has 14 bits; shell scales (2 + k)/2 add 7 bits, so
// every coordinate is an exact multiple of 2^-37 below 2^6, and adding dyadic offsets (multiples
// of 1/8 below 2^10) is exact too. Exact points make each trapezoid exactly planar.
double quantize(double x, int bits) {
    return std::ldexp(std::nearbyint(std::ldexp(x, bits)), -bits);
}

double shell_scale(int k) {
    return 1 + 0.5 * k;
}

// Point ids of one sphere: centre, then per shell the south pole, rings 1..latitudes-1 and the
// north pole.
struct SphereIds {
    int32_t base, shell_size, longitudes, latitudes;
    int32_t centre() const { return base; }
    int32_t at(int k, int ring, int lon) const {
        int32_t shell = base + 1 + k * shell_size;
        if (ring == 0) return shell;
        if (ring == latitudes) return shell + shell_size - 1;
        return shell + 1 + (ring - 1) * longitudes + (lon % longitudes);
    }
};

struct Field {
    double a, b, c, phase;
};

void add_sphere_points(const SpheresParams& p, Vec3 centre, const Field& f, double rmax, Mesh& m) {
    auto push = [&](Vec3 local) {
        m.points.push_back(centre + local);
        double wave = 0.5 + 0.5 * det_sin(f.a * local.x + f.b * local.y + f.c * local.z + f.phase);
        m.point_scalars.push_back(0.5 * length(local) / rmax + 0.5 * wave);
    };
    push({0, 0, 0});
    for (int k = 0; k <= p.layers; ++k) {
        double lam = shell_scale(k);
        push({0, 0, -lam});
        for (int i = 1; i < p.latitudes; ++i) {
            double sp, cp;
            det_sincos(kPi * (double(i) / p.latitudes - 0.5), sp, cp);
            double rho = quantize(cp, 14), z = quantize(sp, 14);
            for (int j = 0; j < p.longitudes; ++j) {
                double st, ct;
                det_sincos(2 * kPi * j / p.longitudes, st, ct);
                push({lam * rho * quantize(ct, 22), lam * rho * quantize(st, 22), lam * z});
            }
        }
        push({0, 0, lam});
    }
}

bool mirrored(const SpheresParams& p, int band, int lon, int layer) {
    if (p.inverted == Inverted::all) return true;
    return p.inverted == Inverted::alternate && (band + lon + layer) % 2 == 1;
}

// The central layer: tets at the poles, pyramids with apex at the centre elsewhere.
void add_core_cells(const SpheresParams& p, const SphereIds& s, Mesh& m) {
    const int lat = p.latitudes;
    for (int i = 0; i < lat; ++i) {
        for (int j = 0; j < p.longitudes; ++j) {
            bool mir = mirrored(p, i, j, 0);
            if (i == 0 || i == lat - 1) {
                // (pole, a, b) turns inward (normal towards the centre), as VTK wants.
                int32_t pole = s.at(0, i == 0 ? 0 : lat, j);
                int32_t a = s.at(0, i == 0 ? 1 : lat - 1, i == 0 ? j : j + 1);
                int32_t b = s.at(0, i == 0 ? 1 : lat - 1, i == 0 ? j + 1 : j);
                if (mir) std::swap(a, b);
                push_tet(m, pole, a, b, s.centre());
            } else {
                // Base clockwise seen from outside, i.e. counterclockwise from the apex.
                int32_t q[5] = {s.at(0, i, j), s.at(0, i + 1, j), s.at(0, i + 1, j + 1),
                                s.at(0, i, j + 1), s.centre()};
                if (mir) std::swap(q[1], q[3]);
                push_cell(m, CellType::pyramid, q, 5);
            }
        }
    }
}

// Layer k (between shells k - 1 and k): wedges at the poles, hexahedra elsewhere.
void add_shell_cells(const SpheresParams& p, const SphereIds& s, int k, Mesh& m) {
    const int lat = p.latitudes;
    for (int i = 0; i < lat; ++i) {
        for (int j = 0; j < p.longitudes; ++j) {
            bool mir = mirrored(p, i, j, k);
            int lo = mir ? k : k - 1, hi = mir ? k - 1 : k; // mirrored: outer shell first
            if (i == 0 || i == lat - 1) {
                int ring = i == 0 ? 1 : lat - 1, pr = i == 0 ? 0 : lat;
                int ja = i == 0 ? j : j + 1, jb = i == 0 ? j + 1 : j;
                int32_t w[6] = {s.at(lo, pr, 0), s.at(lo, ring, ja), s.at(lo, ring, jb),
                                s.at(hi, pr, 0), s.at(hi, ring, ja), s.at(hi, ring, jb)};
                push_cell(m, CellType::wedge, w, 6);
            } else {
                int32_t h[8];
                const int ring[4] = {i, i, i + 1, i + 1}, lon[4] = {j, j + 1, j + 1, j};
                for (int c = 0; c < 4; ++c) {
                    h[c] = s.at(lo, ring[c], lon[c]);
                    h[c + 4] = s.at(hi, ring[c], lon[c]);
                }
                push_cell(m, CellType::hexahedron, h, 8);
            }
        }
    }
}

Mesh make_from_values(const ParamValues& v, uint64_t seed, const Limits& limits) {
    return make_spheres(from_values(v, seed), limits);
}

} // namespace

SpheresCounts spheres_counts(const SpheresParams& p) {
    SpheresCounts c;
    int64_t n = p.count, lon = p.longitudes, lat = p.latitudes, layers = p.layers;
    c.tets = n * 2 * lon;
    c.pyramids = n * (lat - 2) * lon;
    c.wedges = n * layers * 2 * lon;
    c.hexes = n * layers * (lat - 2) * lon;
    return c;
}

int64_t spheres_exterior_faces(const SpheresParams& p) {
    return static_cast<int64_t>(p.count) * p.latitudes * p.longitudes;
}

Mesh make_spheres(const SpheresParams& p, const Limits& limits) {
    check_params(kName, spheres_specs(), to_values(p));
    SpheresCounts counts = spheres_counts(p);
    int32_t shell_size = 2 + (p.latitudes - 1) * p.longitudes;
    uint64_t per_sphere = 1 + static_cast<uint64_t>(p.layers + 1) * shell_size;
    uint64_t points = per_sphere * p.count, cells = static_cast<uint64_t>(counts.cells());
    uint64_t conn = 4 * counts.tets + 5 * counts.pyramids + 6 * counts.wedges + 8 * counts.hexes;
    check_mesh_size(kName, points, cells, conn, limits);
    Mesh m;
    reserve_mesh(m, points, cells, conn);
    const double rmax = shell_scale(p.layers);
    const int cols = static_cast<int>(std::ceil(std::sqrt(double(p.count))));
    const double spacing = std::ceil(2 * rmax) + 1; // a gap of at least 1 between spheres
    Rng rng(p.seed, 5);
    for (int n = 0; n < p.count; ++n) {
        // Dyadic centres (multiples of 1/8): each sphere moves by at most 3/8 per axis.
        Vec3 jitter{rng.range(-3, 3) / 8.0, rng.range(-3, 3) / 8.0, rng.range(-3, 3) / 8.0};
        Vec3 centre = Vec3{(n % cols) * spacing, (n / cols) * spacing, 0} + jitter;
        Field f{rng.uniform(1, 3), rng.uniform(1, 3), rng.uniform(1, 3), rng.uniform(0, 2 * kPi)};
        SphereIds ids{static_cast<int32_t>(m.points.size()), shell_size, p.longitudes, p.latitudes};
        add_sphere_points(p, centre, f, rmax, m);
        add_core_cells(p, ids, m);
        for (int k = 1; k <= p.layers; ++k) add_shell_cells(p, ids, k, m);
    }
    VO_CHECK(m.num_points() == points && m.num_cells() == cells);
    finish_mesh(m, kName, p.seed, "generated: radius plus a smooth wave per sphere");
    return m;
}

FamilyInfo spheres_family() {
    return {kName,
            "disconnected layered zoo spheres: tets, pyramids, wedges, hexes (paper Fig. 14)",
            "count disjoint balls (default 6, as the paper's Fig. 14), each a latitude-longitude "
            "grid of longitudes x latitudes bands in 1 + layers radial layers: the layer touching "
            "the centre is tetrahedra at the poles and pyramids elsewhere, every further layer "
            "wedges (prisms) at the poles and hexahedra elsewhere (defaults: 240 tets, 960 "
            "pyramids, 1,200 wedges, 4,800 hexes). Coordinates are dyadic so that every quad "
            "face is exactly planar and convex. VTK vertex order; with inverted=none every cell "
            "is positively oriented, with inverted=alternate the cells whose band + longitude + "
            "layer index is odd are mirrored (negative volume), with inverted=all every cell is.",
            "the dyadic offsets of the sphere centres (up to 3/8 per axis) and the scalar wave",
            spheres_specs(),
            &make_from_values};
}

} // namespace vo::families
