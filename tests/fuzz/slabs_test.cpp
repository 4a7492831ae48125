// The `slabs` family (paper section 5.2).
#include "core/error.h"
#include "families/slabs.h"
#include "mesh_checks.h"

#include <gtest/gtest.h>

using namespace vo;
using namespace vo::families;

namespace {

SlabsParams small(int gaps) {
    SlabsParams p;
    p.nx = 3, p.ny = 4, p.nz = 7, p.gaps = gaps, p.seed = 3;
    return p;
}

// Exterior triangles counted by hand for a grid cut into slabs: each slab has two ends of
// nx ny quads and four sides, whatever the distribution of layers.
int64_t hand_count(const SlabsParams& p) {
    int64_t total = 0;
    for (int s = 0; s <= p.gaps; ++s) {
        int64_t layers = slab_first_layer(p, s + 1) - slab_first_layer(p, s);
        total += 2 * (2 * p.nx * p.ny) + 2 * (2 * p.nx * layers + 2 * p.ny * layers);
    }
    return total;
}

} // namespace

TEST(Slabs, CountsOfASmallGrid) {
    for (int gaps : {0, 1, 2, 6}) {
        SlabsParams p = small(gaps);
        Mesh m = make_slabs(p);
        EXPECT_EQ(m.num_cells(), 6u * 3 * 4 * 7);
        EXPECT_EQ(m.num_points(), static_cast<std::size_t>((7 + gaps + 1) * 4 * 5));
        test::FaceReport f = test::analyse_faces(m);
        EXPECT_EQ(f.exterior_tris, hand_count(p)) << gaps;
        EXPECT_EQ(f.exterior_tris, slabs_exterior_triangles(p)) << gaps;
        EXPECT_EQ(f.components, gaps + 1);
        EXPECT_EQ(f.overshared_faces, 0);
        EXPECT_EQ(f.same_side_faces, 0);
        EXPECT_EQ(f.open_edges, 0);
    }
}

TEST(Slabs, SlabsGetAsEqualLayersAsPossible) {
    SlabsParams p = small(2); // 7 layers in 3 slabs: 2, 2, 3
    EXPECT_EQ(slab_first_layer(p, 0), 0);
    EXPECT_EQ(slab_first_layer(p, 1), 2);
    EXPECT_EQ(slab_first_layer(p, 2), 4);
    EXPECT_EQ(slab_first_layer(p, 3), 7);
}

TEST(Slabs, GapsAreEmptyAndOfTheRequestedWidth) {
    SlabsParams p = small(1);
    p.gap_width = 0.75;
    Mesh m = make_slabs(p);
    // Slab 0 has layers 0..2 (z from -3.875 to -0.875), slab 1 starts 0.75 higher.
    double top0 = -1e300, bottom1 = 1e300;
    std::size_t half = m.num_cells() / 7 * 3; // cells of slab 0 come first
    for (std::size_t c = 0; c < m.num_cells(); ++c)
        for (int32_t id : m.cell(c)) {
            if (c < half)
                top0 = std::max(top0, m.points[id].z);
            else
                bottom1 = std::min(bottom1, m.points[id].z);
        }
    EXPECT_EQ(bottom1 - top0, 0.75);
    EXPECT_EQ(top0, 3 - 0.5 * (7 + 0.75));
}

TEST(Slabs, EveryTetIsPositiveUnderJitterRotationAndTinyGaps) {
    for (uint64_t seed = 0; seed < 6; ++seed) {
        SlabsParams p = small(3);
        p.seed = seed, p.jitter = 0.09, p.gap_width = 1e-9;
        p.rx = 10.0 * seed, p.ry = 33, p.rz = -71, p.scale = 0.01, p.ox = 5;
        Mesh m = make_slabs(p);
        test::OrientationCounts o = test::count_orientations(m);
        EXPECT_EQ(o.positive, static_cast<int64_t>(m.num_cells())) << seed;
        test::FaceReport f = test::analyse_faces(m);
        EXPECT_EQ(f.exterior_tris, slabs_exterior_triangles(p));
        EXPECT_EQ(f.open_edges, 0);
        EXPECT_EQ(test::centroid_overlaps(m), 0) << seed;
    }
}

TEST(Slabs, ZeroWidthGapsTouchWithoutSharing) {
    SlabsParams p = small(2);
    p.gap_width = 0;
    Mesh m = make_slabs(p);
    test::FaceReport f = test::analyse_faces(m);
    EXPECT_EQ(f.components, 3);
    EXPECT_EQ(f.exterior_tris, slabs_exterior_triangles(p));
    EXPECT_EQ(test::count_orientations(m).positive, static_cast<int64_t>(m.num_cells()));
}

TEST(Slabs, SeedChangesScalarsAndJitterOnly) {
    SlabsParams a = small(1), b = small(1);
    b.seed = a.seed + 1;
    Mesh ma = make_slabs(a), mb = make_slabs(b);
    EXPECT_EQ(ma.points, mb.points); // no jitter: the grid is the same
    EXPECT_NE(ma.point_scalars, mb.point_scalars);
    a.jitter = b.jitter = 0.05;
    EXPECT_NE(make_slabs(a).points, make_slabs(b).points);
}

TEST(Slabs, SlabEndsStayPlanarUnderJitter) {
    SlabsParams p = small(2);
    p.jitter = 0.09;
    Mesh m = make_slabs(p);
    // The first plane of points (the bottom end) keeps z exactly.
    for (int k = 0; k < (p.nx + 1) * (p.ny + 1); ++k)
        EXPECT_EQ(m.points[k].z, -0.5 * (p.nz + p.gaps * p.gap_width));
}

TEST(Slabs, RejectsMoreGapsThanLayers) {
    SlabsParams p = small(7);
    EXPECT_THROW(make_slabs(p), UsageError);
    p.gaps = 6;
    EXPECT_NO_THROW(make_slabs(p));
}

// The paper's 1.5M-cell mesh with its 95 gaps: 1,000,000 exterior triangles (section 5.2).
TEST(Slabs, PaperMeshWith95Gaps) {
    SlabsParams p;
    p.nx = 50, p.ny = 50, p.nz = 100, p.gaps = 95, p.gap_width = 0.5;
    Mesh m = make_slabs(p);
    EXPECT_EQ(m.num_cells(), 1500000u);
    EXPECT_EQ(slabs_exterior_triangles(p), 1000000);
    test::FaceReport f = test::analyse_faces(m);
    EXPECT_EQ(f.exterior_tris, 1000000);
    EXPECT_EQ(f.components, 96);
    EXPECT_EQ(f.overshared_faces, 0);
    EXPECT_EQ(f.same_side_faces, 0);
    EXPECT_EQ(f.open_edges, 0);
    EXPECT_EQ(test::count_orientations(m).positive, 1500000);
    p.gaps = 0;
    EXPECT_EQ(slabs_exterior_triangles(p), 50000);
    p.gaps = 5;
    EXPECT_EQ(slabs_exterior_triangles(p), 100000);
}
