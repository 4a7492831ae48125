// The `helix` family (paper Fig. 8, Table 1).
#include "core/error.h"
#include "families/helix.h"
#include "mesh_checks.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace vo;
using namespace vo::families;

namespace {

HelixParams small() {
    HelixParams p;
    p.ring = 2, p.segments = 12, p.turns = 1.5, p.seed = 4;
    return p;
}

} // namespace

TEST(Helix, CountsFollowTheLayout) {
    HelixParams p = small();
    HelixLayout l = helix_layout(p);
    EXPECT_EQ(l.ring, 2);
    EXPECT_EQ(l.segments_per_turn, 12);
    EXPECT_EQ(l.segments_total, 18);
    EXPECT_EQ(l.cells, 12 * 4 * 18);
    Mesh m = make_helix(p);
    EXPECT_EQ(static_cast<int64_t>(m.num_cells()), l.cells);
    EXPECT_EQ(m.num_points(), 2u * 9 * 19);
    test::FaceReport f = test::analyse_faces(m);
    EXPECT_EQ(f.exterior_tris, helix_exterior_triangles(l));
    EXPECT_EQ(f.exterior_tris, 2 * (4 * 2 * 18 * 2 + 2 * 4 * 2)); // sides + ends, by hand
    EXPECT_EQ(f.components, 2);
    EXPECT_EQ(f.open_edges, 0);
    EXPECT_EQ(f.same_side_faces, 0);
}

TEST(Helix, ScalarSeparatesTheTubes) {
    Mesh m = make_helix(small());
    std::size_t half = m.num_points() / 2; // inner tube's points first
    for (std::size_t i = 0; i < m.num_points(); ++i) {
        double s = m.point_scalars[i];
        if (i < half) {
            ASSERT_TRUE(s >= 0 && s <= 0.4) << i << " " << s;
        } else {
            ASSERT_TRUE(s >= 0.6 && s <= 1) << i << " " << s;
        }
    }
    // The inner tube's points stay within inner-radius + tube-radius of the axis.
    for (std::size_t i = 0; i < half; ++i)
        EXPECT_LE(std::hypot(m.points[i].x, m.points[i].y), 2.5 + 1e-12);
}

TEST(Helix, TubesAreIntertwinedNotSeparable) {
    // The outer tube's bounding box contains the inner's: no axis-aligned plane separates them.
    Mesh m = make_helix(small());
    Bounds3 inner, outer;
    for (std::size_t i = 0; i < m.num_points(); ++i)
        (i < m.num_points() / 2 ? inner : outer).extend(m.points[i]);
    for (int a = 0; a < 2; ++a) {
        EXPECT_LT(outer.lo[a], inner.lo[a]);
        EXPECT_GT(outer.hi[a], inner.hi[a]);
    }
}

TEST(Helix, PositiveAndDisjointOverManyShapes) {
    for (uint64_t seed = 0; seed < 4; ++seed) {
        HelixParams p;
        p.ring = 1 + static_cast<int>(seed);
        p.segments = 8 + 5 * static_cast<int>(seed);
        p.turns = 0.7 + seed;
        p.inner_radius = 1.2, p.outer_radius = 2.3, p.tube_radius = 0.4, p.pitch = 1.0;
        p.seed = seed;
        Mesh m = make_helix(p);
        EXPECT_EQ(test::count_orientations(m).positive, static_cast<int64_t>(m.num_cells()));
        EXPECT_EQ(test::centroid_overlaps(m), 0) << seed;
    }
}

TEST(Helix, AutomaticLayoutHitsTheTarget) {
    for (int64_t cells : {450000, 1000000, 1500000}) {
        HelixParams p;
        p.cells = cells;
        HelixLayout l = helix_layout(p);
        EXPECT_NEAR(static_cast<double>(l.cells), static_cast<double>(cells), 0.03 * cells);
        EXPECT_GE(l.ring, 8);
    }
}

TEST(Helix, SeedChangesOnlyTheScalar) {
    HelixParams a = small(), b = small();
    b.seed = 99;
    Mesh ma = make_helix(a), mb = make_helix(b);
    EXPECT_EQ(ma.points, mb.points);
    EXPECT_NE(ma.point_scalars, mb.point_scalars);
}

TEST(Helix, RejectsTouchingTubes) {
    HelixParams p = small();
    p.outer_radius = 2.9; // 2 + 0.5 vs (2.9 - 0.5) cos(pi / 12)
    EXPECT_THROW(helix_layout(p), UsageError);
    p = small();
    p.pitch = 1.0; // successive turns of a tube 1.0 thick
    EXPECT_THROW(helix_layout(p), UsageError);
    p = small();
    p.tube_radius = 2;
    EXPECT_THROW(helix_layout(p), UsageError);
    p = small();
    p.segments = 5;
    EXPECT_THROW(helix_layout(p), UsageError);
}
