#include "common/brute_force.h"
#include "mesh/io/mesh_io.h"
#include "sort/sxmpvo.h"

#include <filesystem>
#include <gtest/gtest.h>

using namespace vo;

// spx (../shared/data/spx.inp): 12,936 tets, a degenerate one and mixed orientation. From many
// views, SXMPVO orders are image-space correct (brute force), or the view is cyclic and its
// cycles are reported with evidence that re-checks.
TEST(Spx, SortsCorrectlyFromManyViews) {
    std::string path = std::string(VISORDER_SHARED_DATA) + "/spx.inp";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
    Mesh m = read_mesh(path);
    Topology topo(m);
    topo.validate();
    ASSERT_EQ(topo.num_cells(), 12936u);
    EXPECT_EQ(topo.report().degenerate, 1);
    SxmpvoSorter sorter(topo);
    Bounds3 b = m.bounds();
    auto dirs = sphere_directions(6);
    int64_t pairs = 0;
    for (std::size_t k = 0; k < dirs.size(); ++k) {
        View v = framed_view(b, dirs[k], 40, 40,
                             k % 2 ? Projection::orthographic : Projection::perspective);
        if (k == 4) v.eye = b.center() + 0.05 * b.extent(), v.target = v.eye + dirs[k]; // inside
        Camera cam(v);
        SortResult r = sorter.sort(cam, {});
        validate_order(r.order, topo.num_cells());
        EXPECT_EQ(r.stats.pix.anomalies, 0);
        if (r.cyclic()) {
            ASSERT_FALSE(r.cycles.empty());
            for (const Cycle& c : r.cycles) EXPECT_TRUE(c.verified);
            continue;
        }
        auto check = test::brute_force_check(topo, cam, r.order);
        EXPECT_EQ(check.violations, 0) << "view " << k;
        pairs += check.checked_pairs;
    }
    EXPECT_GT(pairs, 10000);
}
