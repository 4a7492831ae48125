// integrate_segment against the 50-digit reference: random transfer functions, the special
// cases of HARD-PARTS §8 (zero length, constant scalar, last-digit scalars, jumps, partly zero
// tau), composition, bounds.
#include "render/integrator.h"
#include "stability/reference_integral.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <vector>

using namespace vo;

namespace {

double segment_error(const TransferFunction& tf, double s0, double s1, double length) {
    const SegmentRGBA got = integrate_segment(tf, s0, s1, length);
    EXPECT_TRUE(std::isfinite(got.r) && std::isfinite(got.g) && std::isfinite(got.b) &&
                std::isfinite(got.a));
    const ref::RefRGBA want = ref::reference_segment(tf, s0, s1, length);
    return std::max({ref::rel_error(got.r, want.r), ref::rel_error(got.g, want.g),
                     ref::rel_error(got.b, want.b), ref::rel_error(got.a, want.a)});
}

// A random transfer function: 1..7 points in [-1, 2], some jumps, some zero colours and taus.
TransferFunction random_tf(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u01(0, 1);
    const int n = 1 + static_cast<int>(u01(rng) * 7);
    std::vector<double> s;
    for (int i = 0; i < n; ++i) s.push_back(-1 + 3 * u01(rng));
    std::sort(s.begin(), s.end());
    for (int i = 1; i + 1 < n; ++i) {
        if (u01(rng) < 0.2 && s[static_cast<size_t>(i - 1)] != s[static_cast<size_t>(i)])
            s[static_cast<size_t>(i + 1)] = s[static_cast<size_t>(i)]; // a jump
    }
    std::vector<ControlPoint> pts;
    auto colour = [&] { return u01(rng) < 0.15 ? 0.0 : u01(rng); };
    for (double v : s) {
        const double tau = u01(rng) < 0.2 ? 0.0 : std::pow(10.0, -3 + 4 * u01(rng));
        pts.push_back({v, colour(), colour(), colour(), tau});
    }
    return TransferFunction(pts);
}

} // namespace

TEST(IntegrateSegment, RandomTransferFunctionsAgainstReference) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u01(0, 1);
    double worst_one = 0, worst_multi = 0;
    int multi = 0;
    for (int i = 0; i < 300; ++i) {
        const TransferFunction tf = random_tf(rng);
        const double s0 = -1.5 + 4 * u01(rng), s1 = -1.5 + 4 * u01(rng);
        const double length = std::pow(10.0, -12 + 16 * u01(rng)) / std::max(tf.max_tau(), 1e-3);
        const double e = segment_error(tf, s0, s1, length);
        EXPECT_LT(e, 1e-11) << "case " << i << " s0=" << s0 << " s1=" << s1 << " L=" << length
                            << " tf=" << tf.to_json();
        if (tf.breakpoints_between(s0, s1).empty()) {
            worst_one = std::max(worst_one, e);
        } else {
            worst_multi = std::max(worst_multi, e), ++multi;
        }
    }
    std::printf(
        "integrate_segment, random: one piece max rel error %.3g, several pieces (%d) %.3g\n",
        worst_one, multi, worst_multi);
    EXPECT_GT(multi, 50);
}

TEST(IntegrateSegment, ZeroLengthIsExactlyZero) {
    const TransferFunction tf = default_tf(0, 1, 1e6);
    for (auto [s0, s1] : {std::pair{0.0, 1.0}, std::pair{0.3, 0.3}, std::pair{5.0, -5.0}}) {
        const SegmentRGBA z = integrate_segment(tf, s0, s1, 0.0);
        EXPECT_EQ(z.r, 0);
        EXPECT_EQ(z.g, 0);
        EXPECT_EQ(z.b, 0);
        EXPECT_EQ(z.a, 0);
    }
}

TEST(IntegrateSegment, ConstantScalarIsTheElementaryForm) {
    const TransferFunction tf({{0, 0.2, 0.4, 0.6, 0}, {1, 0.8, 0.6, 0.4, 2}, {1, 1, 0, 0.5, 7}});
    for (double length : {1e-300, 1e-15, 1e-6, 0.01, 0.4, 1.0, 30.0, 1e4, 1e300}) {
        for (double s : {-1.0, 0.0, 0.25, 0.999, 1.0, 3.0}) {
            const SegmentRGBA got = integrate_segment(tf, s, s, length);
            const TfSample f = tf.sample(s);
            const double a = -std::expm1(-f.tau * length);
            EXPECT_EQ(got.a, a);
            EXPECT_EQ(got.r, f.c.r * a);
            EXPECT_EQ(got.b, f.c.b * a);
            if (length <= 1e4) {
                EXPECT_LT(segment_error(tf, s, s, length), 1e-14) << s << " " << length;
            }
        }
    }
    // At the jump, the value on the right.
    EXPECT_EQ(integrate_segment(tf, 1, 1, 1).a, -std::expm1(-7.0));
}

