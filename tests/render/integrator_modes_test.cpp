// The approximate integrators, the Integrator dispatcher, X-ray and MIP helpers.
#include "core/error.h"
#include "render/integrator.h"
#include "stability/reference_integral.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>

using namespace vo;

namespace {

double max_abs_diff(const SegmentRGBA& x, const SegmentRGBA& y) {
    return std::max(
        {std::fabs(x.r - y.r), std::fabs(x.g - y.g), std::fabs(x.b - y.b), std::fabs(x.a - y.a)});
}

} // namespace

TEST(ApproximateIntegrators, ExactForAConstantFunction) {
    const TransferFunction tf({{0, 0.3, 0.6, 0.9, 2.5}});
    for (double length : {1e-9, 0.1, 3.0}) {
        const SegmentRGBA e = integrate_segment(tf, 0.2, 0.8, length);
        EXPECT_LT(max_abs_diff(integrate_piecewise_constant(tf, 0.2, 0.8, length), e), 1e-15);
        EXPECT_LT(max_abs_diff(integrate_riemann(tf, 0.2, 0.8, length, 16), e), 1e-14);
    }
}

TEST(ApproximateIntegrators, RiemannOneStepIsPiecewiseConstant) {
    const TransferFunction tf = default_tf(0, 1, 4);
    for (double s0 : {0.0, 0.3, 0.9}) {
        const SegmentRGBA a = integrate_riemann(tf, s0, 1 - s0, 0.7, 1);
        const SegmentRGBA b = integrate_piecewise_constant(tf, s0, 1 - s0, 0.7);
        EXPECT_EQ(a.r, b.r);
        EXPECT_EQ(a.g, b.g);
        EXPECT_EQ(a.b, b.b);
        EXPECT_EQ(a.a, b.a);
    }
}

TEST(ApproximateIntegrators, RiemannConvergesToTheExactIntegral) {
    const TransferFunction tf = default_tf(0, 1, 3);
    const SegmentRGBA exact = integrate_segment(tf, 0.05, 0.95, 1.3);
    double previous = 1;
    std::printf("riemann error against exact (default tf, depth ~2):");
    for (int steps : {1, 4, 16, 64, 256}) {
        const double err = max_abs_diff(integrate_riemann(tf, 0.05, 0.95, 1.3, steps), exact);
        std::printf(" N=%d %.2e", steps, err);
        EXPECT_LT(err, previous) << steps;
        previous = err;
    }
    std::printf("\n");
    // Midpoint sampling of a smooth integrand: second order, so 256 steps are close.
    EXPECT_LT(previous, 1e-4);
    EXPECT_GT(max_abs_diff(integrate_piecewise_constant(tf, 0.05, 0.95, 1.3), exact), 1e-3);
}

TEST(ApproximateIntegrators, ZeroLengthIsZero) {
    const TransferFunction tf = default_tf(0, 1, 3);
    EXPECT_EQ(integrate_piecewise_constant(tf, 0, 1, 0).a, 0);
    EXPECT_EQ(integrate_riemann(tf, 0, 1, 0, 7).r, 0);
}

TEST(IntegratorDispatch, CallsTheChosenIntegrator) {
    const TransferFunction tf = default_tf(0, 1, 3);
    const Integrator exact{IntegratorKind::exact, 1};
    const Integrator pc{IntegratorKind::piecewise_constant, 1};
    const Integrator rm{IntegratorKind::riemann, 9};
    exact.validate();
    rm.validate();
    EXPECT_EQ(exact(tf, 0.1, 0.9, 2).r, integrate_segment(tf, 0.1, 0.9, 2).r);
    EXPECT_EQ(pc(tf, 0.1, 0.9, 2).r, integrate_piecewise_constant(tf, 0.1, 0.9, 2).r);
    EXPECT_EQ(rm(tf, 0.1, 0.9, 2).r, integrate_riemann(tf, 0.1, 0.9, 2, 9).r);
}

