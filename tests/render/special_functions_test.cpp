#include "render/special_functions.h"
#include "stability/reference_integral.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

using namespace vo;

namespace {

// Sample points: dense on [0, 8], geometric beyond, and both sides of every seam (the table
// interval ends x = 4 * 64 / i - 4 and the switch to the asymptotic series at 252).
std::vector<double> special_points() {
    std::vector<double> xs;
    for (int i = 0; i <= 160; ++i) xs.push_back(i * 0.05);
    for (double x = 8; x < 1e12; x *= 1.37) xs.push_back(x);
    for (int i = 1; i <= 64; ++i) {
        const double x = 4.0 * 64 / i - 4;
        xs.push_back(x);
        xs.push_back(std::nextafter(x, 0.0));
        xs.push_back(std::nextafter(x, 1e300));
    }
    for (double x : {1e-300, 1e-20, 1e-8, 1e-3, 251.99999999, 252.0, 252.00000001, 1e20, 1e150,
                     1e300, std::numeric_limits<double>::max()})
        xs.push_back(x);
    return xs;
}

} // namespace

TEST(SpecialFunctions, ErfcxMatchesFiftyDigitReference) {
    double worst = 0, at = 0;
    for (double x : special_points()) {
        const double got = erfcx_nonneg(x);
        ASSERT_TRUE(std::isfinite(got)) << x;
        const double e = ref::rel_error(got, ref::reference_erfcx(x));
        if (e > worst) worst = e, at = x;
    }
    std::printf("erfcx: max relative error %.3g at x = %.17g\n", worst, at);
    EXPECT_LT(worst, 1.5e-15);
}

TEST(SpecialFunctions, DawsonMatchesFiftyDigitReference) {
    double worst = 0, at = 0;
    for (double x : special_points()) {
        const double got = dawson_nonneg(x);
        ASSERT_TRUE(std::isfinite(got)) << x;
        const double e = ref::rel_error(got, ref::reference_dawson(x));
        if (e > worst) worst = e, at = x;
    }
    std::printf("dawson: max relative error %.3g at x = %.17g\n", worst, at);
    EXPECT_LT(worst, 1.5e-15);
}

TEST(SpecialFunctions, EndValuesAndLimits) {
    EXPECT_EQ(erfcx_nonneg(0.0), 1.0);
    EXPECT_EQ(dawson_nonneg(0.0), 0.0);
    EXPECT_EQ(erfcx_nonneg(INFINITY), 0.0);
    EXPECT_EQ(dawson_nonneg(INFINITY), 0.0);
    EXPECT_DOUBLE_EQ(dawson_nonneg(1e-200), 1e-200);
    // Against the standard library where exp(x^2) erfc(x) is still accurate (small x).
    for (double x : {0.01, 0.1, 0.5, 1.0, 2.0})
        EXPECT_NEAR(erfcx_nonneg(x), std::exp(x * x) * std::erfc(x), 1e-15) << x;
}

TEST(Reference, ErfcxAsymptoticAgreesWithErfcAtTheSwitch) {
    // The reference switches from exp(x^2) erfc(x) to the asymptotic series at 10.
    using ref::Real;
    for (double x : {10.0, 12.0, 20.0}) {
        const Real direct = exp(Real(x) * Real(x)) * boost::math::erfc(Real(x));
        EXPECT_LT(ref::rel_error(ref::to_double(direct), ref::reference_erfcx(x)), 1e-16) << x;
        const Real asym = ref::reference_asymptotic(Real(x), true) /
                          (Real(x) * sqrt(boost::math::constants::pi<Real>()));
        EXPECT_LT(ref::to_double(abs(asym - direct) / direct), 1e-40) << x;
    }
}

TEST(Reference, DawsonSeriesAgreesWithAsymptoticAtTheSwitch) {
    using ref::Real;
    const Real x = 10;
    const Real x2 = x * x;
    Real pw = x, sum = 0;
    for (int n = 0; n < 2000; ++n) {
        sum += pw / (2 * n + 1);
        pw *= x2 / (n + 1);
    }
    const Real series = exp(-x2) * sum;
    EXPECT_LT(ref::to_double(abs(series - ref::reference_dawson(10.0)) / series), 1e-40);
}