TEST(IntegrateSegment, ScalarsEqualToTheLastDigit) {
    const TransferFunction tf({{0, 0, 1, 0, 0.5}, {1, 1, 0, 0, 3e3}});
    double worst = 0;
    for (double s : {1e-300, 1e-9, 0.1, 0.5, 0.7, 1 - 1e-12}) {
        for (double length : {1e-10, 1e-3, 1.0, 3.0}) {
            const double t = std::nextafter(s, 2.0);
            worst = std::max(worst, segment_error(tf, s, t, length));
            worst = std::max(worst, segment_error(tf, t, s, length));
            // And the result is continuous with the constant case.
            const SegmentRGBA a = integrate_segment(tf, s, t, length);
            const SegmentRGBA b = integrate_segment(tf, s, s, length);
            EXPECT_NEAR(a.a, b.a, 1e-12 * b.a);
            EXPECT_NEAR(a.r, b.r, 1e-12 * b.a);
        }
    }
    std::printf("integrate_segment, last-digit scalars: max rel error %.3g\n", worst);
    EXPECT_LT(worst, 1e-12);
}

TEST(IntegrateSegment, JumpsAreIntegratedOneSided) {
    // A step of tau 0 -> 50 and of colour at s = 0.5 (two points at one scalar).
    const TransferFunction tf(
        {{0, 0, 0, 1, 0}, {0.5, 0, 0, 1, 0.5}, {0.5, 1, 0, 0, 50}, {1, 1, 0.5, 0, 50}});
    double worst = 0;
    for (auto [s0, s1] :
         {std::pair{0.2, 0.8}, std::pair{0.8, 0.2}, std::pair{0.5, 0.9}, std::pair{0.9, 0.5},
          std::pair{0.5, 0.1}, std::pair{0.1, 0.5}, std::pair{0.0, 1.0}, std::pair{-1.0, 2.0},
          std::pair{2.0, -1.0}, std::pair{0.5, std::nextafter(0.5, 1.0)},
          std::pair{std::nextafter(0.5, 0.0), 0.5}}) {
        for (double length : {1e-6, 0.01, 0.3, 5.0}) {
            const double e = segment_error(tf, s0, s1, length);
            EXPECT_LT(e, 1e-12) << s0 << " -> " << s1 << " L=" << length;
            worst = std::max(worst, e);
        }
    }
    // Going down from the jump sees only the low side: a pure blue segment.
    const SegmentRGBA down = integrate_segment(tf, 0.5, 0.1, 1.0);
    EXPECT_EQ(down.r, 0);
    EXPECT_GT(down.b, 0);
    // Going up from it sees only the high side: no blue.
    const SegmentRGBA up = integrate_segment(tf, 0.5, 0.9, 1.0);
    EXPECT_EQ(up.b, 0);
    std::printf("integrate_segment, jumps: max rel error %.3g\n", worst);
}

TEST(IntegrateSegment, TauZeroOnPartOfTheSegment) {
    const TransferFunction tf({{0, 1, 1, 1, 0}, {0.4, 1, 1, 1, 0}, {0.6, 0.2, 0.9, 0.1, 8}});
    double worst = 0;
    for (auto [s0, s1] : {std::pair{0.0, 1.0}, std::pair{1.0, 0.0}, std::pair{0.1, 0.3},
                          std::pair{0.3, 0.5}, std::pair{0.5, 0.3}, std::pair{0.4, 0.6}}) {
        for (double length : {1e-9, 0.1, 2.0, 50.0}) {
            worst = std::max(worst, segment_error(tf, s0, s1, length));
        }
    }
    const SegmentRGBA clear = integrate_segment(tf, 0.1, 0.3, 10.0);
    EXPECT_EQ(clear.a, 0);
    EXPECT_EQ(clear.g, 0);
    std::printf("integrate_segment, tau zero on part: max rel error %.3g\n", worst);
    EXPECT_LT(worst, 1e-12);
}

TEST(IntegrateSegment, SteepTransferFunction) {
    // tau from 0 to 1e4 over a scalar width of 1e-9.
    const TransferFunction tf({{0.5, 0, 1, 0, 0}, {0.5 + 1e-9, 1, 0, 1, 1e4}});
    double worst = 0;
    for (auto [s0, s1] : {std::pair{0.0, 1.0}, std::pair{1.0, 0.0}, std::pair{0.5, 0.5 + 1e-9},
                          std::pair{0.5 + 2e-10, 0.5 + 7e-10}}) {
        for (double length : {1e-3, 1.0, 100.0}) {
            worst = std::max(worst, segment_error(tf, s0, s1, length));
        }
    }
    std::printf("integrate_segment, steep: max rel error %.3g\n", worst);
    EXPECT_LT(worst, 1e-12);
}

