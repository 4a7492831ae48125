// The geometry sweep of `visorder stability` at the quick size (docs/stability.md): scales
// 1e-8 .. 1e8, offsets up to 1e6, slivers and needles to 1e-4 degrees, faces ulps apart, tiny
// cells. The exact path must pass everywhere; float-only is measured beside it.
#ifdef VISORDER_WITH_STABILITY
#include "stability/stability.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>

using namespace vo;
using namespace vo::stability;

namespace {

Options quick() {
    Options o;
    o.quick = true;
    return o;
}

const std::vector<OrderCase>& cases() {
    static const std::vector<OrderCase> c = geometry_sweep(quick());
    return c;
}

std::string label(const OrderCase& c) {
    return c.group + " " + c.name + " " + c.param;
}

} // namespace

TEST(StabilityGeometry, CoversEveryGroup) {
    std::set<std::string> groups;
    for (const OrderCase& c : cases()) groups.insert(c.group);
    EXPECT_EQ(groups,
              (std::set<std::string>{"scale", "offset", "sliver", "needle", "coplanar", "tiny"}));
    for (const OrderCase& c : cases()) EXPECT_GT(c.covered, 0) << label(c);
}

// SXMPVO with exact predicates: no order violation, no cycle, and the renderer's image in that
// order bit-identical to the oracle's, on every case.
TEST(StabilityGeometry, ExactPathPassesEveryCase) {
    for (const OrderCase& c : cases()) {
        EXPECT_EQ(c.verdict(true), Verdict::pass) << label(c) << ": " << c.exact.error;
        EXPECT_EQ(c.exact.violating_pixels, 0) << label(c);
        EXPECT_EQ(c.exact.image_differing, 0) << label(c) << " max " << c.exact.image_max_abs;
        EXPECT_FALSE(c.oracle_cyclic) << label(c);
    }
}

// Where the float filters cannot decide, the exact fallback runs: on the lattice views (rays
// through edges) and the near-coplanar faces, every time.
TEST(StabilityGeometry, ExactFallbacksRunOnTheDegenerateCases) {
    for (const OrderCase& c : cases()) {
        if (c.name == "lattice-edges" || (c.group == "coplanar" && c.name == "perspective")) {
            EXPECT_GT(c.exact.sort_uncertain + c.exact.render_uncertain, 0u) << label(c);
        }
        if (c.group == "scale" || (c.group == "offset" && c.name != "lattice-edges")) {
            EXPECT_EQ(c.exact.sort_uncertain, 0u) << label(c); // generic: the filters decide
        }
    }
}

// Float-only goes wrong on the faces 0, 1 and 16 ulps apart: the depth order of two hits on a
// ray (hit_depth) takes the float sign, a PN relation flips, and cells come out of order.
TEST(StabilityGeometry, FloatOnlyMisordersNearCoplanarFaces) {
    int failing = 0;
    for (const OrderCase& c : cases()) {
        if (c.group != "coplanar" || c.name != "perspective") continue;
        EXPECT_EQ(c.verdict(false), Verdict::violations) << label(c);
        EXPECT_GT(c.floats.violating_pixels, 0) << label(c);
        EXPECT_GT(c.floats.sort_stats[PredicateKind::hit_depth], 0u) << label(c);
        failing += c.floats.violating_pixels > 0;
    }
    EXPECT_EQ(failing, 3);
}

// The mesh moved by up to 1e6 (exactly, with the view): perspective and lattice images and
// orders do not change at all; the generic orthographic view, whose ray origins eye + x r + y u
// round differently far away, changes by at most one float ulp of 1 (measured: 1.5e-8).
TEST(StabilityGeometry, ImagesDoNotDependOnTheOffset) {
    double ortho_max = 0;
    int n = 0;
    for (const OrderCase& c : cases()) {
        if (c.group != "offset") continue;
        ++n;
        ASSERT_FALSE(std::isnan(c.base_image_diff)) << label(c);
        if (c.name == "orthographic") {
            ortho_max = std::max(ortho_max, c.base_image_diff);
            EXPECT_LE(c.base_image_diff, 0x1.0p-23) << label(c);
        } else {
            EXPECT_EQ(c.base_image_diff, 0.0) << label(c);
            EXPECT_EQ(c.base_order_same, 1) << label(c);
        }
    }
    EXPECT_EQ(n, 9);
    RecordProperty("ortho_offset_image_diff", std::to_string(ortho_max));
}

// Power-of-two scales are exact transforms (mesh, view and extinction): bit-identical images
// and the same order from 2^-27 to 2^27.
TEST(StabilityGeometry, PowerOfTwoScalesChangeNothing) {
    int n = 0;
    for (const OrderCase& c : cases()) {
        if (c.group != "scale" || c.name.rfind("pow2", 0) != 0) continue;
        ++n;
        EXPECT_EQ(c.base_image_diff, 0.0) << label(c);
        EXPECT_EQ(c.base_order_same, 1) << label(c);
    }
    EXPECT_EQ(n, 8);
}

TEST(StabilityGeometry, RequiredChecksHold) {
    Report r;
    r.options = quick();
    r.geometry = cases();
    std::vector<Check> k = checks(r);
    for (const Check& c : k) EXPECT_TRUE(!c.required || c.ok) << c.name << ": " << c.detail;
    EXPECT_TRUE(all_required_ok(k));
}
#endif
