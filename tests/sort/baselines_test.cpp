// The baseline sorters (sort/baselines.h): MPVONC, centroid, centroid-vtk, power. Every order is
// a permutation; MPVO, MPVONC and SXMPVO agree with the brute-force checker on convex meshes;
// the heuristics fail where the paper says they do (Fig. 8: occlusion across ray-gaps); the
// power sort is exact on strictly Delaunay meshes (checked exactly with rationals) and fails on
// non-Delaunay ones.
#include "common/brute_force.h"
#include "common/test_meshes.h"
#include "core/error.h"
#include "families/helix.h"
#include "families/registry.h"
#include "families/slabs.h"
#include "mesh/io/mesh_io.h"
#include "predicates/reference.h"
#include "sort/baselines.h"
#include "sort/sxmpvo.h"

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <random>

using namespace vo;
using vo::test::brute_force_check;

namespace {

const std::vector<std::string> kBaselines = {"mpvonc", "centroid", "centroid-vtk", "power"};

View look(Vec3 eye, Vec3 target, int w = 40, int h = 36, double fovy = 40, Vec3 up = {0, 0, 1}) {
    View v;
    v.width = w, v.height = h, v.eye = eye, v.target = target, v.up = up, v.fovy_deg = fovy;
    return v;
}

View ortho(Vec3 eye, Vec3 target, double height, int w = 40, int h = 36, Vec3 up = {0, 0, 1}) {
    View v = look(eye, target, w, h, 40, up);
    v.projection = Projection::orthographic;
    v.ortho_height = height;
    return v;
}

test::BruteCheck check(const std::string& sorter, const Topology& topo, const View& v) {
    Camera cam(v);
    SortResult r = make_sorter(sorter, topo)->sort(cam, {});
    validate_order(r.order, topo.num_cells());
    return brute_force_check(topo, cam, r.order);
}

// A few views of a box: perspective from outside, orthographic, and an eye inside.
std::vector<View> views_of(const Bounds3& b, std::mt19937& rng, int count, int w = 40, int h = 36) {
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<View> views;
    for (int k = 0; k < count; ++k) {
        Vec3 dir = normalize(Vec3{U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5});
        if (k % 3 == 2) {
            Vec3 eye =
                b.lo + Vec3{U(rng) * b.extent().x, U(rng) * b.extent().y, U(rng) * b.extent().z};
            views.push_back(look(eye, eye + dir, w, h, 70));
        } else if (k % 3 == 1) {
            views.push_back(
                ortho(b.center() - 2.0 * b.diagonal() * dir, b.center(), b.diagonal(), w, h));
        } else {
            views.push_back(look(b.center() - 2.0 * b.diagonal() * dir, b.center(), w, h, 35));
        }
    }
    return views;
}

// The body-centred cubic tetrahedralization of an n^3 block of unit cubes: for every pair of
// face-adjacent cube centres, the four tets spanned by both centres and an edge of their shared
// square. The BCC lattice's Delaunay tetrahedralization (each Voronoi vertex of its truncated
// octahedra is equidistant from exactly four lattice points), so strictly Delaunay, and so is
// any subset of its cells; `jitter` moves every point by up to that much per coordinate.
Mesh bcc_mesh(int n, double jitter, uint32_t seed) {
    Mesh m;
    m.source = "bcc";
    auto corner = [n](int i, int j, int k) {
        return static_cast<int32_t>(i + (n + 1) * (j + (n + 1) * k));
    };
    auto centre = [n](int i, int j, int k) {
        return static_cast<int32_t>((n + 1) * (n + 1) * (n + 1) + i + n * (j + n * k));
    };
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) m.points.push_back({double(i), double(j), double(k)});
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) m.points.push_back({i + 0.5, j + 0.5, k + 0.5});
    static const int square[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    for (int a = 0; a < 3; ++a)
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    int c[3] = {i, j, k};
                    if (c[a] + 1 >= n) continue;
                    int d[3] = {i, j, k};
                    ++d[a];
                    const int b = (a + 1) % 3, e = (a + 2) % 3;
                    for (int s = 0; s < 4; ++s) {
                        int32_t ids[4] = {centre(c[0], c[1], c[2]), centre(d[0], d[1], d[2]), 0, 0};
                        for (int t = 0; t < 2; ++t) {
                            int p[3];
                            p[a] = c[a] + 1, p[b] = c[b] + square[s + t][0],
                            p[e] = c[e] + square[s + t][1];
                            ids[2 + t] = corner(p[0], p[1], p[2]);
                        }
                        const auto& P = m.points;
                        auto at = [&](int q) { return P[static_cast<std::size_t>(ids[q])]; };
                        if (dot(cross(at(1) - at(0), at(2) - at(0)), at(3) - at(0)) < 0)
                            std::swap(ids[2], ids[3]);
                        m.add_cell(CellType::tetra, {ids[0], ids[1], ids[2], ids[3]});
                    }
                }
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-jitter, jitter);
    if (jitter > 0)
        for (Vec3& p : m.points) p += Vec3{U(rng), U(rng), U(rng)};
    return m;
}

