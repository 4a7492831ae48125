// FilterPolicy (predicates/context.h): the audit re-decides every float decision exactly and
// keeps the first disagreement with its inputs; a bound scale below 1 makes a filter decide
// where it must not, which the audit then sees.
#include "predicates/predicates.h"
#include "reference.h"

#include <gtest/gtest.h>

using namespace vo;

namespace {

// Points near the line y = x (Kettner et al.'s grid): the exact sign is mostly non-zero and the
// float one often wrong, so a filter with a bound too small decides wrongly somewhere.
template <typename Fn>
void for_ulp_grid(Fn&& fn) {
    Vec2 q{12, 12}, r{24, 24};
    for (int i = 0; i < 64; ++i)
        for (int j = 0; j < 64; ++j) fn(Vec2{0.5 + i * 0x1p-53, 0.5 + j * 0x1p-53}, q, r);
}

} // namespace

TEST(FilterPolicy, DefaultIsInactiveAndScalesAreOne) {
    FilterPolicy p;
    EXPECT_FALSE(p.active());
    EXPECT_FALSE(p.audit());
    for (int k = 0; k < kPredicateKinds; ++k)
        EXPECT_EQ(p.bound_scale(static_cast<PredicateKind>(k)), 1.0);
    EXPECT_EQ(p.fast_bound(PredicateKind::pixel_edge, 3.0), 3.0);
    p.set_audit(true);
    EXPECT_TRUE(p.active());
    EXPECT_EQ(p.fast_bound(PredicateKind::pixel_edge, 3.0), INFINITY);
    p.set_audit(false);
    p.set_bound_scale(PredicateKind::hit_depth, 0.25);
    EXPECT_TRUE(p.active());
    EXPECT_EQ(p.fast_bound(PredicateKind::hit_depth, 4.0), 1.0);
    EXPECT_EQ(p.fast_bound(PredicateKind::orient3d, 4.0), 4.0);
    p.set_bound_scale(PredicateKind::hit_depth, 1.0);
    EXPECT_FALSE(p.active());
}

// An audit of correct filters finds nothing, counts every decision, and changes no result.
TEST(FilterPolicy, AuditOfCorrectFiltersAgreesEverywhere) {
    ExactContext plain, audited;
    audited.policy.set_audit(true);
    int n = 0;
    for_ulp_grid([&](Vec2 p, Vec2 q, Vec2 r) {
        Sign s = orient2d(p, q, r, audited);
        ASSERT_EQ(s, orient2d(p, q, r, plain));
        ASSERT_EQ(s, test::ref_orient2d(p, q, r));
        ++n;
    });
    EXPECT_EQ(audited.stats.audited[static_cast<int>(PredicateKind::orient2d)], uint64_t(n));
    EXPECT_EQ(audited.stats.disagreements(), 0u);
    EXPECT_TRUE(audited.stats.first_disagreement.empty());
    EXPECT_EQ(audited.stats.total(), plain.stats.total()); // the same fallbacks ran
}

// A bound 2^-20 of the derived one decides wrongly near the line; the audit sees it and keeps the
// literal inputs, from which the exact predicate reproduces the disagreement.
TEST(FilterPolicy, AuditCatchesABoundTooSmall) {
    ExactContext ctx;
    ctx.policy.set_bound_scale(PredicateKind::orient2d, 0x1p-20);
    ctx.policy.set_audit(true);
    int wrong = 0;
    for_ulp_grid([&](Vec2 p, Vec2 q, Vec2 r) {
        wrong += orient2d(p, q, r, ctx) != test::ref_orient2d(p, q, r);
    });
    ASSERT_GT(wrong, 0);
    // Every wrong sign is a disagreement; so is every decision whose value lies outside its bound.
    EXPECT_GE(ctx.stats.disagreed[static_cast<int>(PredicateKind::orient2d)], uint64_t(wrong));
    const AuditFinding& f = ctx.stats.first_disagreement;
    ASSERT_FALSE(f.empty());
    EXPECT_EQ(f.kind, PredicateKind::orient2d);
    EXPECT_EQ(f.inputs.n, 3);
    EXPECT_EQ(f.inputs.poly, AuditPoly::orient2d);
    Vec2 a{f.inputs.p[0].x, f.inputs.p[0].y}, b{f.inputs.p[1].x, f.inputs.p[1].y},
        c{f.inputs.p[2].x, f.inputs.p[2].y};
    EXPECT_EQ(exact::orient2d(a, b, c), f.exact);
    EXPECT_GT(std::fabs(f.value), f.bound); // the filter did decide
    if (f.outside_bound)
        EXPECT_NE(exact::audit_position(f.inputs, f.value - f.bound, f.value + f.bound), 0);
    else
        EXPECT_NE(f.filter, f.exact);
}

