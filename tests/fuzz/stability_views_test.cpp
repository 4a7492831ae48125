// The view sweep of `visorder stability` at the quick size: eyes on a face plane, an edge, a
// vertex, inside a cell, 1e6 diameters away, axis-aligned orthographic views through the grid's
// edges, fields of view 1e-3 .. 179 degrees, and cyclic views of a ring of sticks.
#ifdef VISORDER_WITH_STABILITY
#include "stability/stability.h"

#include <gtest/gtest.h>
#include <set>

using namespace vo;
using namespace vo::stability;

namespace {

const std::vector<OrderCase>& cases() {
    static const std::vector<OrderCase> c = [] {
        Options o;
        o.quick = true;
        return view_sweep(o);
    }();
    return c;
}

std::string label(const OrderCase& c) {
    return c.group + " " + c.name + " " + c.param;
}

} // namespace

TEST(StabilityViews, CoversEveryKindOfView) {
    std::set<std::string> names;
    for (const OrderCase& c : cases()) names.insert(c.name);
    for (const char* n : {"eye-on-face-plane", "eye-on-edge", "eye-on-vertex", "eye-in-cell",
                          "distant", "lattice-edges", "fov", "fov-inside", "ring-from-above"})
        EXPECT_EQ(names.count(n), 1u) << n;
    for (const OrderCase& c : cases()) EXPECT_GT(c.covered, 0) << label(c);
}

TEST(StabilityViews, ExactPathPassesEveryAcyclicView) {
    int n = 0;
    for (const OrderCase& c : cases()) {
        if (c.expect_cyclic) continue;
        ++n;
        EXPECT_EQ(c.verdict(true), Verdict::pass) << label(c) << ": " << c.exact.error;
        EXPECT_EQ(c.exact.violating_pixels, 0) << label(c);
        EXPECT_EQ(c.exact.image_differing, 0) << label(c) << " max " << c.exact.image_max_abs;
    }
    EXPECT_GE(n, 20);
}

// A cyclic view never passes: the oracle confirms that no order exists, and the sorter reports
// the cycle with every step re-checked exactly.
TEST(StabilityViews, CyclicViewsAreReportedAsVerifiedCycles) {
    int n = 0;
    for (const OrderCase& c : cases()) {
        if (!c.expect_cyclic) continue;
        ++n;
        EXPECT_TRUE(c.oracle_cyclic) << label(c);
        EXPECT_EQ(c.verdict(true), Verdict::cyclic) << label(c);
        EXPECT_GT(c.exact.witnesses, 0) << label(c);
        EXPECT_EQ(c.exact.witnesses_verified, c.exact.witnesses) << label(c);
        EXPECT_GT(c.exact.violating_pixels, 0) << label(c); // what any order of a cycle must do
    }
    EXPECT_EQ(n, 2);
}

// Far-away eyes (1e6 diagonals, and the 1e-3 degree view about 1e5 radii away) make nearly
// parallel rays whose hit depths floats cannot order: float-only misorders cells or invents a
// cycle, where the exact path passes.
TEST(StabilityViews, FloatOnlyFailsForDistantEyes) {
    int failing = 0;
    for (const OrderCase& c : cases()) {
        const bool distant = c.name == "distant" || (c.name == "fov" && c.param == "0.001 deg");
        if (!distant) continue;
        Verdict v = c.verdict(false);
        EXPECT_TRUE(v == Verdict::violations || v == Verdict::false_cycle)
            << label(c) << " " << to_string(v);
        EXPECT_GT(c.floats.violating_pixels, 0) << label(c);
        EXPECT_GT(c.exact.sort_stats[PredicateKind::hit_depth], 0u) << label(c);
        failing += v != Verdict::pass;
    }
    EXPECT_EQ(failing, 2);
}

TEST(StabilityViews, RequiredChecksHold) {
    Report r;
    r.views = cases();
    std::vector<Check> k = checks(r);
    for (const Check& c : k) EXPECT_TRUE(!c.required || c.ok) << c.name << ": " << c.detail;
}
#endif
