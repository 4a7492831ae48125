#pragma once
// High-precision references for the segment integrator, shared by the stability report and the
// integrator tests (tests/render): 50-digit arithmetic
// (Boost.Multiprecision cpp_bin_float_50), Gauss-Legendre quadrature of the defining integral
// of SPEC §4, and erfcx / Dawson references. Independent of lib/render's formulas: the pieces
// are found from the control points directly and the colour integral is summed numerically.
#include "render/transfer_function.h"

#include <algorithm>
#include <boost/math/special_functions/erf.hpp>
#include <boost/math/special_functions/expm1.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <vector>

namespace vo::ref {

using Real = boost::multiprecision::cpp_bin_float_50;

// n-point Gauss-Legendre rule on [-1, 1], nodes by Newton's method on P_n in Real.
struct GaussLegendre {
    std::vector<Real> x, w;
    explicit GaussLegendre(int n) {
        const Real pi = boost::math::constants::pi<Real>();
        for (int i = 0; i < n; ++i) {
            Real z = cos(pi * (i + Real(0.75)) / (n + Real(0.5)));
            Real dp = 0;
            for (int it = 0; it < 100; ++it) {
                Real p0 = 1, p1 = z;
                for (int k = 2; k <= n; ++k) {
                    Real p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n * (z * p1 - p0) / (z * z - 1);
                Real dz = p1 / dp;
                z -= dz;
                if (abs(dz) < Real(1e-55)) break;
            }
            x.push_back(z);
            w.push_back(2 / ((1 - z * z) * dp * dp));
        }
    }
    template <typename F>
    Real integrate(F&& f, const Real& a, const Real& b) const {
        Real mid = (a + b) / 2, half = (b - a) / 2, s = 0;
        for (size_t i = 0; i < x.size(); ++i) s += w[i] * f(mid + half * x[i]);
        return s * half;
    }
};

inline const GaussLegendre& gauss20() {
    static const GaussLegendre g(20);
    return g;
}

struct RefRGBA {
    Real r = 0, g = 0, b = 0, a = 0;
};

// One linear piece: length l, extinction and colour linear from the front (f) to the back (b).
struct RefPiece {
    Real l, tau_f, tau_b;
    Real cf[3], cb[3];
};

// The colour integral of one piece, integral_0^l c(t) tau(t) exp(-T(t)) dt, by panels on
// which T rises by at most 2 (20-point Gauss-Legendre each), up to T = 120 (beyond, the rest is
// below exp(-120) of what came before).
inline void reference_piece_colour(const RefPiece& p, Real out[3]) {
    out[0] = out[1] = out[2] = 0;
    const Real D = p.l * (p.tau_f + p.tau_b) / 2;
    if (D == 0) return;
    const Real slope = (p.tau_b - p.tau_f) / p.l; // dtau/dt
    auto t_at = [&](const Real& level) -> Real {  // T(t) = level
        if (level == 0) return Real(0);
        if (level >= D) return p.l;
        return 2 * level / (p.tau_f + sqrt(p.tau_f * p.tau_f + 2 * slope * level));
    };
    const Real top = D < 120 ? D : Real(120);
    const GaussLegendre& gl = gauss20();
    Real lo = 0;
    for (Real level = 2;; level += 2) {
        const Real hi = t_at(level < top ? level : top);
        const Real mid = (lo + hi) / 2, half = (hi - lo) / 2;
        for (size_t i = 0; i < gl.x.size(); ++i) {
            const Real t = mid + half * gl.x[i];
            const Real u = t / p.l;
            const Real weight =
                gl.w[i] * half * (p.tau_f + slope * t) * exp(-(p.tau_f * t + slope * t * t / 2));
            for (int c = 0; c < 3; ++c) out[c] += weight * (p.cf[c] + (p.cb[c] - p.cf[c]) * u);
        }
        lo = hi;
        if (level >= top) break;
    }
}

// The linear function of the transfer function on the interval holding `mid` (found from the
// points directly), evaluated at s.
inline void reference_tf_eval(const TransferFunction& tf, const Real& mid, const Real& s, Real& tau,
                              Real c[3]) {
    const auto& pts = tf.points();
    size_t hi = 0;
    while (hi < pts.size() && Real(pts[hi].s) <= mid) ++hi; // first point above mid
    auto set = [&](const ControlPoint& p) {
        tau = p.tau;
        c[0] = p.r, c[1] = p.g, c[2] = p.b;
    };
    if (hi == 0) return set(pts.front());
    if (hi == pts.size()) return set(pts.back());
    const ControlPoint &a = pts[hi - 1], &b = pts[hi];
    const Real w = (s - Real(a.s)) / (Real(b.s) - Real(a.s));
    tau = Real(a.tau) + (Real(b.tau) - Real(a.tau)) * w;
    c[0] = Real(a.r) + (Real(b.r) - Real(a.r)) * w;
    c[1] = Real(a.g) + (Real(b.g) - Real(a.g)) * w;
    c[2] = Real(a.b) + (Real(b.b) - Real(a.b)) * w;
}

inline std::vector<RefPiece> reference_pieces(const TransferFunction& tf, double s0, double s1,
                                              double length) {
    std::vector<Real> cuts{Real(s0)};
    for (const ControlPoint& p : tf.points()) {
        if (p.s > std::min(s0, s1) && p.s < std::max(s0, s1)) cuts.push_back(Real(p.s));
    }
    cuts.push_back(Real(s1));
    if (s0 < s1)
        std::sort(cuts.begin(), cuts.end());
    else
        std::sort(cuts.begin(), cuts.end(), [](const Real& a, const Real& b) { return a > b; });
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    std::vector<RefPiece> pieces;
    if (s0 == s1) { // right-continuous value
        RefPiece p;
        p.l = length;
        reference_tf_eval(tf, Real(s0) + abs(Real(s0)) * Real(1e-40) + Real(1e-300), Real(s0),
                          p.tau_f, p.cf);
        p.tau_b = p.tau_f;
        for (int c = 0; c < 3; ++c) p.cb[c] = p.cf[c];
        return {p};
    }
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
        RefPiece p;
        p.l = Real(length) * (cuts[i + 1] - cuts[i]) / (Real(s1) - Real(s0));
        const Real mid = (cuts[i] + cuts[i + 1]) / 2;
        reference_tf_eval(tf, mid, cuts[i], p.tau_f, p.cf);
        reference_tf_eval(tf, mid, cuts[i + 1], p.tau_b, p.cb);
        pieces.push_back(p);
    }
    return pieces;
}

// The segment integral of SPEC §4, pieces composited front to back in 50 digits.
inline RefRGBA reference_segment(const TransferFunction& tf, double s0, double s1, double length) {
    RefRGBA out;
    if (length == 0) return out;
    Real depth = 0;
    for (const RefPiece& p : reference_pieces(tf, s0, s1, length)) {
        Real col[3];
        reference_piece_colour(p, col);
        const Real att = exp(-depth);
        out.r += att * col[0];
        out.g += att * col[1];
        out.b += att * col[2];
        depth += p.l * (p.tau_f + p.tau_b) / 2;
    }
    out.a = -boost::math::expm1(-depth);
    return out;
}

// front and back emission weights of a unit piece with depths A, B at its ends.
inline void reference_weights(double A, double B, Real& front, Real& back, Real& opacity) {
    RefPiece p;
    p.l = 1;
    p.tau_f = A;
    p.tau_b = B;
    p.cf[0] = 1, p.cf[1] = 0, p.cf[2] = 0;
    p.cb[0] = 0, p.cb[1] = 1, p.cb[2] = 0;
    Real col[3];
    reference_piece_colour(p, col);
    front = col[0];
    back = col[1];
    opacity = -boost::math::expm1(-(Real(A) + Real(B)) / 2);
}

// Asymptotic series sum_n (+-1)^n (2n-1)!! / (2x^2)^n, stopped at its smallest term (for
// x >= 10 the error is below exp(-100)).
inline Real reference_asymptotic(const Real& x, bool alternating) {
    const Real v = 1 / (2 * x * x);
    Real sum = 1, mag = 1;
    for (int n = 1; n < 100000; ++n) {
        const Real next = mag * (2 * n - 1) * v;
        if (next >= mag) break;
        mag = next;
        sum += (alternating && n % 2 == 1) ? -mag : mag;
        if (mag < Real(1e-60)) break;
    }
    return sum;
}

inline Real reference_erfcx(double xd) {
    const Real x = xd;
    if (xd < 10) return exp(x * x) * boost::math::erfc(x);
    return reference_asymptotic(x, true) / (x * sqrt(boost::math::constants::pi<Real>()));
}

// Dawson: exp(-x^2) sum_n x^(2n+1) / (n! (2n+1)) (positive terms) below 10, asymptotic above.
inline Real reference_dawson(double xd) {
    const Real x = xd;
    if (xd >= 10) return reference_asymptotic(x, false) / (2 * x);
    const Real x2 = x * x;
    Real pw = x, sum = 0; // pw = x^(2n+1) / n!
    for (int n = 0; n < 2000; ++n) {
        const Real term = pw / (2 * n + 1);
        sum += term;
        if (term < sum * Real(1e-52)) break;
        pw *= x2 / (n + 1);
    }
    return exp(-x2) * sum;
}

inline double to_double(const Real& v) {
    return static_cast<double>(v);
}

// |got - want| / max(|want|, tiny), in double.
inline double rel_error(double got, const Real& want, double tiny = 1e-300) {
    const Real scale = std::max(abs(want), Real(tiny));
    return to_double(abs(Real(got) - want) / scale);
}

} // namespace vo::ref