// The audit checks each decided value against its bound exactly, so a bound too small shows
// even where every sign is right: generic points (no near-degeneracy), a bound 1/64 of the
// derived one.
TEST(FilterPolicy, AuditSeesValuesOutsideTheirBound) {
    ExactContext ctx;
    ctx.policy.set_bound_scale(PredicateKind::orient3d, 1.0 / 64);
    ctx.policy.set_audit(true);
    int signs_wrong = 0;
    for (int k = 0; k < 2000; ++k) {
        const double s = 0.1 + 1e-3 * k;
        Vec3 a{s, 0.3 * s, 0.7}, b{1.3 - s, 0.9, s * s}, c{0.2, s + 0.1, 1.1}, d{0.77, 0.2, s};
        signs_wrong += orient3d(a, b, c, d, ctx) != test::ref_orient3d(a, b, c, d);
    }
    EXPECT_EQ(signs_wrong, 0);
    EXPECT_GT(ctx.stats.disagreements(), 0u);
    EXPECT_TRUE(ctx.stats.first_disagreement.outside_bound);
}

// With the derived bounds, the same values all lie within their bounds.
TEST(FilterPolicy, DerivedBoundsHoldForEveryAuditedValue) {
    ExactContext ctx;
    ctx.policy.set_audit(true);
    for (int k = 0; k < 2000; ++k) {
        const double s = 0.1 + 1e-3 * k;
        Vec3 a{s, 0.3 * s, 0.7}, b{1.3 - s, 0.9, s * s}, c{0.2, s + 0.1, 1.1}, d{0.77, 0.2, s};
        (void)orient3d(a, b, c, d, ctx), (void)orient_dir(a, b, c, d, ctx);
        (void)ray_side(a, b, c, d, ctx), (void)det_dir(a, b, c, d, ctx);
        (void)cross_dot(a, b, c, d, b, a, ctx), (void)orient_edges(a, b, c, d, a, ctx);
    }
    EXPECT_EQ(ctx.stats.audited_total(), 12000u);
    EXPECT_EQ(ctx.stats.disagreements(), 0u);
}

// The audit notes how much of each bound the errors used: some, never more than all of it with
// the derived bounds, and more than all of it where a bound is far too small.
TEST(FilterPolicy, AuditNotesTheShareOfTheBoundUsed) {
    auto run = [](double scale) {
        ExactContext ctx;
        ctx.policy.set_bound_scale(PredicateKind::orient3d, scale);
        ctx.policy.set_audit(true);
        for (int k = 0; k < 2000; ++k) {
            const double s = 0.1 + 1e-3 * k;
            Vec3 a{s, 0.3 * s, 0.7}, b{1.3 - s, 0.9, s * s}, c{0.2, s + 0.1, 1.1}, d{0.77, 0.2, s};
            (void)orient3d(a, b, c, d, ctx);
        }
        return ctx.stats;
    };
    const ExactStats derived = run(1.0), small = run(1.0 / 64);
    const double use = derived.bound_use[static_cast<std::size_t>(PredicateKind::orient3d)];
    EXPECT_GT(use, 0.0);
    EXPECT_LE(use, 1.0);
    EXPECT_EQ(derived.bound_use[static_cast<std::size_t>(PredicateKind::ray_side)], 0.0);
    EXPECT_GT(small.bound_use[static_cast<std::size_t>(PredicateKind::orient3d)], 1.0);
    EXPECT_GT(small.disagreements(), 0u);
    ExactStats sum = derived;
    sum += small;
    EXPECT_EQ(sum.bound_use[static_cast<std::size_t>(PredicateKind::orient3d)],
              small.bound_use[static_cast<std::size_t>(PredicateKind::orient3d)]);
}

