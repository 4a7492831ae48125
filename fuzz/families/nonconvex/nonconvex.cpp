#include "families/nonconvex/nonconvex.h"

#include "core/error.h"
#include "families/build.h"
#include "families/detmath.h"
#include "families/rng.h"
#include "families/tetgen/tetgen_run.h"
#include "predicates/predicates.h"

#include <algorithm>
#include <cmath>

namespace vo::families {

namespace {

constexpr const char* kName = "nonconvex";
using Mesher = NonconvexParams::Mesher;

const char* kShapes[] = {"torus", "tube", "blob", "shells"};
const char* kMeshers[] = {"delaunay", "plc", "quality"};

std::vector<ParamSpec> nonconvex_specs() {
    using T = ParamType;
    return {
        {"shape",
         T::choice,
         "blob",
         "torus, tube (bent), blob (star-shaped with deep valleys) or shells (cavity and core)",
         0,
         0,
         false,
         {"torus", "tube", "blob", "shells"}},
        {"mesher",
         T::choice,
         "delaunay",
         "delaunay (carved Delaunay of points: acyclic), plc (TetGen p) or quality (TetGen pq)",
         0,
         0,
         false,
         {"delaunay", "plc", "quality"}},
        {"resolution",
         T::integer,
         "8",
         "surface grid resolution (about 2 r^2 triangles)",
         4,
         64,
         false,
         {}},
        {"points",
         T::integer,
         "150",
         "delaunay: random points inside the surfaces",
         0,
         100000,
         false,
         {}},
        {"ratio", T::real, "2", "quality: TetGen's radius-edge ratio bound", 1.2, 4, false, {}},
    };
}

ParamValues to_values(const NonconvexParams& p) {
    ParamValues v;
    v.set_choice("shape", kShapes[static_cast<int>(p.shape)]);
    v.set_choice("mesher", kMeshers[static_cast<int>(p.mesher)]);
    v.set_integer("resolution", p.resolution), v.set_integer("points", p.points);
    v.set_real("ratio", p.ratio);
    return v;
}

template <typename E>
E index_of(const char* const* names, int n, const std::string& s) {
    for (int i = 0; i < n; ++i)
        if (s == names[i]) return static_cast<E>(i);
    VO_CHECK_MSG(false, s.c_str());
    return static_cast<E>(0);
}

NonconvexParams from_values(const ParamValues& v, uint64_t seed) {
    NonconvexParams p;
    p.shape = index_of<SurfaceShape>(kShapes, 4, v.choice("shape"));
    p.mesher = index_of<Mesher>(kMeshers, 3, v.choice("mesher"));
    p.resolution = static_cast<int>(v.integer("resolution"));
    p.points = static_cast<int>(v.integer("points"));
    p.ratio = v.real("ratio");
    p.seed = seed;
    return p;
}

Bounds3 bounds_of(const SurfaceSet& s) {
    Bounds3 b;
    for (const Surface& f : s.surfaces)
        for (const Vec3& q : f.points) b.extend(q);
    return b;
}

// The size check of the delaunay mesher's input (at most 8 cells a point, estimated): throws
// ResourceError when n points are too many.
void check_delaunay_size(std::size_t n, const Limits& limits) {
    check_mesh_size(kName, n, 8 * n, 32 * n, limits);
}

// The delaunay mesher's points: jittered surface vertices, then random points inside. The
// size check runs as the points are drawn (it only grows with them), so that parameters far
// over the limits are refused before drawing all their points (each an exact inside test
// against every surface triangle).
std::vector<Vec3> delaunay_points(const NonconvexParams& p, const SurfaceSet& set,
                                  const SurfaceInsideTest& inside, const Limits& limits) {
    Rng rng(p.seed, 61);
    const Bounds3 box = bounds_of(set);
    const double eps = 1e-4 * box.diagonal();
    std::vector<Vec3> pts;
    for (const Surface& f : set.surfaces)
        for (const Vec3& q : f.points) {
            double dx = rng.uniform(-eps, eps), dy = rng.uniform(-eps, eps),
                   dz = rng.uniform(-eps, eps);
            pts.push_back(q + Vec3{dx, dy, dz});
        }
    auto check_drawn = [&] {
        try {
            check_delaunay_size(pts.size(), limits);
        } catch (const ResourceError& e) { // says what was asked: a different ask, another text
            throw ResourceError(std::string(e.what()) + " before all " + std::to_string(p.points) +
                                " inner points were drawn");
        }
    };
    check_drawn(); // the surface's points alone
    int64_t accepted = 0, tries = 0;
    while (accepted < p.points && tries++ < 64 * int64_t(p.points) + 1000) {
        Vec3 q{rng.uniform(box.lo.x, box.hi.x), rng.uniform(box.lo.y, box.hi.y),
               rng.uniform(box.lo.z, box.hi.z)};
        if (inside(q) != 1) continue;
        pts.push_back(q);
        if ((++accepted & 63) == 0) check_drawn();
    }
    check_delaunay_size(pts.size(), limits);
    return pts;
}

TetgenInput plc_input(const SurfaceSet& set) {
    TetgenInput in;
    for (const Surface& f : set.surfaces) {
        const int32_t base = static_cast<int32_t>(in.points.size());
        in.points.insert(in.points.end(), f.points.begin(), f.points.end());
        for (const auto& t : f.tris) in.facets.push_back({base + t[0], base + t[1], base + t[2]});
    }
    in.holes = set.holes;
    return in;
}

// The mesh of the kept tetrahedra and the points they use.
Mesh assemble(const TetgenOutput& out, const std::vector<uint8_t>& keep, uint64_t seed,
              const Limits& limits) {
    std::vector<int32_t> id(out.points.size(), -1);
    uint64_t cells = 0;
    for (std::size_t t = 0; t < out.tets.size(); ++t)
        if (keep[t]) ++cells;
    check_mesh_size(kName, out.points.size(), cells, 4 * cells, limits);
    Rng rng(seed, 62);
    double a = rng.uniform(0.5, 1.5), b = rng.uniform(0.5, 1.5), phase = rng.uniform(0, 2 * kPi);
    Mesh m;
    reserve_mesh(m, out.points.size(), cells, 4 * cells);
    for (std::size_t t = 0; t < out.tets.size(); ++t) {
        if (!keep[t]) continue;
        int32_t v[4];
        for (int k = 0; k < 4; ++k) {
            int32_t& slot = id[out.tets[t][k]];
            if (slot < 0) {
                const Vec3& q = out.points[out.tets[t][k]];
                m.points.push_back(q);
                m.point_scalars.push_back(0.5 + 0.4 * det_sin(a * q.x + b * q.y + q.z + phase));
                slot = static_cast<int32_t>(m.points.size() - 1);
            }
            v[k] = slot;
        }
        push_tet(m, v[0], v[1], v[2], v[3]);
    }
    return m;
}

Mesh make_from_values(const ParamValues& v, uint64_t seed, const Limits& limits) {
    return make_nonconvex(from_values(v, seed), limits);
}

GroundTruth nonconvex_truth(const ParamValues& v, uint64_t, const Mesh&) {
    if (v.choice("mesher") != "delaunay") return {};
    return {Acyclicity::acyclic,
            "a subset of TetGen's Delaunay tetrahedralization of points in general position "
            "(jittered): every tetrahedron's circumsphere is empty of all the points",
            {},
            {},
            {}};
}

} // namespace

SurfaceInsideTest::SurfaceInsideTest(const SurfaceSet& s) {
    Bounds3 box;
    for (const Surface& f : s.surfaces)
        for (const auto& t : f.tris) {
            tris_.push_back({f.points[t[0]], f.points[t[1]], f.points[t[2]]});
            for (int k = 0; k < 3; ++k) box.extend(f.points[t[k]]);
        }
    n_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(tris_.size()) / 2)));
    y0_ = box.lo.y, z0_ = box.lo.z;
    hy_ = std::max((box.hi.y - box.lo.y) / n_, 1e-300);
    hz_ = std::max((box.hi.z - box.lo.z) / n_, 1e-300);
    std::vector<std::vector<int32_t>> buckets(static_cast<std::size_t>(n_) * n_);
    for (std::size_t t = 0; t < tris_.size(); ++t) {
        const Tri& r = tris_[t];
        int y1 = bucket_y(std::min({r.a.y, r.b.y, r.c.y})),
            y2 = bucket_y(std::max({r.a.y, r.b.y, r.c.y}));
        int z1 = bucket_z(std::min({r.a.z, r.b.z, r.c.z})),
            z2 = bucket_z(std::max({r.a.z, r.b.z, r.c.z}));
        for (int z = z1; z <= z2; ++z)
            for (int y = y1; y <= y2; ++y)
                buckets[static_cast<std::size_t>(z) * n_ + y].push_back(static_cast<int32_t>(t));
    }
    start_.push_back(0);
    for (const auto& b : buckets) {
        items_.insert(items_.end(), b.begin(), b.end());
        start_.push_back(static_cast<int64_t>(items_.size()));
    }
}

