// The `carved` family: what is carved, and what stays.
#include "families/carved.h"
#include "family_cases.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>

using namespace vo;
using namespace vo::families;

namespace {

int64_t kept(const std::vector<uint8_t>& mask) {
    int64_t n = 0;
    for (uint8_t b : mask) n += b;
    return n;
}

} // namespace

TEST(Carved, CellsAreTheKeptBoxes) {
    for (GridCell cell : {GridCell::tet, GridCell::hex})
        for (uint64_t seed : {1, 2}) {
            CarvedParams p;
            p.nx = 5, p.ny = 4, p.nz = 3, p.cell = cell, p.carve = 0.5, p.seed = seed;
            Mesh m = make_carved(p);
            int64_t boxes = kept(carved_mask(p));
            EXPECT_GT(boxes, 0);
            EXPECT_LT(boxes, 60);
            EXPECT_EQ(static_cast<int64_t>(m.num_cells()), boxes * (cell == GridCell::tet ? 6 : 1));
            test::check_family_topology(m);
        }
}

TEST(Carved, CavitiesKeepTheOuterLayer) {
    CarvedParams p;
    p.nx = p.ny = p.nz = 5, p.pattern = CarvedParams::Pattern::cavities, p.carve = 0.9, p.seed = 4;
    std::vector<uint8_t> mask = carved_mask(p);
    int removed_inside = 0;
    for (int k = 0; k < 5; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i) {
                bool outer = i == 0 || j == 0 || k == 0 || i == 4 || j == 4 || k == 4;
                bool keep = mask[(k * 5 + j) * 5 + i];
                if (outer) {
                    EXPECT_TRUE(keep);
                }
                removed_inside += !keep;
            }
    EXPECT_GT(removed_inside, 10);
    TopologyReport r = test::check_family_topology(make_carved(p));
    EXPECT_EQ(r.components, 1); // closed cavities inside one body
}

TEST(Carved, TunnelsGoStraightThrough) {
    CarvedParams p;
    p.nx = 6, p.ny = 5, p.nz = 4, p.pattern = CarvedParams::Pattern::tunnels, p.carve = 0.3;
    p.seed = 8;
    std::vector<uint8_t> mask = carved_mask(p);
    auto at = [&](int i, int j, int k) { return mask[(k * p.ny + j) * p.nx + i] != 0; };
    EXPECT_LE(kept(mask), 0.7 * 120 + 1e-9);
    // Every removed box lies on a whole line of removed boxes along some axis.
    for (int k = 0; k < p.nz; ++k)
        for (int j = 0; j < p.ny; ++j)
            for (int i = 0; i < p.nx; ++i) {
                if (at(i, j, k)) continue;
                bool line_x = true, line_y = true, line_z = true;
                for (int t = 0; t < p.nx; ++t) line_x = line_x && !at(t, j, k);
                for (int t = 0; t < p.ny; ++t) line_y = line_y && !at(i, t, k);
                for (int t = 0; t < p.nz; ++t) line_z = line_z && !at(i, j, t);
                EXPECT_TRUE(line_x || line_y || line_z) << i << " " << j << " " << k;
            }
}

TEST(Carved, StretchedSidesArePowersOfTwo) {
    CarvedParams p;
    p.nx = p.ny = p.nz = 6, p.carve = 0, p.stretch = 100, p.cell = GridCell::hex, p.seed = 2;
    Mesh m = make_carved(p);
    for (int axis = 0; axis < 3; ++axis) {
        std::set<double> c;
        for (const Vec3& q : m.points) c.insert(q[axis]);
        ASSERT_EQ(c.size(), 7u);
        for (auto it = std::next(c.begin()); it != c.end(); ++it) {
            double side = *it - *std::prev(it);
            int e = 0;
            EXPECT_EQ(std::frexp(side, &e), 0.5);
            EXPECT_GE(side, 1.0);
            EXPECT_LE(side, 64.0);
        }
    }
    TopologyReport r = test::check_family_topology(m);
    EXPECT_TRUE(r.convex);
}