// Splitting a segment at a scalar and compositing the halves front to back gives the whole.
TEST(IntegrateSegment, SplitHalvesCompositeToTheWhole) {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> u01(0, 1);
    for (int i = 0; i < 3000; ++i) {
        const TransferFunction tf = i % 3 == 0 ? default_tf(0, 1, 3) : random_tf(rng);
        const double s0 = -1.5 + 4 * u01(rng), s1 = -1.5 + 4 * u01(rng);
        const double length = std::pow(10.0, -6 + 7 * u01(rng)) / std::max(tf.max_tau(), 1e-3);
        const double f = u01(rng);
        const double sm = s0 + f * (s1 - s0);
        if (sm == s0 || sm == s1 || s0 == s1) continue;
        const double l1 = length * ((sm - s0) / (s1 - s0)), l2 = length * ((s1 - sm) / (s1 - s0));
        const SegmentRGBA whole = integrate_segment(tf, s0, s1, length);
        const SegmentRGBA parts =
            over(integrate_segment(tf, s0, sm, l1), integrate_segment(tf, sm, s1, l2));
        // Depths stay below ~10, so (1 - a_front) keeps relative accuracy to ~1e-12.
        const double scale = std::max(whole.a, 1e-300);
        EXPECT_NEAR(parts.a, whole.a, 1e-12 * scale) << i;
        EXPECT_NEAR(parts.r, whole.r, 1e-12 * std::max(whole.r, 1e-6 * scale)) << i;
        EXPECT_NEAR(parts.g, whole.g, 1e-12 * std::max(whole.g, 1e-6 * scale)) << i;
        EXPECT_NEAR(parts.b, whole.b, 1e-12 * std::max(whole.b, 1e-6 * scale)) << i;
    }
}

TEST(IntegrateSegment, BoundsAndMonotonicity) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u01(0, 1);
    for (int i = 0; i < 3000; ++i) {
        const TransferFunction tf = random_tf(rng);
        const double s0 = -1.5 + 4 * u01(rng), s1 = -1.5 + 4 * u01(rng);
        const double length = std::pow(10.0, -12 + 16 * u01(rng)) / std::max(tf.max_tau(), 1e-3);
        double cmax = 0;
        for (const ControlPoint& p : tf.points()) cmax = std::max({cmax, p.r, p.g, p.b});
        const SegmentRGBA x = integrate_segment(tf, s0, s1, length);
        ASSERT_GE(x.a, 0);
        ASSERT_LE(x.a, 1);
        if (length * tf.max_tau() < 30) {
            EXPECT_LT(x.a, 1);
        }
        for (double c : {x.r, x.g, x.b}) {
            ASSERT_GE(c, 0);
            EXPECT_LE(c, x.a * cmax * (1 + 1e-13)) << i;
        }
        // Longer segments (same scalars) are at least as opaque.
        const SegmentRGBA y = integrate_segment(tf, s0, s1, length * 1.25);
        EXPECT_GE(y.a, x.a) << i;
    }
}

TEST(IntegrateSegment, ClampedOutsideTheRange) {
    // Outside [smin, smax] the function is constant: a segment there is the constant form.
    const TransferFunction tf = default_tf(0, 1, 2);
    const SegmentRGBA a = integrate_segment(tf, 2.0, 5.0, 0.7);
    const SegmentRGBA b = integrate_segment(tf, 1.0, 1.0, 0.7);
    EXPECT_NEAR(a.a, b.a, 1e-15);
    EXPECT_NEAR(a.r, b.r, 1e-15);
    EXPECT_LT(segment_error(tf, -3.0, 4.0, 0.7), 1e-13);
}

TEST(IntegrateSegment, ScalarRangeBeyondDoubleRange) {
    // s1 - s0 overflows: the piece lengths are computed from halved scalars.
    const TransferFunction tf({{0, 1, 0, 0, 0.5}, {1, 0, 0, 1, 2}});
    const double big = 1e308;
    EXPECT_LT(segment_error(tf, -big, big, 1.0), 1e-12);
    EXPECT_LT(segment_error(tf, big, -big, 3.0), 1e-12);
}

TEST(IntegrateSegment, ExtremeInputsStayFinite) {
    const double big = std::numeric_limits<double>::max();
    const TransferFunction tf({{0, 1, 0.5, 0, 0}, {1, 0, 0.5, 1, 1e300}});
    for (double length : {1e-320, 1e-300, 1.0, 1e10, 1e300, big}) {
        for (auto [s0, s1] : {std::pair{0.0, 1.0}, std::pair{1.0, 0.0}, std::pair{0.0, 1e-300},
                              std::pair{-big, big}, std::pair{big, -big}, std::pair{0.5, 0.5}}) {
            for (const Integrator& integ : {Integrator{IntegratorKind::exact, 1},
                                            Integrator{IntegratorKind::piecewise_constant, 1},
                                            Integrator{IntegratorKind::riemann, 3}}) {
                const SegmentRGBA x = integ(tf, s0, s1, length);
                EXPECT_TRUE(std::isfinite(x.r) && std::isfinite(x.g) && std::isfinite(x.b) &&
                            std::isfinite(x.a))
                    << integ.name() << " " << s0 << " " << s1 << " " << length;
                EXPECT_GE(x.a, 0);
                EXPECT_LE(x.a, 1);
            }
        }
    }
}
