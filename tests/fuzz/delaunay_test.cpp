// Ground truth without the oracle: the meshes the families call Delaunay (hence acyclic) have
// empty circumspheres, checked exactly with GMP integers (exact_insphere.h).
#include "core/error.h"
#include "exact_insphere.h"
#include "families/registry.h"
#include "families/rng.h"
#include "families/stiff.h"

#include <gtest/gtest.h>

#ifdef VISORDER_HAVE_TETGEN
#include "families/tetgen/tetgen_run.h"
#endif
#if defined(VISORDER_HAVE_TETGEN) && defined(VISORDER_HAVE_OPENMESH)
#include "families/nonconvex/nonconvex.h"
#endif

using namespace vo;
using namespace vo::families;

TEST(ExactInsphere, LiteralFixtures) {
    const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, 1};
    EXPECT_EQ(test::insphere_exact(a, b, c, d, {0.5, 0.5, 0.5}), -1); // the circumcentre
    EXPECT_EQ(test::insphere_exact(a, b, c, d, {5, 5, 5}), 1);
    EXPECT_EQ(test::insphere_exact(a, b, c, d, {1, 1, 1}), 0); // on the sphere
    EXPECT_EQ(test::insphere_exact(a, c, b, d, {1, 1, 1}), 0); // orientation does not matter
    EXPECT_EQ(test::insphere_exact(a, c, b, d, {0.5, 0.5, 0.5}), -1);
    // One ulp off the sphere, and coordinates at very different scales.
    const Vec3 off{1, 1, 1 + 0x1.0p-52};
    EXPECT_EQ(test::insphere_exact(a, b, c, d, off), 1);
    EXPECT_EQ(test::insphere(a, b, c, d, off), 1);
    EXPECT_EQ(test::insphere_exact(1e-9 * a, 1e-9 * b, 1e-9 * c, 1e-9 * d, 1e-9 * off), 1);
    EXPECT_EQ(test::insphere(a, b, c, d, {1, 1, 1 - 0x1.0p-53}), -1);
}

TEST(StiffDelaunay, SliverBipyramidsAreDelaunay) {
    for (double angle : {1e-4, 1e-2, 1.0, 10.0})
        for (uint64_t seed : {1, 2, 3}) {
            StiffParams p;
            p.shape = StiffParams::Shape::sliver, p.angle = angle, p.count = 3, p.seed = seed;
            Mesh m = make_stiff(p);
            for (int k = 0; k < p.count; ++k) {
                // Each bipyramid: 6 points, 5 tetrahedra, Delaunay among its own points (the
                // slots separate the bipyramids).
                Mesh one;
                one.points.assign(m.points.begin() + 6 * k, m.points.begin() + 6 * k + 6);
                for (int c = 0; c < 5; ++c) {
                    auto ids = m.cell(static_cast<std::size_t>(5 * k + c));
                    one.add_cell(CellType::tetra,
                                 {ids[0] - 6 * k, ids[1] - 6 * k, ids[2] - 6 * k, ids[3] - 6 * k});
                }
                test::DelaunayReport r = test::check_delaunay(one, one.points);
                EXPECT_EQ(r.tets, 5);
                EXPECT_EQ(r.inside, 0) << angle << " seed " << seed;
                EXPECT_EQ(r.cospherical, 0) << angle << " seed " << seed;
            }
        }
}

#ifdef VISORDER_HAVE_TETGEN
// TetGen's point-set mode (no 'p', no added points) gives a true Delaunay tetrahedralization.
TEST(TetgenDelaunay, PointSetModeIsDelaunay) {
    Rng rng(5);
    TetgenInput in;
    for (int i = 0; i < 120; ++i)
        in.points.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
    TetgenOutput out = run_tetgen("test", in, "", 1000000);
    ASSERT_EQ(out.points.size(), in.points.size()); // no Steiner points
    Mesh m;
    m.points = out.points;
    for (const auto& t : out.tets) m.add_cell(CellType::tetra, {t[0], t[1], t[2], t[3]});
    test::DelaunayReport r = test::check_delaunay(m, in.points);
    EXPECT_GT(r.tets, 300);
    EXPECT_EQ(r.inside, 0);
    EXPECT_EQ(r.cospherical, 0);
    EXPECT_EQ(out.zero_volume, 0);
}

TEST(TetgenDelaunay, BadInputIsRefusedBeforeTetgenSeesIt) {
    auto refused = [](TetgenInput in, const char* switches, const std::string& what) {
        try {
            run_tetgen("test", in, switches, 1000000);
            ADD_FAILURE() << what << " was accepted";
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    TetgenInput in;
    in.points = {{0, 0, 0}, {1, 1, 0}, {0, 1, 1}};
    refused(in, "", "fewer than 4 points");
    in.points = {{0, 0, 0}, {1, 0, 1}, {0, 1, 1}, {1, 1, 2}, {2, 3, 5}}; // the plane z = x + y
    refused(in, "", "all points in a plane");
    in.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    refused(in, "", "a flat bounding box");
    in.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
    refused(in, "", "duplicate points");
    in.points.pop_back();
    in.facets = {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 2, 9}};
    refused(in, "p", "refers to point 9");
    in.facets = {{0, 1, 2}, {0, 1, 3}}; // an open surface
    refused(in, "p", "no tetrahedra");
    in.facets = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}; // closed: accepted
    EXPECT_EQ(run_tetgen("test", in, "p", 100).tets.size(), 1u);
}

// Campaign seed 31337 (--images, sizes 7,33,64,101): a TetGen child's assertion message went to
// the campaign's standard error between its lines; it is now folded into the one-line error.
TEST(Tetgen, AssertionMessageIsShortenedForTheOneLineError) {
    EXPECT_EQ(
        tetgen_assertion_text("visorder: /build/tetgen-OiFYxe/tetgen-1.5.0/tetgen.cxx:11026: "
                              "tetgenmesh::locateresult tetgenmesh::locate(tetgenmesh::point, "
                              "tetgenmesh::triface*): Assertion `searchtet->ver != 4' failed.\n"),
        "tetgen.cxx:11026: Assertion `searchtet->ver != 4' failed.");
    EXPECT_EQ(tetgen_assertion_text(""), "");
    EXPECT_EQ(tetgen_assertion_text("Segmentation fault\nAssertion in tetgen.cxx:1"), "");
}
#endif

#if defined(VISORDER_HAVE_TETGEN) && defined(VISORDER_HAVE_OPENMESH)
// The carved delaunay variant: every kept tetrahedron's circumsphere is empty of every point.
TEST(NonconvexDelaunay, CarvedMeshesHaveEmptyCircumspheres) {
    for (SurfaceShape shape : {SurfaceShape::torus, SurfaceShape::shells}) {
        NonconvexParams p;
        p.shape = shape, p.resolution = 5, p.points = 40, p.seed = 3;
        Mesh m = make_nonconvex(p);
        test::DelaunayReport r = test::check_delaunay(m, m.points);
        EXPECT_GT(r.tets, 100);
        EXPECT_EQ(r.inside, 0);
        EXPECT_EQ(r.cospherical, 0);
        EXPECT_TRUE(generate_case("nonconvex", {{"resolution", "5"}}, 3).truth.kind ==
                    Acyclicity::acyclic);
    }
}
#endif
