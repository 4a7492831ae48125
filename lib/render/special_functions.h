#pragma once
// Scaled complementary error function and Dawson's integral for x >= 0, in double, for the
// exact segment integrator (render/integrator.h). Both are approximate: relative error below
// 1.2e-15 on [0, inf) (measured against 50-digit values by gen_integrator_tables.py and by
// tests/render/special_functions_test.cpp), no overflow, no NaN for x in [0, inf].
//
//   erfcx(x)  = exp(x^2) erfc(x)                       (1 at 0, ~ 1 / (x sqrt(pi)) at infinity)
//   dawson(x) = exp(-x^2) integral_0^x exp(t^2) dt     (~ x at 0, ~ 1 / (2x) at infinity)
//
// Method: on [0, 252) a piecewise polynomial in y = 4 / (4 + x), 63 intervals of width 1/64
// (coefficient tables in integrator_tables.cpp, one layout for both); dawson is tabulated as
// dawson(x) / x so that it keeps full relative accuracy near 0. On [252, inf] the asymptotic series
// in v = 1 / (2 x^2) <= 7.9e-6, truncated after the v^3 term (the next term is below 4e-19).
#include "render/integrator_tables.h"

namespace vo {
namespace detail {
inline constexpr double kSpecialAsymptoticX = 252.0;
inline constexpr double kInvSqrtPi = 0.56418958354775628694807945156;

// The table polynomial of x in [0, 252): y = 4 / (4 + x), row i - 1 for y in [i/64, (i+1)/64],
// t = 2 (64 y - i) - 1 in [-1, 1], Horner in t.
inline double special_table_eval(const double (*table)[10], double x) {
    const double y = 4.0 / (4.0 + x);
    const double s = y * 64.0;
    int i = static_cast<int>(s);
    if (i > 63) i = 63; // x == 0
    const double t = (s - i) * 2.0 - 1.0;
    const double* c = table[i - 1];
    double p = c[9];
    for (int k = 8; k >= 0; --k) p = p * t + c[k];
    return p;
}

// Asymptotic series on [252, inf]: erfcx = (1/sqrt(pi)) r (1 - v + 3v^2 - 15v^3), dawson =
// (1/2) r (1 + v + 3v^2 + 15v^3), r = 1/x, v = r^2 / 2 (x^2 itself could overflow).
inline double special_asymptotic(bool dawson, double x) {
    const double r = 1.0 / x;
    const double v = 0.5 * r * r;
    const double sg = dawson ? 1.0 : -1.0;
    return (dawson ? 0.5 : kInvSqrtPi) * r *
           (1.0 + sg * v * (1.0 + sg * v * (3.0 + sg * v * 15.0)));
}
} // namespace detail

// dawson ? dawson(x) : erfcx(x), for x >= 0, without a branch between the two on the common
// path (the integrator picks one per piece by the sign of the extinction slope).
inline double erfcx_or_dawson(bool dawson, double x) {
    if (x >= detail::kSpecialAsymptoticX) return detail::special_asymptotic(dawson, x);
    const double p = detail::special_table_eval(detail::kErfcxDawsonTable[dawson], x);
    // x for dawson, 1 for erfcx, as arithmetic (exact: products with 0 and 1, a sum with 0) so
    // that the compiler emits no branch.
    const double d = static_cast<double>(dawson);
    return p * (d * x + (1.0 - d));
}

// exp(x^2) erfc(x) for x >= 0 (approximate, relative error < 1.2e-15).
inline double erfcx_nonneg(double x) {
    return erfcx_or_dawson(false, x);
}

// Dawson's integral for x >= 0 (approximate, relative error < 1.2e-15).
inline double dawson_nonneg(double x) {
    return erfcx_or_dawson(true, x);
}

} // namespace vo
