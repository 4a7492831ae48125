#include "render/integrator.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/check.h"
#include "core/error.h"
#include "render/integrator_tables.h"
#include "render/special_functions.h"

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
//    exact rational coefficients (gen_integrator_tables.py), truncated after the first N with
//    tail below 2^-56 relative (N <= 11; N = 0 for D < 1.7e-17), and back = opacity - front with
//    opacity = -expm1(-D); front / opacity and back / opacity lie in [1/3, 2/3] here, so the
//    subtraction loses at most a factor 3. The closed forms below would cancel like 1/D^2.
//  * constant (k == 0): E = (1 - exp(-D)) / D. (Only exactly: for large D a tiny k still
//    matters to first order, E ~ 1/A rather than 1/D, a relative change of k / (2D), while the
//    two forms below stay accurate for any k != 0 down to one ulp of max(A, B).)
//  * rising (k > 0): completing the square, with h = sqrt(2k), z0 = A / h, z1 = B / h
//    (z1^2 - z0^2 = D),
//      E = sqrt(pi) / h (erfcx(z0) - exp(-D) erfcx(z1)),
//    no overflow (erfcx <= 1 for z >= 0) and no cancellation for D >= 0.25: erfcx is
//    decreasing and z1 > z0, so the difference keeps at least 1 - exp(-D) of its first term.
//  * falling (k < 0): tau decreases, the quadratic term has the other sign, and with
//    h = sqrt(-2k), y0 = A / h > y1 = B / h (y0^2 - y1^2 = D),
//      E = 2 / h (dawson(y0) - exp(-D) dawson(y1)),
//    whose condition number stays below 5 for D >= 0.25 (measured on a dense grid of A, B/A).
//  In the last three, front = 1 - E and back = E - exp(-D) lose at most a factor ~7 at
//  D = 0.25 (E <= 0.94, E - exp(-D) >= E / 7) and nothing for large D; exp(-D) may underflow
//  to 0 (D > 745), which is then exact to double precision.
//  * opaque (D > 1e300, also infinite): the limit front = opacity = 1, back = 0.