TEST(IntegratorDispatch, NamesRoundTrip) {
    for (const Integrator& i :
         {Integrator{IntegratorKind::exact, 1}, Integrator{IntegratorKind::piecewise_constant, 1},
          Integrator{IntegratorKind::riemann, 1}, Integrator{IntegratorKind::riemann, 250}}) {
        const Integrator j = Integrator::parse(i.name(), "--integrator");
        EXPECT_EQ(j.kind, i.kind);
        EXPECT_EQ(j.steps, i.steps);
    }
    EXPECT_EQ(Integrator{}.name(), "exact");
    EXPECT_EQ((Integrator{IntegratorKind::riemann, 32}).name(), "riemann:32");
}

TEST(IntegratorDispatch, BadNamesAreInputErrors) {
    for (const char* bad : {"", "Exact", "riemann", "riemann:", "riemann:0", "riemann:-3",
                            "riemann:2x", "riemann:99999999999", "simpson"}) {
        try {
            Integrator::parse(bad, "--integrator");
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const InputError& e) {
            EXPECT_EQ(e.source(), "--integrator");
        }
    }
}

// ---- X-ray and MIP ----------------------------------------------------------------------

namespace {

// integral c tau and integral tau of the reference pieces, in 50 digits.
void reference_xray(const TransferFunction& tf, double s0, double s1, double length,
                    ref::Real out[4]) {
    for (int c = 0; c < 4; ++c) out[c] = 0;
    for (const ref::RefPiece& p : ref::reference_pieces(tf, s0, s1, length)) {
        for (int c = 0; c < 3; ++c)
            out[c] += p.l *
                      (p.cf[c] * p.tau_f * 2 + p.cf[c] * p.tau_b + p.cb[c] * p.tau_f +
                       p.cb[c] * p.tau_b * 2) /
                      6;
        out[3] += p.l * (p.tau_f + p.tau_b) / 2;
    }
}

} // namespace

TEST(Xray, MatchesTheReference) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u01(0, 1);
    const TransferFunction tf(
        {{0, 0, 0, 1, 0}, {0.5, 0, 1, 1, 2}, {0.5, 1, 0, 0, 6}, {1, 1, 1, 0, 1}});
    double worst = 0;
    for (int i = 0; i < 200; ++i) {
        const double s0 = -0.5 + 2 * u01(rng), s1 = i % 10 == 0 ? s0 : -0.5 + 2 * u01(rng);
        const double length = std::pow(10.0, -6 + 8 * u01(rng));
        const XraySegment x = xray_segment(tf, s0, s1, length);
        ref::Real want[4];
        reference_xray(tf, s0, s1, length, want);
        worst = std::max({worst, ref::rel_error(x.r, want[0]), ref::rel_error(x.g, want[1]),
                          ref::rel_error(x.b, want[2]), ref::rel_error(x.depth, want[3])});
    }
    std::printf("xray_segment: max rel error %.3g\n", worst);
    EXPECT_LT(worst, 1e-14);
}

TEST(Xray, IsAdditiveAndAgreesWithTheThinLimit) {
    const TransferFunction tf = default_tf(0, 1, 3);
    const XraySegment whole = xray_segment(tf, 0.1, 0.9, 2);
    const XraySegment a = xray_segment(tf, 0.1, 0.4, 0.75), b = xray_segment(tf, 0.4, 0.9, 1.25);
    EXPECT_NEAR(a.depth + b.depth, whole.depth, 1e-14 * whole.depth);
    EXPECT_NEAR(a.r + b.r, whole.r, 1e-14 * whole.r);
    // For a thin segment, emission-absorption and X-ray agree to first order.
    const SegmentRGBA thin = integrate_segment(tf, 0.1, 0.9, 1e-9);
    const XraySegment xt = xray_segment(tf, 0.1, 0.9, 1e-9);
    EXPECT_NEAR(thin.a, xt.depth, 1e-8 * xt.depth);
    EXPECT_NEAR(thin.g, xt.g, 1e-8 * xt.g);
    EXPECT_EQ(xray_segment(tf, 0.1, 0.9, 0).depth, 0);
}

TEST(Mip, MaximumIsAtAnEnd) {
    EXPECT_EQ(max_scalar_on_segment(0.25, 0.75), 0.75);
    EXPECT_EQ(max_scalar_on_segment(0.75, 0.25), 0.75);
    EXPECT_EQ(max_scalar_on_segment(-3, -3), -3);
}