// Exact (rationals): the number of (tet, vertex) pairs with a mesh vertex other than the tet's
// own inside or on its circumsphere; 0 means strictly Delaunay.
int64_t delaunay_defects(const Mesh& m) {
    using test::Q3;
    int64_t defects = 0;
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
        auto ids = m.cell(c);
        Q3 p0 = test::q3(m.points[static_cast<std::size_t>(ids[0])]);
        Q3 q[3];
        for (int i = 0; i < 3; ++i)
            q[i] = test::q3(m.points[static_cast<std::size_t>(ids[i + 1])]) - p0;
        mpq_class den = 2 * test::dot(q[0], test::cross(q[1], q[2]));
        Q3 x;
        for (int i = 0; i < 3; ++i) {
            Q3 w = test::cross(q[(i + 1) % 3], q[(i + 2) % 3]);
            mpq_class s = test::dot(q[i], q[i]);
            x = {x.x + s * w.x, x.y + s * w.y, x.z + s * w.z};
        }
        x = {x.x / den, x.y / den, x.z / den};
        for (std::size_t v = 0; v < m.num_points(); ++v) {
            if (std::find(ids.begin(), ids.end(), static_cast<int32_t>(v)) != ids.end()) continue;
            Q3 d = test::q3(m.points[v]) - p0;
            Q3 dx = d - x;
            if (test::dot(dx, dx) <= test::dot(x, x)) ++defects; // power <= 0
        }
    }
    return defects;
}

// An nx x ny x nz grid of unit cubes as hexahedra (cospherical vertices), keep(i, j, k) choosing.
Mesh hex_grid(int nx, int ny, int nz, std::function<bool(int, int, int)> keep = nullptr) {
    Mesh m;
    m.source = "hex_grid";
    auto id = [&](int i, int j, int k) {
        return static_cast<int32_t>(i + (nx + 1) * (j + (ny + 1) * k));
    };
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) m.points.push_back({double(i), double(j), double(k)});
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                if (!keep || keep(i, j, k))
                    m.add_cell(CellType::hexahedron,
                               {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                                id(i, j + 1, k + 1)});
    return m;
}

std::map<std::string, std::string> small_params(const std::string& family) {
    if (family == "slabs") return {{"nx", "4"}, {"ny", "3"}, {"nz", "6"}, {"gaps", "2"}};
    if (family == "helix") return {{"cells", "3000"}, {"turns", "2"}};
    if (family == "spheres") return {{"count", "2"}, {"layers", "2"}};
    return {};
}

} // namespace

// ---- the radix order -----------------------------------------------------------------------

TEST(DecreasingOrder, LiteralKeysTiesAndSpecialValues) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> keys = {1, 3, 3, -0.0, 0.0, nan, -2, 3, -1e300, 1e-300};
    EXPECT_EQ(order_by_decreasing(keys), (std::vector<int32_t>{1, 2, 7, 0, 9, 3, 4, 6, 8, 5}));
    EXPECT_TRUE(order_by_decreasing({}).empty());
    EXPECT_EQ(order_by_decreasing({42.0}), (std::vector<int32_t>{0}));
}