namespace vo {

namespace {

constexpr double kSeriesDepth = 0.25;
constexpr double kOpaqueDepth = 1e300;
constexpr double kSqrtPi = 1.77245385090551602729816748334;

// front / D from the series, truncated at the first order accurate for D.
double front_series_over_depth(double depth, double kappa) {
    int order = 0;
    while (depth > detail::kFrontSeriesMaxDepth[order]) ++order;
    VO_DCHECK(order <= detail::kFrontSeriesMaxOrder);
    double sum = 0;
    for (int n = order; n >= 0; --n) {
        const double* q = detail::kFrontSeries + n * (n + 3) / 2;
        double p = q[n + 1];
        for (int j = n; j >= 0; --j) p = p * kappa + q[j];
        sum = sum * -depth + p;
    }
    return sum;
}

// Mean transmittance E of a piece with D >= kSeriesDepth (constant, rising, falling).
double mean_transmittance(double A, double B, double depth, double opacity, double exp_depth) {
    const double k = B - A;
    if (k == 0) return opacity / depth;
    const double inv_h = 1.0 / std::sqrt(2.0 * std::fabs(k));
    if (k > 0) {
        return kSqrtPi * inv_h * (erfcx_nonneg(A * inv_h) - exp_depth * erfcx_nonneg(B * inv_h));
    }
    return 2.0 * inv_h * (dawson_nonneg(A * inv_h) - exp_depth * dawson_nonneg(B * inv_h));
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
    const int n = tf.size();
    const bool up = s0 < s1;
    int p = up ? tf.count_at_or_below(s0) : tf.count_below(s0);
    double sa = s0;
    TfSample fa = tf.sample_in(p, s0);
    for (;;) {
        const bool last = up ? (p == n || s1 <= tf.point_s(p)) : (p == 0 || s1 >= tf.point_s(p - 1));
        const double sb = last ? s1 : tf.point_s(up ? p : p - 1);
        const TfSample fb = tf.sample_in(p, sb);
        const double l = last && sa == s0 ? length : length * ((sb - sa) / (s1 - s0));
        if (!piece(l, fa, fb) || last) return;
        p = up ? tf.count_at_or_below(sb) : tf.count_below(sb);
        sa = sb;
        fa = tf.sample_in(p, sb);
    }
}

SegmentRGBA multi_piece(const TransferFunction& tf, double s0, double s1, double length) {
    double r = 0, g = 0, b = 0, depth = 0;
    for_each_piece(tf, s0, s1, length, [&](double l, const TfSample& f, const TfSample& k) {
        const double A = l * f.tau, B = l * k.tau;
        const EmissionWeights w = emission_weights(A, B);
        const double att = depth == 0 ? 1.0 : std::exp(-depth);
        r += att * (f.c.r * w.front + k.c.r * w.back);
        g += att * (f.c.g * w.front + k.c.g * w.back);
        b += att * (f.c.b * w.front + k.c.b * w.back);
        depth += 0.5 * (A + B);
        return att > 0;  // once the transmittance underflows, nothing behind can show
    });
    return {r, g, b, -std::expm1(-depth)};
}

}  // namespace

const char* to_string(WeightRegime r) {
    switch (r) {
        case WeightRegime::zero: return "zero";
        case WeightRegime::series: return "series";
        case WeightRegime::constant: return "constant";
        case WeightRegime::rising: return "rising";
        case WeightRegime::falling: return "falling";
        case WeightRegime::opaque: return "opaque";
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
        const double front = depth * front_series_over_depth(depth, (B - A) / (A + B));
        const double opacity = -std::expm1(-depth);
        return {front, opacity - front, opacity};
    }
    if (!(depth <= kOpaqueDepth)) return {1, 0, 1};
    const double exp_depth = std::exp(-depth);
    const double opacity = depth < 1 ? -std::expm1(-depth) : 1.0 - exp_depth;
    const double e = mean_transmittance(A, B, depth, opacity, exp_depth);
    return {1.0 - e, e - exp_depth, opacity};
}

SegmentRGBA integrate_segment(const TransferFunction& tf, double s0, double s1, double length) {
    VO_CHECK(std::isfinite(s0) && std::isfinite(s1) && std::isfinite(length) && length >= 0);
    if (length == 0) return {};
    if (s0 == s1) return constant_segment(tf.sample(s0), length);
    // The common case first: s0 and s1 in one interval of the transfer function.
    const int p = s0 < s1 ? tf.count_at_or_below(s0) : tf.count_below(s0);
    const bool one = s0 < s1 ? (p == tf.size() || s1 <= tf.point_s(p))
                             : (p == 0 || s1 >= tf.point_s(p - 1));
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
    const double dt = length / steps, ds = s1 - s0;
    double r = 0, g = 0, b = 0, transmittance = 1, depth = 0;
    for (int i = 0; i < steps; ++i) {
        const TfSample f = tf.sample(s0 + ((i + 0.5) / steps) * ds);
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
    auto add = [&x](double l, const TfSample& f, const TfSample& k) {
        const double ff = f.tau / 3, fk = f.tau / 6, kf = k.tau / 6, kk = k.tau / 3;
        x.r += l * (f.c.r * ff + f.c.r * kf + k.c.r * fk + k.c.r * kk);
        x.g += l * (f.c.g * ff + f.c.g * kf + k.c.g * fk + k.c.g * kk);
        x.b += l * (f.c.b * ff + f.c.b * kf + k.c.b * fk + k.c.b * kk);
        x.depth += l * (0.5 * f.tau + 0.5 * k.tau);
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
        case IntegratorKind::exact: return "exact";
        case IntegratorKind::piecewise_constant: return "piecewise_constant";
        case IntegratorKind::riemann: return "riemann";
    }
    return "?";
}

SegmentRGBA Integrator::operator()(const TransferFunction& tf, double s0, double s1,
                                   double length) const {
    switch (kind) {
        case IntegratorKind::exact: return integrate_segment(tf, s0, s1, length);
        case IntegratorKind::piecewise_constant:
            return integrate_piecewise_constant(tf, s0, s1, length);
        case IntegratorKind::riemann: return integrate_riemann(tf, s0, s1, length, steps);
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
        if (ec == std::errc() && end == digits.data() + digits.size() && n >= 1 &&
            n <= kMaxSteps)
            return {IntegratorKind::riemann, n};
        throw InputError(source, "", "riemann needs a step count in [1, " +
                                         std::to_string(kMaxSteps) + "], found '" +
                                         std::string(digits) + "'");
    }
    throw InputError(source, "",
                     "unknown integrator '" + std::string(text) +
                         "' (expected exact, piecewise_constant or riemann:N)");
}

}  // namespace vo
