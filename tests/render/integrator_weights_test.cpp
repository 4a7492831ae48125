// emission_weights against the 50-digit reference, regime by regime and at every seam.
#include "render/integrator.h"
#include "render/integrator_tables.h"
#include "stability/reference_integral.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <limits>
#include <map>
#include <random>
#include <vector>

using namespace vo;

namespace {

struct Worst {
    double error = 0, A = 0, B = 0;
    int count = 0;
};

// Relative error of front and back (and opacity) against the reference; records per regime.
double weights_error(double A, double B, std::map<WeightRegime, Worst>* table = nullptr) {
    const EmissionWeights w = emission_weights(A, B);
    EXPECT_TRUE(std::isfinite(w.front) && std::isfinite(w.back) && std::isfinite(w.opacity))
        << A << " " << B;
    EXPECT_GE(w.front, 0) << A << " " << B;
    EXPECT_GE(w.back, 0) << A << " " << B;
    ref::Real front, back, opacity;
    ref::reference_weights(A, B, front, back, opacity);
    const double e = std::max({ref::rel_error(w.front, front), ref::rel_error(w.back, back),
                               ref::rel_error(w.opacity, opacity)});
    if (table) {
        Worst& t = (*table)[emission_regime(A, B)];
        ++t.count;
        if (e > t.error) t = Worst{e, A, B, t.count};
    }
    return e;
}

void print_table(const char* title, const std::map<WeightRegime, Worst>& table) {
    std::printf("%s\n", title);
    for (const auto& [regime, w] : table)
        std::printf("  %-14s %4d cases, max relative error %.3g (A = %.17g, B = %.17g)\n",
                    to_string(regime), w.count, w.error, w.A, w.B);
}

} // namespace

// The whole range: optical depth 1e-12 .. 1e4, the extinction ratio from all-front to all-back.
TEST(EmissionWeights, GridOverDepthsAndRatios) {
    const std::vector<double> depths = {
        1e-300, 1e-20, 1e-12, 1e-9, 1e-6, 1e-4, 1e-3, 0.01, 0.05, 0.1, 0.2,   0.3,  0.5,  0.8, 1,
        1.5,    2,     3,     5,    8,    13,   30,   100,  300,  700, 745.5, 1000, 3000, 1e4};
    const std::vector<double> ratios = {0,
                                        1e-12,
                                        1e-6,
                                        0.01,
                                        0.1,
                                        0.25,
                                        0.4,
                                        0.5,
                                        0.6,
                                        0.75,
                                        0.9,
                                        1 - 1e-6,
                                        1 - 1e-12,
                                        1,
                                        0.5 - 1e-9,
                                        0.5 + 1e-9,
                                        0.3333333333333333};
    std::map<WeightRegime, Worst> table;
    for (double D : depths) {
        for (double r : ratios) {
            const double A = 2 * D * r, B = 2 * D * (1 - r);
            EXPECT_LT(weights_error(A, B, &table), 1e-12) << "A=" << A << " B=" << B;
        }
    }
    print_table("emission_weights on the grid:", table);
    EXPECT_GT(table[WeightRegime::series].count, 0);
    EXPECT_GT(table[WeightRegime::rising].count, 0);
    EXPECT_GT(table[WeightRegime::falling].count, 0);
    EXPECT_GT(table[WeightRegime::constant].count, 0);
}