// Monotone in y (and z), so a bounding box containing q's (y, z) covers q's bucket.
int SurfaceInsideTest::bucket_y(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - y0_) / hy_)), 0, n_ - 1);
}
int SurfaceInsideTest::bucket_z(double z) const {
    return std::clamp(static_cast<int>(std::floor((z - z0_) / hz_)), 0, n_ - 1);
}

int SurfaceInsideTest::operator()(const Vec3& q) const {
    ExactContext ctx;
    int crossings = 0;
    const Vec2 Q{q.y, q.z};
    const std::size_t b = static_cast<std::size_t>(bucket_z(q.z)) * n_ + bucket_y(q.y);
    for (int64_t k = start_[b]; k < start_[b + 1]; ++k) {
        const Tri& t = tris_[static_cast<std::size_t>(items_[k])];
        const Vec3 &a = t.a, &bb = t.b, &c = t.c;
        if (q.y < std::min({a.y, bb.y, c.y}) || q.y > std::max({a.y, bb.y, c.y}) ||
            q.z < std::min({a.z, bb.z, c.z}) || q.z > std::max({a.z, bb.z, c.z}) ||
            q.x > std::max({a.x, bb.x, c.x}))
            continue;
        const Vec2 A{a.y, a.z}, B{bb.y, bb.z}, C{c.y, c.z};
        int n = to_int(orient2d(A, B, C, ctx));
        int e[3] = {to_int(orient2d(A, B, Q, ctx)), to_int(orient2d(B, C, Q, ctx)),
                    to_int(orient2d(C, A, Q, ctx))};
        if (n == 0) { // edge-on to the ray: undecided only when q's line meets it
            if (e[0] == 0 || e[1] == 0 || e[2] == 0) return 0;
            continue;
        }
        bool outside = e[0] == -n || e[1] == -n || e[2] == -n;
        if (outside) continue;
        bool on_edge = e[0] == 0 || e[1] == 0 || e[2] == 0;
        int o = to_int(orient3d(a, bb, c, q, ctx)); // the plane is hit at t > 0 iff o = -n
        if (o == 0) return 0;
        if (o == n) continue;
        if (on_edge) return 0;
        ++crossings;
    }
    return crossings % 2 ? 1 : -1;
}