// Seeded property test against std::stable_sort: many ties, keys sharing high digits, keys
// equal as floats but not as doubles.
TEST(DecreasingOrder, MatchesStableSort) {
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 8; ++trial) {
        std::size_t n = 1 + rng() % 50000;
        std::vector<double> keys(n);
        std::uniform_real_distribution<double> U(trial % 2 ? 1000.0 : -1e6,
                                                 trial % 2 ? 1001.0 : 1e6);
        for (double& k : keys) {
            if (trial < 4)
                k = U(rng);
            else if (trial < 6)
                k = double(rng() % 37); // many exact ties
            else
                k = 1.0 + double(rng() % 5000) * 0x1p-40; // equal as floats, not as doubles
        }
        std::vector<int32_t> expect(n);
        for (std::size_t i = 0; i < n; ++i) expect[i] = static_cast<int32_t>(i);
        std::stable_sort(expect.begin(), expect.end(), [&](int32_t a, int32_t b) {
            return keys[static_cast<std::size_t>(a)] > keys[static_cast<std::size_t>(b)];
        });
        std::size_t scratch = 0;
        EXPECT_EQ(order_by_decreasing(keys, &scratch), expect) << "trial " << trial;
        EXPECT_GE(scratch, 12 * n);
    }
}

// ---- power spheres -------------------------------------------------------------------------

TEST(PowerSphere, TetCubePyramidWedgeAndDegenerate) {
    Mesh m;
    m.points = {{0.5, 0.5, 0.5}, {0.5, 0.5, 1.5}, {0, 0, 1}, {1, 0, 1}}; // a BCC tet
    m.add_cell(CellType::tetra, {0, 1, 2, 3});
    PowerSphere s = power_sphere(m, 0, false);
    EXPECT_EQ(s.centre, (Vec3{0.5, 0.25, 1})); // dyadic: computed exactly
    EXPECT_EQ(s.radius2, 0.3125);

    Mesh cube = hex_grid(1, 1, 1);
    s = power_sphere(cube, 0, false);
    EXPECT_NEAR(length(s.centre - Vec3{0.5, 0.5, 0.5}), 0, 1e-14);
    EXPECT_NEAR(s.radius2, 0.75, 1e-14);

    Mesh pw; // a square pyramid and a triangular prism inscribed in spheres about the origin
    pw.points = {{1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}, {1, -1, 0}, {0, 0, std::sqrt(2.0)}};
    pw.add_cell(CellType::pyramid, {0, 1, 2, 3, 4});
    const double h = 0.5, c3 = std::sqrt(3.0) / 2;
    for (double z : {-h, h})
        pw.points.insert(pw.points.end(), {{1, 0, z}, {-0.5, c3, z}, {-0.5, -c3, z}});
    pw.add_cell(CellType::wedge, {5, 6, 7, 8, 9, 10});
    s = power_sphere(pw, 0, false);
    EXPECT_NEAR(max_abs(s.centre), 0, 1e-14);
    EXPECT_NEAR(s.radius2, 2, 1e-14);
    s = power_sphere(pw, 1, false);
    EXPECT_NEAR(max_abs(s.centre), 0, 1e-14);
    EXPECT_NEAR(s.radius2, 1 + h * h, 1e-14);

    Mesh flat; // degenerate: the point sphere at the vertex centroid
    flat.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    flat.add_cell(CellType::tetra, {0, 1, 2, 3});
    s = power_sphere(flat, 0, true);
    EXPECT_EQ(s.centre, (Vec3{0.5, 0.5, 0}));
    EXPECT_EQ(s.radius2, 0);
    EXPECT_EQ(power_sphere(flat, 0, false).radius2, 0); // singular in double: the same fallback
}

// ---- every sorter --------------------------------------------------------------------------

TEST(Baselines, RegisteredByName) {
    Mesh m = test::two_tets();
    Topology topo(m);
    for (const std::string& name : kBaselines) {
        auto names = sorter_names();
        EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
        auto s = make_sorter(name, topo);
        EXPECT_EQ(s->name(), name);
        EXPECT_FALSE(s->guarantee().empty());
    }
    EXPECT_THROW(make_sorter("bogus", topo), UsageError);
}

namespace {

// Every sorter's order of every view is a permutation, the same on one thread and two.
void expect_permutations(const Topology& topo, const std::vector<View>& views,
                         const std::string& what) {
    for (const View& v : views) {
        Camera cam(v);
        for (const std::string& name : sorter_names()) {
            auto s = make_sorter(name, topo);
            SortOptions two;
            two.threads = 2;
            SortResult r = s->sort(cam, {}), again = s->sort(cam, two);
            validate_order(r.order, topo.num_cells());
            EXPECT_EQ(r.order, again.order) << what << " " << name;
            EXPECT_EQ(r.stats.n, static_cast<int64_t>(topo.num_cells()));
            EXPECT_GT(r.stats.peak_bytes, 4 * topo.num_cells());
            EXPECT_GE(r.stats.times.total(), 0.0);
            if (name == "centroid" || name == "centroid-vtk" || name == "power") {
                EXPECT_FALSE(r.cyclic());
            }
        }
    }
}

} // namespace

