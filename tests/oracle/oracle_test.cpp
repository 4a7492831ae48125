// The oracle against literal fixtures and against the exact brute force on small random meshes.
#include "fixtures.h"
#include "raster/ray_hit.h"

#include <gtest/gtest.h>

using namespace vo;
using namespace vo::testing;

namespace {

struct Traced {
    PixelLists lists;
    Agreement agreement;
};

Traced trace_and_compare(const Mesh& m, const View& v, OracleOptions opt = {},
                         unsigned threads = 2) {
    Topology topo(m);
    topo.validate();
    Oracle oracle(m, topo, opt);
    Camera cam(v);
    Traced t{oracle.trace(cam, threads), {}};
    t.lists.validate(static_cast<int64_t>(m.num_cells()));
    EXPECT_EQ(oracle.validate_exact(t.lists, cam), 0);
    BruteForce bf(m, topo);
    t.agreement = compare_with_brute(oracle, t.lists, bf, cam);
    EXPECT_EQ(t.agreement.mismatches, 0) << t.agreement.first;
    return t;
}

} // namespace

TEST(Oracle, TwoTetsSharingAFaceSeenFromAbove) {
    Mesh m = two_tets_sharing_face();
    View v = ortho_view({0.25, 0.25, 5}, {0.25, 0.25, 0}, 9, 9, 1.2, {0, 1, 0});
    Traced t = trace_and_compare(m, v);
    // The centre ray (0.25, 0.25) goes down through cell 0 (upper), then cell 1.
    auto centre = t.lists.pixel(4, 4);
    ASSERT_EQ(centre.size(), 2u);
    EXPECT_EQ(centre[0].cell, 0);
    EXPECT_EQ(centre[1].cell, 1);
    EXPECT_EQ(centre[0].t_out, centre[1].t_in); // the shared triangle, bit-identical
    EXPECT_LT(centre[0].t_in, centre[0].t_out);
    EXPECT_GT(t.agreement.segments, 20);
}

TEST(Oracle, EntryAndExitValuesAreRayTriangleHits) {
    Mesh m = two_tets_sharing_face();
    Topology topo(m);
    Oracle oracle(m, topo);
    Camera cam(perspective_view({0.3, 0.2, 4}, {0.25, 0.25, 0}, 7, 7, 20));
    PixelLists lists = oracle.trace(cam, 1);
    int checked = 0;
    for (std::size_t p = 0; p < lists.offsets.size() - 1; ++p) {
        auto segs = lists.at(p);
        auto ends = lists.ends_at(p);
        for (std::size_t k = 0; k < segs.size(); ++k) {
            SegmentEnd e = decode_end(ends[k].in);
            ASSERT_EQ(e.kind, SegmentEnd::Kind::plane);
            auto ids = oracle.triangle(e.tri);
            std::sort(ids.begin(), ids.end());
            Ray r = cam.pixel_ray(static_cast<int>(p % 7), static_cast<int>(p / 7));
            const auto& P = m.points;
            RayHit h = ray_triangle_hit(r, P[ids[0]], P[ids[1]], P[ids[2]], m.point_scalars[ids[0]],
                                        m.point_scalars[ids[1]], m.point_scalars[ids[2]]);
            EXPECT_EQ(h.t, segs[k].t_in);
            EXPECT_EQ(h.s, segs[k].s_in);
            ++checked;
        }
    }
    EXPECT_GT(checked, 10);
}

TEST(Oracle, TwoDisjointTetsNearestFirst) {
    Mesh m = two_disjoint_tets();
    // Looking along +x: the ray at y = z = 0.1 meets tet 0 first, then tet 1.
    View v = ortho_view({-5, 0.1, 0.1}, {0, 0.1, 0.1}, 1, 1, 0.5);
    Traced t = trace_and_compare(m, v);
    auto segs = t.lists.pixel(0, 0);
    ASSERT_EQ(segs.size(), 2u);
    EXPECT_EQ(segs[0].cell, 0);
    EXPECT_EQ(segs[1].cell, 1);
    EXPECT_LT(segs[0].t_out, segs[1].t_in);
}

TEST(Oracle, CubeOfFiveAndSixTetsAgreeWithBruteForce) {
    std::mt19937_64 rng(7);
    for (const Mesh& m : {cube_five_tets(), cube_six_tets()}) {
        for (int k = 0; k < 6; ++k) trace_and_compare(m, random_view(m.bounds(), rng, 12, 10));
    }
}

