// The `sticks` family: the smallest visibility cycle.
#include "core/error.h"
#include "families/sticks.h"
#include "mesh_checks.h"
#include "predicates/predicates.h"

#include <gtest/gtest.h>

using namespace vo;
using namespace vo::families;

namespace {

std::vector<SticksParams> shapes() {
    std::vector<SticksParams> out;
    uint64_t seed = 0;
    for (int count : {3, 4, 5, 7, 12})
        for (bool hex : {true, false})
            for (double size : {0.001, 0.25, 1.0}) {
                SticksParams p;
                p.count = count, p.hex = hex, p.thickness = size, p.width = 1.0 - size / 2;
                p.seed = seed++;
                out.push_back(p);
            }
    return out;
}

} // namespace

TEST(Sticks, OneCellPerStickAllPositive) {
    for (const SticksParams& p : shapes()) {
        Mesh m = make_sticks(p);
        ASSERT_EQ(m.num_cells(), static_cast<std::size_t>(p.count));
        for (std::size_t c = 0; c < m.num_cells(); ++c)
            EXPECT_EQ(m.cell_types[c], p.hex ? CellType::hexahedron : CellType::tetra);
        EXPECT_EQ(test::count_orientations(m).positive, p.count);
        test::FaceReport f = test::analyse_faces(m);
        EXPECT_EQ(f.exterior_faces, p.count * (p.hex ? 6 : 4));
        EXPECT_EQ(f.components, p.count);
        EXPECT_EQ(f.open_edges, 0);
    }
}

TEST(Sticks, HexFacesAreExactlyPlanar) {
    SticksParams p;
    p.count = 5, p.seed = 17;
    Mesh m = make_sticks(p);
    ExactContext ctx;
    const CellFaceTable& t = face_table(CellType::hexahedron);
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
        auto ids = m.cell(c);
        for (int f = 0; f < 6; ++f) {
            const int* q = t.face[f];
            EXPECT_EQ(orient3d(m.points[ids[q[0]]], m.points[ids[q[1]]], m.points[ids[q[2]]],
                               m.points[ids[q[3]]], ctx),
                      Sign::zero);
        }
    }
}

TEST(Sticks, PairwiseDisjoint) {
    for (const SticksParams& p : shapes()) {
        Mesh m = make_sticks(p);
        for (int a = 0; a < p.count; ++a)
            for (int b = a + 1; b < p.count; ++b)
                EXPECT_TRUE(test::strictly_separated(m, a, b))
                    << "count " << p.count << " hex " << p.hex << " thickness " << p.thickness
                    << " sticks " << a << " " << b;
    }
}

// The cycle, exactly: above each corner a point inside stick i lies straight above a point
// inside stick i + 1, so looking along -z stick i occludes stick i + 1, for every i.
TEST(Sticks, EachStickIsAboveTheNextAroundTheRing) {
    for (const SticksParams& p : shapes()) {
        Mesh m = make_sticks(p);
        std::vector<StickCrossing> cross = sticks_crossings(p);
        ASSERT_EQ(cross.size(), static_cast<std::size_t>(p.count));
        for (int i = 0; i < p.count; ++i) {
            const StickCrossing& x = cross[i];
            EXPECT_EQ(x.upper_cell, i);
            EXPECT_EQ(x.lower_cell, (i + 1) % p.count);
            EXPECT_EQ(x.upper.x, x.lower.x);
            EXPECT_EQ(x.upper.y, x.lower.y);
            EXPECT_GT(x.upper.z, x.lower.z);
            EXPECT_TRUE(test::strictly_inside(m, x.upper_cell, x.upper)) << i;
            EXPECT_TRUE(test::strictly_inside(m, x.lower_cell, x.lower)) << i;
            // No other stick is met on that vertical line at these points.
            for (int c = 0; c < p.count; ++c) {
                if (c != x.upper_cell) {
                    EXPECT_FALSE(test::strictly_inside(m, c, x.upper));
                }
                if (c != x.lower_cell) {
                    EXPECT_FALSE(test::strictly_inside(m, c, x.lower));
                }
            }
        }
    }
    std::vector<Vec3> dirs = sticks_cyclic_view_dirs();
    ASSERT_EQ(dirs.size(), 2u);
    EXPECT_EQ(dirs[0], (Vec3{0, 0, -1}));
}

TEST(Sticks, SeedRotatesTheRing) {
    SticksParams a, b;
    b.seed = 1;
    Mesh ma = make_sticks(a), mb = make_sticks(b);
    EXPECT_NE(ma.points, mb.points);
    EXPECT_EQ(ma.connectivity, mb.connectivity);
}

TEST(Sticks, RejectsTooFewSticksAndZeroThickness) {
    SticksParams p;
    p.count = 2;
    EXPECT_THROW(make_sticks(p), UsageError);
    p.count = 3, p.thickness = 0;
    EXPECT_THROW(make_sticks(p), UsageError);
    p.thickness = 0.1, p.width = 2;
    EXPECT_THROW(make_sticks(p), UsageError);
}
