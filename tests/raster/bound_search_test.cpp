// An adversarial search against the filters' error bounds (issue 17: how much of a bound do
// real errors use?). A seeded hill climb moves one input coordinate by 1-3 ulps at a time and
// keeps every move that does not lower the audited share of the bound (ExactStats::bound_use:
// |float value - exact value| / bound, exact via the audit). The derived bounds are sound, so
// no input reaches a share of 1; a bound scaled 16x too small is exceeded by what the search
// finds. The largest shares found are printed: they say how far above the worst error a search
// can produce each bound sits (docs/fuzz-campaigns.md, "How much of each bound the errors use").
#include "families/rng.h"
#include "predicates/predicates.h"
#include "raster/plane_hits.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace vo;
using families::Rng;

namespace {

template <std::size_t N>
using Inputs = std::array<Vec3, N>;

// The share of its bound the one decision `decide(inputs, ctx)` used, under an audit with the
// bound of `kind` scaled by `scale` (0 when the filter did not decide: the exact path ran).
template <std::size_t N, typename Decide>
double share_of(const Inputs<N>& v, PredicateKind kind, double scale, Decide&& decide) {
    ExactContext ctx(Arith::exact);
    ctx.policy.set_audit(true);
    ctx.policy.set_bound_scale(kind, scale);
    decide(v, ctx);
    return ctx.stats.bound_use[static_cast<std::size_t>(kind)];
}

// The largest share found from `starts` random starting inputs in [-1, 1]^3, each climbed for
// `steps` moves of one coordinate by 1-3 ulps.
template <std::size_t N, typename Decide>
double climb(PredicateKind kind, double scale, uint64_t seed, int starts, int steps,
             Decide&& decide) {
    Rng rng(seed);
    double best = 0;
    for (int s = 0; s < starts; ++s) {
        Inputs<N> v;
        for (Vec3& p : v) p = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        double cur = share_of(v, kind, scale, decide);
        for (int k = 0; k < steps; ++k) {
            Inputs<N> w = v;
            double& x = w[rng.below(N)][static_cast<int>(rng.below(3))];
            const int ulps = static_cast<int>(rng.below(6)) - 3;
            for (int u = 0; u < std::abs(ulps); ++u)
                x = std::nextafter(x, ulps > 0 ? INFINITY : -INFINITY);
            const double next = share_of(w, kind, scale, decide);
            if (next >= cur) cur = next, v = w;
        }
        best = std::fmax(best, cur);
    }
    return best;
}

// The depth order of two plane hits (raster/plane_hits.h): planes (v0, v1, v2), (v3, v4, v5), ray
// (v6, v7); the signs of N.d only flip the result, not the value the filter bounds.
Sign plane_hits(const Inputs<8>& v, ExactContext& ctx) {
    return compare_plane_hits(v[0], v[1], v[2], Sign::positive, v[3], v[4], v[5], Sign::positive,
                              v[6], v[7], 1.0, ctx);
}

Sign orient3d_of(const Inputs<4>& v, ExactContext& ctx) {
    return orient3d(v[0], v[1], v[2], v[3], ctx);
}

Sign ray_side_of(const Inputs<4>& v, ExactContext& ctx) {
    return ray_side(v[0], v[1], v[2], v[3], ctx);
}

constexpr int kStarts = 8, kSteps = 12000;

} // namespace

TEST(BoundSearch, PlaneHitsStayWithinTheDepthBound) {
    const double best = climb<8>(PredicateKind::hit_depth, 1.0, 17, kStarts, kSteps, plane_hits);
    std::printf("plane hits: largest share of the depth bound found %.3f\n", best);
    EXPECT_GT(best, 0.01); // the search measures something
    EXPECT_LT(best, 1.0);  // and the bound holds against it
}

TEST(BoundSearch, Orient3dAndRaySideStayWithinTheirBounds) {
    const double o = climb<4>(PredicateKind::orient3d, 1.0, 18, kStarts, kSteps, orient3d_of);
    const double r = climb<4>(PredicateKind::ray_side, 1.0, 19, kStarts, kSteps, ray_side_of);
    std::printf("orient3d: largest share found %.3f; ray_side: %.3f\n", o, r);
    EXPECT_GT(o, 0.01);
    EXPECT_LT(o, 1.0);
    EXPECT_GT(r, 0.01);
    EXPECT_LT(r, 1.0);
}

// The search has the power to see a bound 16x too small (the self-test's mutant-bound-depth):
// the shares it finds then exceed 1, which the audit reports as a disagreement.
TEST(BoundSearch, SeesADepthBoundSixteenTimesTooSmall) {
    const double best =
        climb<8>(PredicateKind::hit_depth, 1.0 / 16, 17, kStarts, kSteps, plane_hits);
    EXPECT_GT(best, 1.0);
}