// audit_check on literal values: the error is |exact - value| and the position is exact.
TEST(FilterPolicy, AuditCheckMeasuresTheError) {
    const AuditInputs unit{"orient2d", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, AuditPoly::orient2d};
    exact::AuditCheck c = exact::audit_check(unit, 1.5, 1.0); // exact value 1
    EXPECT_EQ(c.position, 0);
    EXPECT_EQ(c.error, 0.5);
    EXPECT_EQ(exact::audit_check(unit, 1.5, 0.25).position, -1);
    EXPECT_EQ(exact::audit_check(unit, 0.5, 0.25).position, 1);
    // t = 2 on the ray from the origin along z through the plane z = 2; -1 / t = -0.5.
    const AuditInputs t{
        "hit_t", {{0, 0, 2}, {1, 0, 2}, {0, 1, 2}, {0, 0, 0}, {0, 0, 1}}, AuditPoly::hit_t};
    EXPECT_EQ(exact::audit_check(t, 2.25, 1.0).error, 0.25);
    AuditInputs inv = t;
    inv.poly = AuditPoly::inverse_hit_t;
    c = exact::audit_check(inv, -0.5, 0x1p-60);
    EXPECT_EQ(c.error, 0.0);
    EXPECT_EQ(c.position, 0);
    EXPECT_EQ(exact::audit_check(AuditInputs{}, 3.0, 1.0).error, 0.0); // no polynomial
}

// Without an audit a scaled bound silently changes results (what the self-test's mutants seed).
TEST(FilterPolicy, BoundScaleAloneChangesDecisionsSilently) {
    ExactContext ctx;
    ctx.policy.set_bound_scale(PredicateKind::orient2d, 0x1p-20);
    int wrong = 0;
    for_ulp_grid([&](Vec2 p, Vec2 q, Vec2 r) {
        wrong += orient2d(p, q, r, ctx) != test::ref_orient2d(p, q, r);
    });
    EXPECT_GT(wrong, 0);
    EXPECT_EQ(ctx.stats.disagreements(), 0u); // nobody looked
}

// float_only with an audit: the float signs the fallback would have replaced are checked too.
TEST(FilterPolicy, AuditSeesFloatOnlyDecisions) {
    ExactContext ctx{Arith::float_only};
    ctx.policy.set_audit(true);
    for_ulp_grid([&](Vec2 p, Vec2 q, Vec2 r) { (void)orient2d(p, q, r, ctx); });
    EXPECT_GT(ctx.stats.disagreements(), 0u);
}

TEST(FilterPolicy, FreshContextKeepsModeAndPolicy) {
    ExactContext ctx{Arith::float_only};
    ctx.policy.set_audit(true);
    ctx.stats[PredicateKind::orient3d] = 5;
    ExactContext c = ctx.fresh();
    EXPECT_FALSE(c.exact());
    EXPECT_TRUE(c.policy.audit());
    EXPECT_EQ(c.stats.total(), 0u);
}

TEST(FilterPolicy, StatsSumKeepsTheFirstFinding) {
    ExactStats a, b;
    AuditFinding f;
    f.kind = PredicateKind::ray_side, f.filter = Sign::positive, f.exact = Sign::zero;
    b.record_disagreement(f);
    a += b;
    EXPECT_EQ(a.disagreements(), 1u);
    EXPECT_EQ(a.first_disagreement.kind, PredicateKind::ray_side);
    AuditFinding g = f;
    g.kind = PredicateKind::orient3d;
    ExactStats c;
    c.record_disagreement(g);
    a += c;
    EXPECT_EQ(a.disagreements(), 2u);
    EXPECT_EQ(a.first_disagreement.kind, PredicateKind::ray_side);
    EXPECT_EQ(parse_predicate_kind("hit_depth"), PredicateKind::hit_depth);
    EXPECT_EQ(parse_predicate_kind("nope"), PredicateKind::count);
}
