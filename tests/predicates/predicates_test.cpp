#include "predicates/predicates.h"
#include "reference.h"

#include <gtest/gtest.h>
#include <random>

using namespace vo;
using vo::test::ref_orient2d;
using vo::test::ref_orient3d;
using vo::test::ref_orient_dir;
using vo::test::ref_ray_side;

namespace {

double naive_orient2d(Vec2 a, Vec2 b, Vec2 c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}
double naive_orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    return dot(cross(b - a, c - a), d - a);
}

} // namespace

// Kettner et al.'s classroom example: points near the line y = x, a grid of ulp perturbations.
// Plain doubles get many signs wrong; the filtered predicate matches the GMP reference always.
TEST(Orient2d, UlpGridNearALine) {
    ExactContext ctx;
    Vec2 q{12, 12}, r{24, 24};
    int naive_wrong = 0;
    for (int i = 0; i < 64; ++i)
        for (int j = 0; j < 64; ++j) {
            Vec2 p{0.5 + i * 0x1p-53, 0.5 + j * 0x1p-53};
            Sign ref = ref_orient2d(p, q, r);
            ASSERT_EQ(orient2d(p, q, r, ctx), ref) << i << " " << j;
            if (sign_of(naive_orient2d(p, q, r)) != ref) ++naive_wrong;
        }
    EXPECT_GT(naive_wrong, 100);                       // floats really fail here
    EXPECT_GT(ctx.stats[PredicateKind::orient2d], 0u); // and the fallback really ran
}

// Points exactly coplanar (d = a + m (b - a) + n (c - a) in exact lattice arithmetic), far from
// the origin: the true sign is zero, floats usually say otherwise.
TEST(Orient3d, ExactlyCoplanarLatticePoints) {
    ExactContext ctx;
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<int64_t> big(-(1ll << 26), 1ll << 26);
    std::uniform_int_distribution<int> small(-3, 3);
    int naive_wrong = 0, n = 2000;
    for (int k = 0; k < n; ++k) {
        Vec3 off{1e6, -2e6, 3e6};
        auto lat = [&] { return Vec3{double(big(rng)), double(big(rng)), double(big(rng))}; };
        Vec3 u = lat(), v = lat();
        Vec3 a = off + Vec3{double(small(rng)), double(small(rng)), double(small(rng))};
        Vec3 b = a + u, c = a + v;
        int m = small(rng), l = small(rng);
        Vec3 d = a + (double(m) * u + double(l) * v);
        // All values are integers below 2^53: the constructions above are exact.
        ASSERT_EQ(ref_orient3d(a, b, c, d), Sign::zero);
        Vec3 e = d + Vec3{0, 0, double(small(rng))}; // a small lift: tiny non-zero det
        for (const Vec3& x : {d, e}) {
            Sign ref = ref_orient3d(a, b, c, x);
            ASSERT_EQ(orient3d(a, b, c, x, ctx), ref);
            ASSERT_EQ(orient3d(b, c, a, x, ctx), ref); // cyclic invariance
            ASSERT_EQ(orient3d(b, a, c, x, ctx), -ref);
            if (sign_of(naive_orient3d(b, c, a, x)) != ref) ++naive_wrong;
        }
    }
    EXPECT_GT(naive_wrong, 0);
}

// Near-degenerate random inputs at many scales and offsets: the filtered predicates always agree
// with the reference, whatever the filter decided.
TEST(Predicates, AgreeWithReferenceAcrossScales) {
    ExactContext ctx;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (double scale : {1e-8, 1e-3, 1.0, 1e3, 1e8}) {
        for (double offset : {0.0, 1.0, 1e6}) {
            for (int k = 0; k < 300; ++k) {
                auto pt = [&] {
                    return Vec3{offset + scale * unit(rng), offset + scale * unit(rng),
                                offset + scale * unit(rng)};
                };
                Vec3 a = pt(), b = pt(), c = pt();
                // d on (a rounded version of) the plane of a, b, c.
                double s = unit(rng), t = unit(rng);
                Vec3 d = a + s * (b - a) + t * (c - a);
                Vec3 dir{unit(rng), unit(rng), unit(rng)};
                ASSERT_EQ(orient3d(a, b, c, d, ctx), ref_orient3d(a, b, c, d));
                ASSERT_EQ(orient_dir(a, b, c, d - a, ctx), ref_orient_dir(a, b, c, d - a));
                ASSERT_EQ(orient_dir(a, b, c, dir, ctx), ref_orient_dir(a, b, c, dir));
                ASSERT_EQ(ray_side(a, b, d, c - d, ctx), ref_ray_side(a, b, d, c - d));
                ASSERT_EQ(ray_side(a, b, c, dir, ctx), ref_ray_side(a, b, c, dir));
            }
        }
    }
    EXPECT_GT(ctx.stats.total(), 0u);
}

TEST(Predicates, FloatOnlyModeTakesTheFloatSign) {
    ExactContext exact_ctx, float_ctx{Arith::float_only, {}};
    Vec2 q{12, 12}, r{24, 24};
    int differ = 0;
    for (int i = 0; i < 32; ++i) {
        Vec2 p{0.5 + i * 0x1p-53, 0.5};
        Sign fs = orient2d(p, q, r, float_ctx);
        EXPECT_EQ(fs, sign_of(naive_orient2d(p, q, r)));
        if (fs != orient2d(p, q, r, exact_ctx)) ++differ;
    }
    EXPECT_GT(differ, 0);
    EXPECT_EQ(float_ctx.stats[PredicateKind::orient2d], exact_ctx.stats[PredicateKind::orient2d]);
}

TEST(Predicates, ExtremeMagnitudesFallBackAndStayExact) {
    ExactContext ctx;
    // Factors outside [2^-200, 2^200] are never decided by the filter.
    Vec3 a{0, 0, 0}, b{1e-300, 0, 0}, c{0, 1e-300, 0}, d{0, 0, 1e-300};
    EXPECT_EQ(orient3d(a, b, c, d, ctx), Sign::positive);
    Vec3 B{1e250, 0, 0}, C{0, 1e250, 0}, D{0, 0, -1e250};
    EXPECT_EQ(orient3d(a, B, C, D, ctx), Sign::negative);
    EXPECT_EQ(ctx.stats[PredicateKind::orient3d], 2u);
    // Ordinary inputs are decided inline.
    EXPECT_EQ(orient3d(a, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, ctx), Sign::positive);
    EXPECT_EQ(ctx.stats[PredicateKind::orient3d], 2u);
}

TEST(Predicates, ClosedVolumeOfUnitTetAndCube) {
    ExactContext ctx;
    Vec3 p[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    int tris[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    EXPECT_EQ(closed_volume(p, tris, 4, ctx), Sign::positive);
    int flipped[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}};
    EXPECT_EQ(closed_volume(p, flipped, 4, ctx), Sign::negative);
    Vec3 flat[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    EXPECT_EQ(closed_volume(flat, tris, 4, ctx), Sign::zero);
}

TEST(Predicates, CrossDotSeesFoldedQuads) {
    ExactContext ctx;
    Vec3 a{0, 0, 0}, b{1, 0, 0}, c{1, 1, 0}, d{0, 1, 0};
    EXPECT_EQ(cross_dot(a, b, c, a, c, d, ctx), Sign::positive); // convex quad
    Vec3 bow{1, 1, 0}, tie{1, 0, 0};                             // bow tie: a, bow, tie, d
    EXPECT_EQ(cross_dot(a, bow, tie, a, tie, d, ctx), Sign::negative);
}