// Every family, from perspective, orthographic and inside views.
TEST(Baselines, PermutationsOnEveryFamily) {
    std::mt19937 rng(17);
    for (const auto& fam : families::registry()) {
        Mesh m = families::generate(fam.name, small_params(fam.name), 3);
        Topology topo(m);
        expect_permutations(topo, views_of(m.bounds(), rng, 3), fam.name);
    }
}

// Real data: spx (../shared/data/spx.inp) has a degenerate cell and mixed orientations.
TEST(Baselines, PermutationsOnSpx) {
    std::string path = std::string(VISORDER_SHARED_DATA) + "/spx.inp";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
    Mesh m = read_mesh(path);
    Topology topo(m);
    ASSERT_EQ(topo.report().degenerate, 1);
    std::mt19937 rng(23);
    expect_permutations(topo, views_of(m.bounds(), rng, 3), "spx");
}

// Degenerate (zero-volume) cells have no faces, but every sorter still emits them.
TEST(Baselines, DegenerateCellsAreIncluded) {
    Mesh m = test::two_tets();
    m.points.push_back({0.5, 0.5, 0}); // (0 1 5 2) is flat, in z = 0
    m.add_cell(CellType::tetra, {0, 1, 5, 2});
    m.add_cell(CellType::tetra, {3, 3, 1, 2}); // a repeated vertex
    Topology topo(m);
    ASSERT_EQ(topo.report().degenerate, 2);
    for (const std::string& name : kBaselines)
        for (const View& v : {look({0.3, 0.3, 6}, {0.3, 0.3, 0}, 32, 32, 30, {0, 1, 0}),
                              ortho({0.3, 0.3, -6}, {0.3, 0.3, 0}, 3, 32, 32, {0, 1, 0})}) {
            SortResult r = make_sorter(name, topo)->sort(Camera(v), {});
            validate_order(r.order, 4);
            EXPECT_EQ(check(name, topo, v).violations, 0) << name;
        }
}

// ---- centroid sorts --------------------------------------------------------------------------

TEST(Centroid, StackFromAboveAndBelow) {
    Mesh m = test::tet_stack(5);
    Topology topo(m);
    for (const char* name : {"centroid", "centroid-vtk"}) {
        Camera above(look({0.3, 0.3, 20}, {0.3, 0.3, 0}, 32, 32, 40, {0, 1, 0}));
        Camera below(ortho({0.3, 0.3, -12}, {0.3, 0.3, 8}, 3, 32, 32, {0, 1, 0}));
        EXPECT_EQ(make_sorter(name, topo)->sort(above, {}).order,
                  (std::vector<int32_t>{0, 1, 2, 3, 4}));
        EXPECT_EQ(make_sorter(name, topo)->sort(below, {}).order,
                  (std::vector<int32_t>{4, 3, 2, 1, 0}));
    }
}

// Two mirror-image tets at equal distance tie: the lower index comes first, whatever the order
// of the cells in the mesh.
TEST(Centroid, TiesGoByCellIndex) {
    for (bool swapped : {false, true}) {
        Mesh m;
        m.points = {{2, 0, 0},  {3, 0, 0},  {2, 1, 0},  {2, 0, 1},
                    {-2, 0, 0}, {-3, 0, 0}, {-2, 1, 0}, {-2, 0, 1}};
        m.add_cell(CellType::tetra, swapped ? std::initializer_list<int32_t>{4, 6, 5, 7}
                                            : std::initializer_list<int32_t>{0, 1, 2, 3});
        m.add_cell(CellType::tetra, swapped ? std::initializer_list<int32_t>{0, 1, 2, 3}
                                            : std::initializer_list<int32_t>{4, 6, 5, 7});
        Topology topo(m);
        for (const std::string& name : kBaselines) {
            SortResult r =
                make_sorter(name, topo)
                    ->sort(Camera(look({0, 0.25, 10}, {0, 0.25, 0}, 40, 36, 60, {0, 1, 0})), {});
            EXPECT_EQ(r.order, (std::vector<int32_t>{0, 1})) << name << " " << swapped;
        }
    }
}