TEST(Oracle, RandomJitteredGridsAgreeWithBruteForce) {
    std::mt19937_64 rng(11);
    for (int k = 0; k < 6; ++k) {
        Mesh m = tet_grid(2, 2, 2, 0.3, 100 + static_cast<uint64_t>(k));
        Traced t = trace_and_compare(m, random_view(m.bounds(), rng, 10, 10));
        EXPECT_EQ(t.lists.stats.winding_inconsistent, 0u);
    }
}

TEST(Oracle, GeneralAlgorithmAgreesOnConvexCells) {
    std::mt19937_64 rng(12);
    OracleOptions opt;
    opt.force_general = true;
    for (int k = 0; k < 4; ++k) {
        Mesh m = tet_grid(2, 2, 1, 0.25, 200 + static_cast<uint64_t>(k));
        Traced t = trace_and_compare(m, random_view(m.bounds(), rng, 10, 10), opt);
        EXPECT_GT(t.lists.stats.general_tests, 0u);
    }
}

TEST(Oracle, DegenerateCellIsNeverMet) {
    Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}});
    m.add_cell(CellType::tetra, {0, 1, 2, 3});
    m.add_cell(CellType::tetra, {0, 1, 2, 4}); // flat: all four points in z = 0
    Traced t = trace_and_compare(m, ortho_view({0.2, 0.2, 5}, {0.2, 0.2, 0}, 8, 8, 1.5, {0, 1, 0}));
    for (const CellSegment& s : t.lists.segments) EXPECT_EQ(s.cell, 0);
}

TEST(Oracle, EmptyMeshGivesEmptyLists) {
    Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 2, 0}});
    m.add_cell(CellType::tetra, {0, 1, 2, 3}); // flat
    Topology topo(m);
    Oracle oracle(m, topo);
    PixelLists lists =
        oracle.trace(Camera(ortho_view({0.3, 0.3, 4}, {0.3, 0.3, 0}, 4, 4, 2, {0, 1, 0})), 2);
    lists.validate(1);
    EXPECT_TRUE(lists.segments.empty());
    EXPECT_EQ(lists.stats.rays, 16u);
}

// The walk steps tetrahedra from their one-line records (oracle/tet_links.h) and any other cell
// from CellTable: a ray through tet -> pyramid -> tet -> tet crosses both kinds of hand-over (a
// tetrahedron's record naming a non-tetrahedron neighbour, a pyramid handing its exit to a
// tetrahedron). The lists agree with the brute force and, value for value, with the candidate
// test that does not walk.
TEST(Oracle, WalkBetweenTetrahedraAndAPyramidAgreesWithTheCandidateTest) {
    Mesh m = mesh_of({{0, 0, 0},     // 0: the pyramid's base square, z = 0
                      {1, 0, 0},     // 1
                      {1, 1, 0},     // 2
                      {0, 1, 0},     // 3
                      {0.5, 0.5, 1}, // 4: its apex
                      {0.5, -1, 0.4},
                      {0.5, 2, 0.4},
                      {0.6, 2.8, 0.9}});
    m.add_cell(CellType::pyramid, {0, 1, 2, 3, 4});
    m.add_cell(CellType::tetra, {0, 1, 4, 5}); // on the side y = 0
    m.add_cell(CellType::tetra, {3, 2, 4, 6}); // on the side y = 1
    m.add_cell(CellType::tetra, {2, 4, 6, 7}); // behind that one
    for (const View& v : {ortho_view({0.5, -3, 0.3}, {0.5, 0, 0.3}, 13, 11, 1.2),
                          perspective_view({0.45, -4, 0.5}, {0.5, 1, 0.4}, 15, 12, 25),
                          ortho_view({0.55, 5, 0.45}, {0.55, 0, 0.45}, 12, 9, 1.3)}) {
        Traced walked = trace_and_compare(m, v, {}, 1);
        OracleOptions no_walk;
        no_walk.walk = false;
        Traced tested = trace_and_compare(m, v, no_walk, 1);
        EXPECT_GT(walked.lists.stats.walk_steps, walked.lists.stats.rays / 4);
        EXPECT_EQ(walked.lists.stats.walk_fallbacks, 0u);
        ASSERT_EQ(walked.lists.offsets, tested.lists.offsets);
        for (std::size_t k = 0; k < walked.lists.segments.size(); ++k) {
            const CellSegment &a = walked.lists.segments[k], &b = tested.lists.segments[k];
            EXPECT_EQ(a.cell, b.cell);
            EXPECT_EQ(a.t_in, b.t_in);
            EXPECT_EQ(a.t_out, b.t_out);
            EXPECT_EQ(a.s_in, b.s_in);
            EXPECT_EQ(a.s_out, b.s_out);
        }
    }
}