// Both sides of each seam between regimes and between truncation orders of the series.
TEST(EmissionWeights, Seams) {
    std::map<WeightRegime, Worst> table;
    auto both_sides = [&](double A, double B) {
        for (double s : {-1.0, 0.0, 1.0}) {
            const double a = s == 0 ? A : std::nextafter(A, s * 1e300);
            EXPECT_LT(weights_error(a, B, &table), 1e-12) << "A=" << a << " B=" << B;
        }
    };
    // series | closed forms at D = 0.25, for several ratios.
    for (double r : {0.0, 0.2, 0.5, 0.8, 1.0}) both_sides(0.5 * r, 0.5 * (1 - r));
    // The series' truncation orders.
    for (int n = 0; n <= detail::kFrontSeriesMaxOrder; ++n) {
        const double D = detail::kFrontSeriesMaxDepth[n];
        for (double r : {0.0, 0.3, 1.0}) both_sides(2 * D * r, 2 * D * (1 - r));
    }
    // constant | rising / falling: k tiny against D (down to one ulp), at D = 1 .. 1e4.
    for (double D : {1.0, 1e2, 1e3, 1e4}) {
        for (double f : {1e-16, 1e-14, 1e-12, 1e-9}) {
            const double k = f * D;
            both_sides(D - k / 2, D + k / 2);
            both_sides(D + k / 2, D - k / 2);
        }
    }
    // k changes sign: A == B, one ulp apart.
    for (double D : {0.3, 1.0, 7.0, 500.0}) both_sides(D, D);
    // erfcx / dawson switch to their asymptotic series where z = 252: k = A^2 / (2 * 252^2).
    for (double A : {1.0, 10.0, 1e3}) {
        const double k = A * A / (2 * 252.0 * 252.0);
        both_sides(A, A + k);
        both_sides(A + k, A);
    }
    // exp(-D) underflows near D = 745.
    for (double D : {744.0, 745.1, 745.2, 746.0}) {
        both_sides(2 * D, 0);
        both_sides(0, 2 * D);
        both_sides(D * 1.5, D * 0.5);
    }
    print_table("emission_weights at the seams:", table);
}

// Seeded random depths (log-uniform over 1e-12 .. 1e4) and ratios.
TEST(EmissionWeights, RandomPieces) {
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> u01(0, 1);
    std::map<WeightRegime, Worst> table;
    for (int i = 0; i < 400; ++i) {
        const double D = std::pow(10.0, -12 + 16 * u01(rng));
        double r = u01(rng);
        if (i % 7 == 0) r = std::pow(10.0, -15 * u01(rng));
        if (i % 7 == 1) r = 1 - std::pow(10.0, -15 * u01(rng));
        const double A = 2 * D * r, B = 2 * D * (1 - r);
        EXPECT_LT(weights_error(A, B, &table), 1e-12) << "A=" << A << " B=" << B;
    }
    print_table("emission_weights on random pieces:", table);
}

TEST(EmissionWeights, ExactZeroAndLimits) {
    const EmissionWeights z = emission_weights(0, 0);
    EXPECT_EQ(z.front, 0);
    EXPECT_EQ(z.back, 0);
    EXPECT_EQ(z.opacity, 0);
    EXPECT_EQ(emission_regime(0, 0), WeightRegime::zero);
    const EmissionWeights o = emission_weights(INFINITY, 1);
    EXPECT_EQ(o.front, 1);
    EXPECT_EQ(o.back, 0);
    EXPECT_EQ(o.opacity, 1);
    const double big = std::numeric_limits<double>::max();
    for (auto [A, B] : {std::pair{big, big}, std::pair{big, 0.0}, std::pair{0.0, big},
                        std::pair{1e299, 3e299}, std::pair{1e-320, 0.0}}) {
        const EmissionWeights w = emission_weights(A, B);
        EXPECT_TRUE(std::isfinite(w.front) && std::isfinite(w.back)) << A << " " << B;
        EXPECT_GE(w.front, 0);
        EXPECT_GE(w.back, 0);
        EXPECT_LE(w.opacity, 1);
    }
}

// Front and back sum to the opacity; each is monotone in the depth along a ray of pieces.
TEST(EmissionWeights, SumToOpacityAndGrowWithDepth) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u01(0, 1);
    for (int i = 0; i < 2000; ++i) {
        const double A = std::pow(10.0, -12 + 16 * u01(rng)) * (i % 5 == 0 ? 0 : 1);
        const double B = std::pow(10.0, -12 + 16 * u01(rng));
        const EmissionWeights w = emission_weights(A, B);
        EXPECT_NEAR(w.front + w.back, w.opacity, 1e-14 * w.opacity) << A << " " << B;
        EXPECT_LE(w.opacity, 1.0);
        // Scaling both depths up (a longer piece) cannot lower the opacity or the front weight.
        const EmissionWeights w2 = emission_weights(A * 1.5, B * 1.5);
        EXPECT_GE(w2.opacity, w.opacity) << A << " " << B;
        EXPECT_GE(w2.front, w.front * (1 - 1e-14)) << A << " " << B;
    }
}