// Perspective: "centroid" ranks by distance to the eye, "centroid-vtk" by depth along the view
// direction; a cell far off-axis but shallower separates them. Orthographic: both by depth.
TEST(Centroid, DistanceAndViewDepthDiffer) {
    Mesh m;
    m.points = {{0, 0, 10}, {0.3, 0, 10}, {0, 0.3, 10}, {0, 0, 10.3},
                {6, 0, 9},  {6.3, 0, 9},  {6, 0.3, 9},  {6, 0, 9.3}};
    m.add_cell(CellType::tetra, {0, 1, 2, 3}); // on the axis, depth 10.075
    m.add_cell(CellType::tetra, {4, 5, 6, 7}); // off axis, depth 9.075, distance 10.9
    Topology topo(m);
    Camera persp(look({0, 0, 0}, {0, 0, 1}, 16, 16, 90, {0, 1, 0}));
    Camera par(ortho({0, 0, 0}, {0, 0, 1}, 20, 16, 16, {0, 1, 0}));
    EXPECT_EQ(make_sorter("centroid", topo)->sort(persp, {}).order, (std::vector<int32_t>{1, 0}));
    EXPECT_EQ(make_sorter("centroid-vtk", topo)->sort(persp, {}).order,
              (std::vector<int32_t>{0, 1}));
    EXPECT_EQ(make_sorter("centroid", topo)->sort(par, {}).order, (std::vector<int32_t>{0, 1}));
    EXPECT_EQ(make_sorter("centroid-vtk", topo)->sort(par, {}).order, (std::vector<int32_t>{0, 1}));
}

// ---- MPVONC --------------------------------------------------------------------------------

// Disjoint tets seen from below: MPVO's sinks in index order put the nearest first; MPVONC's
// roots by decreasing centroid distance get it right.
TEST(Mpvonc, StackFromBelowTakesTheFarthestRootFirst) {
    Mesh m = test::tet_stack(5);
    Topology topo(m);
    View v = look({0.3, 0.3, -12}, {0.3, 0.3, 8}, 32, 32, 40, {0, 1, 0});
    SortResult r = make_sorter("mpvonc", topo)->sort(Camera(v), {});
    EXPECT_EQ(r.order, (std::vector<int32_t>{4, 3, 2, 1, 0}));
    EXPECT_EQ(r.stats.sinks, 5);
    EXPECT_EQ(r.stats.arrows, 0);
    EXPECT_FALSE(r.cyclic());
    EXPECT_EQ(check("mpvonc", topo, v).violations, 0);
    EXPECT_GT(check("mpvo", topo, v).violations, 0);
}

// On a convex connected mesh MPVO, MPVONC and SXMPVO are all exact (section 3.2).
TEST(Mpvonc, ConvexGridAgreesWithBruteForce) {
    Mesh m = test::tet_grid(4, 3, 3);
    Topology topo(m);
    ASSERT_TRUE(topo.convex());
    std::mt19937 rng(3);
    int64_t pairs = 0;
    for (const View& v : views_of(m.bounds(), rng, 9)) {
        for (const char* name : {"mpvo", "mpvonc", "sxmpvo"}) {
            auto c = check(name, topo, v);
            EXPECT_EQ(c.violations, 0) << name;
            pairs += c.checked_pairs;
        }
        SortResult r = make_sorter("mpvonc", topo)->sort(Camera(v), {});
        EXPECT_FALSE(r.cyclic());
        EXPECT_GT(r.stats.arrows, 0);
        EXPECT_GT(r.stats.sinks, 0);
    }
    EXPECT_GT(pairs, 10000);
}

namespace {

// The paper's Fig. 8 point: one cell occludes another across a ray-gap, the occluder's roots
// come first, and MPVONC (and the centroid sort) composite it too early; SXMPVO does not.
void expect_heuristics_fail(const Topology& topo, const View& v) {
    auto nc = check("mpvonc", topo, v), cs = check("centroid", topo, v),
         sx = check("sxmpvo", topo, v);
    EXPECT_GT(nc.violations, 0);
    EXPECT_GT(cs.violations, 0);
    EXPECT_EQ(sx.violations, 0);
    ASSERT_FALSE(nc.first.empty());
    // The first wrong pair lies in two components: the error is across a ray-gap.
    EXPECT_NE(topo.component(static_cast<std::size_t>(nc.first[0][2])),
              topo.component(static_cast<std::size_t>(nc.first[0][3])));
}

} // namespace