int inside_surfaces(const SurfaceSet& s, const Vec3& q) {
    return SurfaceInsideTest(s)(q);
}

Mesh make_nonconvex(const NonconvexParams& p, const Limits& limits) {
    check_params(kName, nonconvex_specs(), to_values(p));
    SurfaceSet set = make_surfaces(p.shape, p.resolution, p.seed);
    TetgenOutput out;
    std::vector<uint8_t> keep;
    if (p.mesher == Mesher::delaunay) {
        const SurfaceInsideTest inside(set);
        TetgenInput in;
        in.points = delaunay_points(p, set, inside, limits);
        out = run_tetgen(kName, in, "", limits.max_points);
        for (const auto& t : out.tets) {
            Vec3 g =
                0.25 * (out.points[t[0]] + out.points[t[1]] + out.points[t[2]] + out.points[t[3]]);
            keep.push_back(inside(g) == 1);
        }
    } else {
        std::string sw = p.mesher == Mesher::plc ? "p" : "pq" + format_number(p.ratio);
        TetgenInput in = plc_input(set);
        // Every surface triangle is a face of one tetrahedron and a tetrahedron has four faces,
        // and TetGen keeps every input point: a lower bound of the result, checked before
        // TetGen runs (parameters far over the limits cost seconds of TetGen otherwise).
        const uint64_t at_least = (in.facets.size() + 3) / 4;
        check_mesh_size(kName, in.points.size(), at_least, 4 * at_least, limits);
        out = run_tetgen(kName, in, sw, limits.max_points);
        keep.assign(out.tets.size(), 1);
    }
    if (out.zero_volume > 0)
        throw UsageError("gen nonconvex: TetGen returned " + std::to_string(out.zero_volume) +
                         " zero-volume tetrahedra; try another seed");
    Mesh m = assemble(out, keep, p.seed, limits);
    if (m.num_cells() == 0)
        throw UsageError("gen nonconvex: no tetrahedron lies inside the surface; add points");
    finish_mesh(m, kName, p.seed, "generated: smooth function of the position");
    return m;
}

FamilyInfo nonconvex_family() {
    FamilyInfo f{kName,
                 "tori, bent tubes, lobed blobs, nested shells (OpenMesh) meshed by TetGen",
                 "A random closed surface built with OpenMesh: a torus with a wavy tube, a tube "
                 "bent along 200..300 degrees of a rising arc with flat caps, a star-shaped blob "
                 "of narrow lobes with deep valleys between them, or nested shells (a blob, a "
                 "cavity inside it, and a core inside the cavity). mesher=delaunay: TetGen's "
                 "Delaunay tetrahedralization of the jittered surface vertices and `points` random "
                 "inner points (no PLC), carved by dropping the tetrahedra whose centroid is not "
                 "inside the surfaces (exact ray parity): a subset of a Delaunay "
                 "tetrahedralization, hence acyclic from every view. mesher=plc: TetGen's "
                 "constrained Delaunay tetrahedralization of the surfaces ('p'); mesher=quality: "
                 "with quality refinement ('pq' ratio). The scalar is a smooth function of the "
                 "position in [0.1, 0.9].",
                 "the surface's shape parameters, the jitter and the inner points",
                 nonconvex_specs(),
                 &make_from_values};
    f.truth = &nonconvex_truth;
    f.truth_doc = "acyclic from every view with mesher=delaunay, unknown otherwise";
    return f;
}

} // namespace vo::families
