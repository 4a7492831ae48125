// The integration sweep of `visorder stability` at the quick size: integrate_segment against the
// 50-digit reference, the naive textbook formulas beside it.
#ifdef VISORDER_WITH_STABILITY
#include "render/integrator.h"
#include "stability/naive_integrator.h"
#include "stability/stability.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>

using namespace vo;
using namespace vo::stability;

namespace {

const std::vector<IntegrationCase>& cases() {
    static const std::vector<IntegrationCase> c = [] {
        Options o;
        o.quick = true;
        return integration_sweep(o);
    }();
    return c;
}

std::string label(const IntegrationCase& c) {
    return c.group + " " + c.name + " " + c.param;
}

} // namespace

TEST(StabilityIntegration, CoversDepthsFrom1e12To1e4AndEveryGroup) {
    std::set<std::string> groups;
    double lo = INFINITY, hi = 0;
    for (const IntegrationCase& c : cases()) {
        groups.insert(c.group);
        if (c.group == "depth")
            lo = std::min(lo, c.optical_depth), hi = std::max(hi, c.optical_depth);
    }
    EXPECT_EQ(groups, (std::set<std::string>{"depth", "last-digit", "jumps", "zero-length"}));
    EXPECT_NEAR(lo, 1e-12, 1e-24);
    EXPECT_NEAR(hi, 1e4, 1e-8);
}

TEST(StabilityIntegration, OursIsWithin1e9OfTheReferenceAndFinite) {
    double worst = 0;
    for (const IntegrationCase& c : cases()) {
        EXPECT_TRUE(c.ours_finite) << label(c);
        EXPECT_LE(c.ours_rel_error, 1e-9) << label(c);
        worst = std::max(worst, c.ours_rel_error);
    }
    EXPECT_LT(worst, 1e-14); // measured 4.5e-16
}

// The textbook formulas lose digits for small depths (1 - exp(-x) cancels), give NaN for zero
// lengths (0 / 0) and one-ulp scalar differences (erf differences over sqrt(k) -> 0), and
// overflow for large depths (exp(A^2 / 2k)).
TEST(StabilityIntegration, NaiveFormulasFailWhereExpected) {
    for (const IntegrationCase& c : cases()) {
        if (c.group == "zero-length" && c.param == "L 0") {
            EXPECT_FALSE(c.naive_finite) << label(c);
        }
        if (c.group == "depth" && c.param == "D 1e-12") {
            EXPECT_GT(c.naive_rel_error, 1e-6) << label(c);
        }
        if (c.group == "last-digit" && c.name == "one ulp up") {
            EXPECT_FALSE(c.naive_finite) << label(c);
        }
        if (c.group == "depth" && c.name == "rising" && c.param == "D 1e+04") {
            EXPECT_FALSE(c.naive_finite);
        }
        if (c.group == "depth" && c.param == "D 1") {
            EXPECT_LT(c.naive_rel_error, 1e-14) << label(c);
        }
    }
}

// The naive weights are the same model: where nothing cancels they agree with ours.
TEST(StabilityIntegration, NaiveWeightsAgreeWithOursAtModerateDepths) {
    for (auto [a, b] : {std::pair{1.0, 1.0}, {0.5, 2.0}, {3.0, 0.7}}) {
        EmissionWeights n = naive_weights(a, b), o = emission_weights(a, b);
        EXPECT_NEAR(n.front, o.front, 1e-14) << a << " " << b;
        EXPECT_NEAR(n.back, o.back, 1e-14) << a << " " << b;
        EXPECT_NEAR(n.opacity, o.opacity, 1e-15);
    }
}

TEST(StabilityIntegration, RequiredChecksHold) {
    Report r;
    r.integration = cases();
    std::vector<Check> k = checks(r);
    ASSERT_EQ(k.size(), 2u);
    EXPECT_TRUE(k[0].ok) << k[0].detail;
    EXPECT_TRUE(k[1].ok) << k[1].detail; // the naive formulas do fail somewhere
}
#endif