// A small helix with its tubes 0.1 apart, seen from the side, looking across the tubes.
TEST(Mpvonc, FailsOnHelixAcrossTheTubes) {
    families::HelixParams p;
    p.ring = 2, p.segments = 20, p.turns = 1.5;
    p.inner_radius = 2, p.outer_radius = 3.0, p.tube_radius = 0.45, p.pitch = 1.2;
    Mesh m = families::make_helix(p);
    Topology topo(m);
    ASSERT_EQ(topo.num_components(), 2);
    expect_heuristics_fail(topo, look({0, -10, -2.2}, {0, 0, 0}, 64, 64, 57));
    expect_heuristics_fail(topo, ortho({10, -1, 2.6}, {0, 0, 0}, 10, 64, 64));
}

// Slabs 0.1 cells apart, seen at grazing angles across the gaps.
TEST(Mpvonc, FailsOnSlabsAcrossTheGaps) {
    families::SlabsParams p;
    p.nx = 4, p.ny = 4, p.nz = 6, p.gaps = 2, p.gap_width = 0.1;
    Mesh m = families::make_slabs(p);
    Topology topo(m);
    ASSERT_EQ(topo.num_components(), 3);
    expect_heuristics_fail(topo, look({-8, -6, 2.3}, {0, 0, 0}, 32, 32, 48));
    expect_heuristics_fail(topo, ortho({9, -2, -2.9}, {0, 0, 0}, 8, 32, 32));
}

// ---- power ---------------------------------------------------------------------------------

// Strictly Delaunay meshes (checked exactly): the BCC tetrahedralization, jittered, and cubes
// (carved) give exact orders from every view, eye inside or outside. All three are nonconvex:
// MPVO alone fails on the same views.
TEST(Power, ExactOnStrictlyDelaunayMeshes) {
    std::mt19937 rng(8);
    Mesh bcc = bcc_mesh(3, 0, 1), jittered = bcc_mesh(3, 0.04, 2);
    Mesh cubes =
        hex_grid(4, 3, 3, [](int i, int j, int k) { return (i + 2 * j + 3 * k) % 5 != 0; });
    EXPECT_EQ(bcc.num_cells(), 216u);
    EXPECT_EQ(delaunay_defects(bcc), 0);
    EXPECT_EQ(delaunay_defects(jittered), 0);
    for (const Mesh* m : {&bcc, &jittered, &cubes}) {
        Topology topo(*m);
        topo.validate();
        EXPECT_EQ(topo.report().reoriented, 0);
        EXPECT_FALSE(topo.convex());
        int64_t pairs = 0, mpvo_faults = 0;
        for (const View& v : views_of(m->bounds(), rng, 9)) {
            auto c = check("power", topo, v);
            EXPECT_EQ(c.violations, 0) << m->source;
            pairs += c.checked_pairs;
            mpvo_faults += check("mpvo", topo, v).violations;
        }
        EXPECT_GT(pairs, 5000);
        EXPECT_GT(mpvo_faults, 0) << m->source; // the views do look across ray-gaps
    }
}

// Two flat tets across a face, each apex inside the other's circumsphere: the power order is
// wrong from every view that sees the shared face, on either side.
TEST(Power, WrongOnANonDelaunayPair) {
    Mesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 0.1}, {0.2, 0.2, -0.1}};
    m.add_cell(CellType::tetra, {0, 1, 2, 3});
    m.add_cell(CellType::tetra, {0, 2, 1, 4});
    EXPECT_EQ(delaunay_defects(m), 2);
    Topology topo(m);
    for (double z : {6.0, -6.0}) {
        View v = look({0.3, 0.3, z}, {0.3, 0.3, 0}, 32, 32, 20, {0, 1, 0});
        EXPECT_GT(check("power", topo, v).violations, 50);
        EXPECT_EQ(check("mpvo", topo, v).violations, 0);
    }
}

// A cube split into six Kuhn tets is Delaunay only in the degenerate sense: all six share the
// cube's circumsphere, their powers tie, and the index order is wrong from some view.
TEST(Power, CosphericalTiesAreNotOrdered) {
    Mesh m = test::tet_grid(1, 1, 1);
    Topology topo(m);
    PowerSorter power(topo);
    const auto& s = power.spheres();
    for (const PowerSphere& x : s) EXPECT_EQ(x.radius2, s[0].radius2);
    int64_t bad = 0;
    std::mt19937 rng(4);
    for (const View& v : views_of(m.bounds(), rng, 6)) bad += check("power", topo, v).violations;
    EXPECT_GT(bad, 0);
}
