#include "stability/naive_integrator.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace vo::stability {

namespace {

// erfi(x) = 2 / sqrt(pi) sum_n x^(2n+1) / (n! (2n+1)), summed until the terms stop mattering.
double erfi_series(double x) {
    double term = x, sum = 0; // term = x^(2n+1) / n!
    for (int n = 0; n < 4000; ++n) {
        double add = term / (2 * n + 1);
        sum += add;
        if (!(std::fabs(add) > 1e-17 * std::fabs(sum))) break;
        term *= x * x / (n + 1);
    }
    return 2 / std::sqrt(std::numbers::pi) * sum;
}

// integral_0^1 exp(-(A u + k u^2 / 2)) du by completing the square.
double exp_quadratic_integral(double A, double k) {
    const double pi = std::numbers::pi;
    if (k > 0) {
        const double r = std::sqrt(2 * k);
        return std::sqrt(pi / (2 * k)) * std::exp(A * A / (2 * k)) *
               (std::erf((A + k) / r) - std::erf(A / r));
    }
    const double m = -k, r = std::sqrt(2 * m);
    return std::exp(-A * A / (2 * m)) * std::sqrt(2 / m) * (std::sqrt(pi) / 2) *
           (erfi_series((m - A) / r) + erfi_series(A / r));
}

} // namespace

EmissionWeights naive_weights(double A, double B) {
    EmissionWeights w;
    const double D = (A + B) / 2;
    w.opacity = 1 - std::exp(-D);
    if (A == B) {
        w.back = (1 - std::exp(-A)) / A - std::exp(-A);
    } else {
        // back = integral u tau exp(-T) = -exp(-D) + integral exp(-T) (by parts).
        w.back = exp_quadratic_integral(A, B - A) - std::exp(-D);
    }
    w.front = w.opacity - w.back;
    return w;
}

SegmentRGBA naive_segment(const TransferFunction& tf, double s0, double s1, double length) {
    std::vector<double> cuts{s0};
    for (double s : tf.breakpoints_between(s0, s1)) cuts.push_back(s);
    cuts.push_back(s1);
    const bool up = s1 >= s0;
    SegmentRGBA acc;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double sa = cuts[i], sb = cuts[i + 1];
        const double l = s0 == s1 ? length : length * (sb - sa) / (s1 - s0);
        const int p = tf.interval_toward(sa, up);
        const TfSample f = tf.sample_in(p, sa), b = tf.sample_in(p, sb);
        const EmissionWeights w = naive_weights(l * f.tau, l * b.tau);
        SegmentRGBA piece{w.front * f.c.r + w.back * b.c.r, w.front * f.c.g + w.back * b.c.g,
                          w.front * f.c.b + w.back * b.c.b, w.opacity};
        acc = over(acc, piece);
    }
    return acc;
}

} // namespace vo::stability
