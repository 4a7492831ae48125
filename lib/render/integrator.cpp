#include "render/integrator.h"

#include "core/check.h"
#include "core/error.h"
#include "render/integrator_tables.h"
#include "render/special_functions.h"

#include <algorithm>
#include <charconv>
#include <cmath>

// Derivation (SPEC §4; HARD-PARTS §8). On one piece, in the unit variable u = t / l,
//   tau(u) = A (1-u) + B u,  T(u) = integral_0^u tau = A u + k u^2 / 2,  k = B - A,
//   D = T(1) = (A + B) / 2,  c(u) = c_f (1-u) + c_b u.
// Since tau exp(-T) = -d/du exp(-T), integration by parts gives
//   C = c_f (1 - E) + c_b (E - exp(-D)),   E = integral_0^1 exp(-T(u)) du  (mean transmittance),
// so front = 1 - E and back = E - exp(-D), both >= 0 (exp(-D) <= E <= 1): a non-negative
// combination of the colours, accurate per component whenever the two weights are.
//
// Regimes of emission_weights (seams: D = 0.25 and the sign of k):
//  * series (0 < D < 0.25): with kappa = k / (2D) = (B-A)/(A+B) in [-1, 1],
//      front = D sum_n (-D)^n q_n(kappa),
//      q_n(kappa) = (1/n!) integral_0^1 (1-u) (1 + kappa (2u-1)) (u + kappa (u^2-u))^n du,
//    exact rational coefficients (gen_integrator_tables.py), truncated after q_N, N in {4, 7, 9,
//    11}, the first of these whose tail is below 2^-56 relative for D, and back = opacity - front
//    with opacity = -expm1(-D); front / opacity and back / opacity stay near [1/3, 2/3] here
//    (exactly so as D -> 0), so the subtraction loses at most a factor ~3. The closed forms below
//    would cancel like 1/D^2.
//  * constant (k == 0): E = (1 - exp(-D)) / D. (Only exactly: for large D a tiny k still
//    matters to first order, E ~ 1/A rather than 1/D, a relative change of k / (2D), while the
//    two forms below stay accurate for any k != 0 down to one ulp of max(A, B).)
//  * rising (k > 0): completing the square, with h = sqrt(2k), z0 = A / h, z1 = B / h
//    (z1^2 - z0^2 = D),
//      E = sqrt(pi) / h (erfcx(z0) - exp(-D) erfcx(z1)),
//    no overflow (erfcx <= 1 for z >= 0) and no cancellation for D >= 0.25: erfcx is
//    decreasing and z1 > z0, so the difference keeps at least 1 - exp(-D) > 0.22 of its first
//    term (condition number below 9; measured below 3.1).
//  * falling (k < 0): tau decreases, the quadratic term has the other sign, and with
//    h = sqrt(-2k), y0 = A / h > y1 = B / h (y0^2 - y1^2 = D),
//      E = 2 / h (dawson(y0) - exp(-D) dawson(y1)),
//    whose condition number stays below 9 for D >= 0.25 (measured on a dense grid of A, B/A
//    with mpmath; the worst is near D = 0.29, B/A = 0.93).
//  In the last three, front = 1 - E and back = E - exp(-D) lose at most a factor ~7 at
//  D = 0.25 (E <= 0.94, E - exp(-D) >= E / 7) and nothing for large D; opacity = 1 - exp(-D)
//  loses at most 2 bits (exp(-D) <= 0.78); exp(-D) may underflow to 0 (D > 745), which is then
//  exact to double precision. Altogether the error grows like 1 / D^2 towards the seam at 0.25:
//  measured below 1.5e-14 there and ~1e-15 from D = 1 on; the series stays below 1e-15.
//  erfcx / dawson: render/special_functions.h (tables, relative error < 1.2e-15).
//  * opaque (D > 1e300, also infinite): the limit front = opacity = 1, back = 0.

