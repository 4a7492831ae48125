#include "families/carved.h"

#include "core/error.h"
#include "families/build.h"
#include "families/detmath.h"
#include "families/rng.h"

#include <cmath>

namespace vo::families {

namespace {

constexpr const char* kName = "carved";
using Pattern = CarvedParams::Pattern;

std::vector<ParamSpec> carved_specs() {
    using T = ParamType;
    return {
        {"nx", T::integer, "6", "boxes across x", 1, 256, false, {}},
        {"ny", T::integer, "6", "boxes across y", 1, 256, false, {}},
        {"nz", T::integer, "6", "boxes across z", 1, 256, false, {}},
        {"cell",
         T::choice,
         "tet",
         "hex (one hexahedron per box) or tet (six Kuhn tetrahedra)",
         0,
         0,
         false,
         {"tet", "hex"}},
        {"pattern",
         T::choice,
         "random",
         "what is carved: random boxes, straight tunnels, or interior cavities",
         0,
         0,
         false,
         {"random", "tunnels", "cavities"}},
        {"carve",
         T::real,
         "0.35",
         "fraction of the boxes removed (per box for random, cavities)",
         0,
         0.95,
         false,
         {}},
        {"stretch",
         T::real,
         "1",
         "largest ratio of box sides (powers of two in [1, stretch] per layer)",
         1,
         1e6,
         false,
         {}},
    };
}

const char* pattern_text(Pattern p) {
    return p == Pattern::random ? "random" : p == Pattern::tunnels ? "tunnels" : "cavities";
}

ParamValues to_values(const CarvedParams& p) {
    ParamValues v;
    v.set_integer("nx", p.nx), v.set_integer("ny", p.ny), v.set_integer("nz", p.nz);
    v.set_choice("cell", p.cell == GridCell::tet ? "tet" : "hex");
    v.set_choice("pattern", pattern_text(p.pattern));
    v.set_real("carve", p.carve), v.set_real("stretch", p.stretch);
    return v;
}

CarvedParams from_values(const ParamValues& v, uint64_t seed) {
    CarvedParams p;
    p.nx = static_cast<int>(v.integer("nx"));
    p.ny = static_cast<int>(v.integer("ny"));
    p.nz = static_cast<int>(v.integer("nz"));
    p.cell = v.choice("cell") == "tet" ? GridCell::tet : GridCell::hex;
    const std::string& pat = v.choice("pattern");
    p.pattern = pat == "random"    ? Pattern::random
                : pat == "tunnels" ? Pattern::tunnels
                                   : Pattern::cavities;
    p.carve = v.real("carve"), p.stretch = v.real("stretch");
    p.seed = seed;
    return p;
}

// Coordinates with sides 2^k, k uniform in [0, log2(stretch)] (whole powers only).
std::vector<double> stretched(int n, double stretch, Rng& rng) {
    int kmax = static_cast<int>(std::floor(std::log2(stretch) + 1e-9));
    std::vector<double> c(static_cast<std::size_t>(n) + 1, 0.0);
    for (int i = 1; i <= n; ++i)
        c[i] = c[i - 1] + std::ldexp(1.0, static_cast<int>(rng.range(0, kmax)));
    return c;
}

void drill_tunnels(const CarvedParams& p, Rng& rng, std::vector<uint8_t>& keep) {
    const int64_t total = int64_t(p.nx) * p.ny * p.nz;
    int64_t removed = 0, tries = 0;
    const int n[3] = {p.nx, p.ny, p.nz};
    while (removed < p.carve * total && tries++ < 64 * total) {
        int axis = static_cast<int>(rng.below(3));
        int a = static_cast<int>(rng.below(static_cast<uint64_t>(n[(axis + 1) % 3])));
        int b = static_cast<int>(rng.below(static_cast<uint64_t>(n[(axis + 2) % 3])));
        for (int t = 0; t < n[axis]; ++t) {
            int idx[3];
            idx[axis] = t, idx[(axis + 1) % 3] = a, idx[(axis + 2) % 3] = b;
            std::size_t key = (std::size_t(idx[2]) * p.ny + idx[1]) * p.nx + idx[0];
            if (keep[key]) keep[key] = 0, ++removed;
        }
    }
}

Mesh make_from_values(const ParamValues& v, uint64_t seed, const Limits& limits) {
    return make_carved(from_values(v, seed), limits);
}

GroundTruth carved_truth(const ParamValues&, uint64_t, const Mesh&) {
    return {Acyclicity::acyclic,
            "a subset of the boxes of a rectilinear grid (Kuhn tetrahedra refine each box): the "
            "grid planes are a binary space partition ordering the boxes from every viewpoint",
            {},
            {},
            {}};
}

} // namespace

std::vector<uint8_t> carved_mask(const CarvedParams& p) {
    check_params(kName, carved_specs(), to_values(p));
    Rng rng(p.seed, 20);
    std::vector<uint8_t> keep(std::size_t(p.nx) * p.ny * p.nz, 1);
    if (p.pattern == Pattern::tunnels) {
        drill_tunnels(p, rng, keep);
    } else {
        for (int k = 0; k < p.nz; ++k)
            for (int j = 0; j < p.ny; ++j)
                for (int i = 0; i < p.nx; ++i) {
                    bool interior =
                        i > 0 && j > 0 && k > 0 && i < p.nx - 1 && j < p.ny - 1 && k < p.nz - 1;
                    bool eligible = p.pattern == Pattern::random || interior;
                    if (rng.coin(p.carve) && eligible)
                        keep[(std::size_t(k) * p.ny + j) * p.nx + i] = 0;
                }
    }
    bool any = false;
    for (uint8_t b : keep) any = any || b;
    if (!any) keep[0] = 1;
    return keep;
}

Mesh make_carved(const CarvedParams& p, const Limits& limits) {
    std::vector<uint8_t> keep = carved_mask(p);
    Rng rng(p.seed, 21);
    RectGrid g{stretched(p.nx, p.stretch, rng), stretched(p.ny, p.stretch, rng),
               stretched(p.nz, p.stretch, rng)};
    uint64_t cells = static_cast<uint64_t>(grid_cell_count(g, p.cell));
    uint64_t points = uint64_t(p.nx + 1) * (p.ny + 1) * (p.nz + 1);
    uint64_t conn = cells * (p.cell == GridCell::tet ? 4 : 8);
    check_mesh_size(kName, points, cells, conn, limits);
    double a = rng.uniform(1, 3), b = rng.uniform(1, 3), c = rng.uniform(1, 3);
    double phase = rng.uniform(0, 2 * kPi);
    GridMaps maps;
    maps.keep = [&](int i, int j, int k) {
        return keep[(std::size_t(k) * p.ny + j) * p.nx + i] != 0;
    };
    maps.scalar = [&](const Vec3& u) {
        return 0.5 + 0.45 * det_sin(a * u.x + b * u.y + c * u.z + phase);
    };
    Mesh m;
    reserve_mesh(m, points, cells, conn);
    append_grid(m, g, p.cell, maps);
    finish_mesh(m, kName, p.seed, "generated: smooth function of the grid position");
    return m;
}

FamilyInfo carved_family() {
    FamilyInfo f{kName,
                 "structured grid with random boxes, tunnels or cavities carved out (acyclic)",
                 "An nx x ny x nz grid of boxes (hexahedra, or six Kuhn tetrahedra each, "
                 "conforming) from which boxes are removed: at random (each with probability "
                 "carve), along straight tunnels through the grid until the fraction carve is "
                 "gone, or only inside (closed cavities). What remains is nonconvex, often "
                 "disconnected, with kept boxes touching only along edges or at vertices. Box "
                 "sides are powers of two in [1, stretch] per layer, so coordinates are exact and "
                 "hexahedron faces exactly planar. At least one box is kept. The scalar is a "
                 "smooth function of the position in [0.05, 0.95].",
                 "which boxes are removed, the box sides and the scalar field",
                 carved_specs(),
                 &make_from_values};
    f.truth = &carved_truth;
    f.truth_doc = "acyclic from every view (a subset of a rectilinear grid)";
    return f;
}

} // namespace vo::families
