// The oracle against the brute force on small meshes of the fuzzer's families (hexahedra,
// wedges, rotated and jittered slabs with warped faces, interlocking sticks).
#include "families/registry.h"
#include "fixtures.h"

#include <gtest/gtest.h>

using namespace vo;
using namespace vo::testing;

namespace {

// Returns the oracle's count of non-convex cells.
int64_t agree_on(const Mesh& m, uint64_t seed, int views, int size) {
    m.validate();
    Topology topo(m);
    Oracle oracle(m, topo);
    BruteForce bf(m, topo);
    std::mt19937_64 rng(seed);
    for (int k = 0; k < views; ++k) {
        Camera cam(random_view(m.bounds(), rng, size, size));
        PixelLists lists = oracle.trace(cam, 2);
        lists.validate(static_cast<int64_t>(m.num_cells()));
        EXPECT_EQ(oracle.validate_exact(lists, cam), 0);
        Agreement a = compare_with_brute(oracle, lists, bf, cam);
        EXPECT_EQ(a.mismatches, 0) << m.source << " view " << k << ": " << a.first;
        EXPECT_EQ(lists.stats.winding_inconsistent, 0u);
    }
    return oracle.nonconvex_cells();
}

} // namespace

TEST(Families, SlabsJitteredAndRotated) {
    Mesh m = families::generate("slabs",
                                {{"nx", "2"},
                                 {"ny", "2"},
                                 {"nz", "4"},
                                 {"gaps", "1"},
                                 {"jitter", "0.08"},
                                 {"rx", "17"},
                                 {"ry", "-31"},
                                 {"rz", "5"}},
                                3);
    agree_on(m, 1, 3, 8); // warped faces (still convex cells: Topology and the oracle agree)
}

TEST(Families, SlabsAxisAlignedWithTouchingGaps) {
    Mesh m = families::generate(
        "slabs", {{"nx", "2"}, {"ny", "2"}, {"nz", "4"}, {"gaps", "1"}, {"gap-width", "0"}}, 1);
    agree_on(m, 2, 3, 10);
}

TEST(Families, SpheresOfWedgesAndHexahedra) {
    Mesh m = families::generate(
        "spheres", {{"count", "1"}, {"longitudes", "4"}, {"latitudes", "3"}, {"layers", "1"}}, 4);
    agree_on(m, 3, 3, 9);
}

TEST(Families, InterlockingSticks) {
    for (const char* cell : {"hex", "tet"}) {
        Mesh m = families::generate("sticks", {{"count", "3"}, {"cell", cell}}, 1);
        agree_on(m, 4, 3, 10);
    }
}