namespace vo {

namespace {

constexpr double kSeriesDepth = 0.25;
constexpr double kOpaqueDepth = 1e300;
constexpr double kSqrtPi = 1.77245385090551602729816748334;

// front / D from the series truncated after q_N; fully unrolled for a fixed N, so that the
// only data-dependent branch is the choice of N below.
template <int N>
double front_series_over_depth(double depth, double kappa) {
    double sum = 0;
#pragma GCC unroll 16
    for (int n = N; n >= 0; --n) {
        const double* q = detail::kFrontSeries + n * (n + 3) / 2;
        double p = q[n + 1];
#pragma GCC unroll 16
        for (int j = n; j >= 0; --j) p = p * kappa + q[j];
        sum = sum * -depth + p;
    }
    return sum;
}

// Four truncation orders (4, 7, 9, 11), each used up to the depth where it is accurate.
double front_series(double depth, double kappa) {
    static_assert(detail::kFrontSeriesMaxOrder == 11);
    const double* limit = detail::kFrontSeriesMaxDepth;
    if (depth <= limit[4]) return front_series_over_depth<4>(depth, kappa);
    if (depth <= limit[7]) return front_series_over_depth<7>(depth, kappa);
    if (depth <= limit[9]) return front_series_over_depth<9>(depth, kappa);
    return front_series_over_depth<11>(depth, kappa);
}

// Mean transmittance E of a piece with D >= kSeriesDepth (constant, rising, falling). The
// rising and falling forms share one code path (no branch on the sign of k).
double mean_transmittance(double A, double B, double depth, double opacity, double exp_depth) {
    const double k = B - A;
    if (k == 0) return opacity / depth;
    const bool falling = k < 0;
    const double inv_h = 1.0 / std::sqrt(2.0 * std::fabs(k));
    const double f0 = erfcx_or_dawson(falling, A * inv_h);
    const double f1 = erfcx_or_dawson(falling, B * inv_h);
    const double d = static_cast<double>(falling); // 2 or sqrt(pi) without a branch (exact)
    return (d * 2.0 + (1.0 - d) * kSqrtPi) * inv_h * (f0 - exp_depth * f1);
}

SegmentRGBA constant_segment(const TfSample& f, double length) {
    const double a = -std::expm1(-(f.tau * length));
    return {f.c.r * a, f.c.g * a, f.c.b * a, a};
}

SegmentRGBA one_piece(const TfSample& f, const TfSample& b, double length) {
    const EmissionWeights w = emission_weights(length * f.tau, length * b.tau);
    return {f.c.r * w.front + b.c.r * w.back, f.c.g * w.front + b.c.g * w.back,
            f.c.b * w.front + b.c.b * w.back, w.opacity};
}

// Calls piece(l, front sample, back sample) for each linear piece of the segment, front to
// back, until it returns false. The segment is split at the control points strictly between s0
// and s1; at a jump the two pieces take the one-sided values. Requires s0 != s1, length > 0.
template <typename Piece>
void for_each_piece(const TransferFunction& tf, double s0, double s1, double length,
                    Piece&& piece) {
    const bool up = s0 < s1;
    // Piece length = length * (sb - sa) / (s1 - s0); with halved scalars if s1 - s0 overflows.
    const double h = std::isfinite(s1 - s0) ? 1.0 : 0.5;
    const double inv_ds = 1.0 / (h * s1 - h * s0);
    int p = tf.interval_toward(s0, up);
    double sa = s0;
    TfSample fa = tf.sample_in(p, s0);
    for (;;) {
        const double end = up ? tf.interval_hi(p) : tf.interval_lo(p);
        const bool last = up ? s1 <= end : s1 >= end;
        const double sb = last ? s1 : end;
        const TfSample fb = tf.sample_in(p, sb);
        const double l = last && sa == s0 ? length : length * ((h * sb - h * sa) * inv_ds);
        if (!piece(l, fa, fb) || last) return;
        p = tf.interval_toward(sb, up);
        sa = sb;
        fa = tf.sample_in(p, sb);
    }
}

SegmentRGBA multi_piece(const TransferFunction& tf, double s0, double s1, double length) {
    double r = 0, g = 0, b = 0, depth = 0;
    for_each_piece(tf, s0, s1, length, [&](double l, const TfSample& fs, const TfSample& bs) {
        const double A = l * fs.tau, B = l * bs.tau;
        const EmissionWeights w = emission_weights(A, B);
        const double att = depth == 0 ? 1.0 : std::exp(-depth); // pieces in front
        r += att * (fs.c.r * w.front + bs.c.r * w.back);
        g += att * (fs.c.g * w.front + bs.c.g * w.back);
        b += att * (fs.c.b * w.front + bs.c.b * w.back);
        depth += 0.5 * (A + B);
        return att > 0; // once the transmittance underflows, nothing behind can show
    });
    return {r, g, b, -std::expm1(-depth)};
}

} // namespace

const char* to_string(WeightRegime r) {
    switch (r) {
    case WeightRegime::zero:
        return "zero";
    case WeightRegime::series:
        return "series";
    case WeightRegime::constant:
        return "constant";
    case WeightRegime::rising:
        return "rising";
    case WeightRegime::falling:
        return "falling";
    case WeightRegime::opaque:
        return "opaque";
    }
    return "?";
}

WeightRegime emission_regime(double A, double B) {
    const double depth = 0.5 * (A + B);
    if (depth == 0) return WeightRegime::zero;
    if (depth < kSeriesDepth) return WeightRegime::series;
    if (!(depth <= kOpaqueDepth)) return WeightRegime::opaque;
    const double k = B - A;
    if (k == 0) return WeightRegime::constant;
    return k > 0 ? WeightRegime::rising : WeightRegime::falling;
}

EmissionWeights emission_weights(double A, double B) {
    VO_DCHECK(A >= 0 && B >= 0);
    const double depth = 0.5 * (A + B);
    if (depth == 0) return {};
    if (depth < kSeriesDepth) {
        const double front = depth * front_series(depth, (B - A) / (A + B));
        const double opacity = -std::expm1(-depth);
        return {front, opacity - front, opacity};
    }
    if (!(depth <= kOpaqueDepth)) return {1, 0, 1};
    const double exp_depth = std::exp(-depth);
    // 1 - exp(-D) loses at most 2 bits for D >= 0.25 (exp(-D) <= 0.78); one call, no branch.
    const double opacity = 1.0 - exp_depth;
    const double e = mean_transmittance(A, B, depth, opacity, exp_depth);
    return {1.0 - e, e - exp_depth, opacity};
}

SegmentRGBA integrate_segment(const TransferFunction& tf, double s0, double s1, double length) {
    VO_CHECK(std::isfinite(s0) && std::isfinite(s1) && std::isfinite(length) && length >= 0);
    if (length == 0) return {};
    if (s0 == s1) return constant_segment(tf.sample(s0), length);
    // The common case first: s0 and s1 in one interval of the transfer function.
    const int p = tf.interval_toward(s0, s0 < s1);
    const bool one = (s1 >= tf.interval_lo(p)) & (s1 <= tf.interval_hi(p));
    if (one) return one_piece(tf.sample_in(p, s0), tf.sample_in(p, s1), length);
    return multi_piece(tf, s0, s1, length);
}

SegmentRGBA integrate_piecewise_constant(const TransferFunction& tf, double s0, double s1,
                                         double length) {
    VO_CHECK(std::isfinite(s0) && std::isfinite(s1) && std::isfinite(length) && length >= 0);
    if (length == 0) return {};
    return constant_segment(tf.sample(0.5 * s0 + 0.5 * s1), length);
}

SegmentRGBA integrate_riemann(const TransferFunction& tf, double s0, double s1, double length,
                              int steps) {
    VO_CHECK(std::isfinite(s0) && std::isfinite(s1) && std::isfinite(length) && length >= 0);
    VO_CHECK(steps >= 1 && steps <= Integrator::kMaxSteps);
    if (length == 0) return {};
    const double dt = length / steps;
    double r = 0, g = 0, b = 0, transmittance = 1, depth = 0;
    for (int i = 0; i < steps; ++i) {
        const double w = (i + 0.5) / steps;
        const TfSample f = tf.sample((1.0 - w) * s0 + w * s1); // no overflow of s1 - s0
        const double d = f.tau * dt;
        const double alpha = -std::expm1(-d);
        r += transmittance * f.c.r * alpha;
        g += transmittance * f.c.g * alpha;
        b += transmittance * f.c.b * alpha;
        transmittance *= 1.0 - alpha;
        depth += d;
    }
    return {r, g, b, -std::expm1(-depth)};
}

XraySegment xray_segment(const TransferFunction& tf, double s0, double s1, double length) {
    VO_CHECK(std::isfinite(s0) && std::isfinite(s1) && std::isfinite(length) && length >= 0);
    XraySegment x;
    if (length == 0) return x;
    auto add = [&x](double l, const TfSample& fs, const TfSample& bs) {
        // l * integral_0^1 c(u) tau(u) du with c, tau linear: weights 1/3, 1/6, 1/6, 1/3.
        const double ff = fs.tau / 3, fb = bs.tau / 6, bf = fs.tau / 6, bb = bs.tau / 3;
        x.r += l * (fs.c.r * ff + fs.c.r * fb + bs.c.r * bf + bs.c.r * bb);
        x.g += l * (fs.c.g * ff + fs.c.g * fb + bs.c.g * bf + bs.c.g * bb);
        x.b += l * (fs.c.b * ff + fs.c.b * fb + bs.c.b * bf + bs.c.b * bb);
        x.depth += l * (0.5 * fs.tau + 0.5 * bs.tau);
        return true;
    };
    if (s0 == s1) {
        const TfSample f = tf.sample(s0);
        add(length, f, f);
    } else {
        for_each_piece(tf, s0, s1, length, add);
    }
    return x;
}

// ---- the Integrator dispatcher ------------------------------------------------------------

const char* to_string(IntegratorKind k) {
    switch (k) {
    case IntegratorKind::exact:
        return "exact";
    case IntegratorKind::piecewise_constant:
        return "piecewise_constant";
    case IntegratorKind::riemann:
        return "riemann";
    }
    return "?";
}

SegmentRGBA Integrator::operator()(const TransferFunction& tf, double s0, double s1,
                                   double length) const {
    switch (kind) {
    case IntegratorKind::exact:
        return integrate_segment(tf, s0, s1, length);
    case IntegratorKind::piecewise_constant:
        return integrate_piecewise_constant(tf, s0, s1, length);
    case IntegratorKind::riemann:
        return integrate_riemann(tf, s0, s1, length, steps);
    }
    VO_CHECK_MSG(false, "unknown integrator kind");
    return {};
}

void Integrator::validate() const {
    VO_CHECK(kind == IntegratorKind::exact || kind == IntegratorKind::piecewise_constant ||
             kind == IntegratorKind::riemann);
    VO_CHECK(steps >= 1 && steps <= kMaxSteps);
}

std::string Integrator::name() const {
    if (kind == IntegratorKind::riemann) return "riemann:" + std::to_string(steps);
    return to_string(kind);
}

Integrator Integrator::parse(std::string_view text, const std::string& source) {
    if (text == "exact") return {IntegratorKind::exact, 1};
    if (text == "piecewise_constant") return {IntegratorKind::piecewise_constant, 1};
    constexpr std::string_view prefix = "riemann:";
    if (text.substr(0, prefix.size()) == prefix) {
        const std::string_view digits = text.substr(prefix.size());
        int n = 0;
        auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
        if (ec == std::errc() && end == digits.data() + digits.size() && n >= 1 && n <= kMaxSteps)
            return {IntegratorKind::riemann, n};
        throw InputError(source, "",
                         "riemann needs a step count in [1, " + std::to_string(kMaxSteps) +
                             "], found '" + std::string(digits) + "'");
    }
    throw InputError(source, "",
                     "unknown integrator '" + std::string(text) +
                         "' (expected exact, piecewise_constant or riemann:N)");
}

} // namespace vo
