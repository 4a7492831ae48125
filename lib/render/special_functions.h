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
// (coefficient tables in integrator_tables.cpp); dawson is tabulated as dawson(x) / x so that
// it keeps full relative accuracy near 0. On [252, inf] the asymptotic series in
// v = 1 / (2 x^2) <= 7.9e-6, truncated after the v^3 term (the next term is below 4e-19).
#include "render/integrator_tables.h"

namespace vo {
namespace detail {
inline constexpr double kSpecialAsymptoticX = 252.0;

template <int N>
inline double special_table_eval(const double (*table)[N], double x) {
    const double y = 4.0 / (4.0 + x);
    const double s = y * 64.0;
    int i = static_cast<int>(s);
    if (i > 63) i = 63;  // x == 0
    const double t = (s - i) * 2.0 - 1.0;
    const double* c = table[i - 1];
    double p = c[N - 1];
    for (int k = N - 2; k >= 0; --k) p = p * t + c[k];
    return p;
}
}  // namespace detail

// exp(x^2) erfc(x) for x >= 0 (approximate, relative error < 1.2e-15).
inline double erfcx_nonneg(double x) {
    if (x < detail::kSpecialAsymptoticX) return detail::special_table_eval<8>(detail::kErfcxTable, x);
    const double r = 1.0 / x;  // x^2 may overflow, r * r * 0.5 only underflows
    const double v = 0.5 * r * r;
    constexpr double inv_sqrt_pi = 0.56418958354775628695;
    return inv_sqrt_pi * r * (1.0 - v * (1.0 - v * (3.0 - v * 15.0)));
}

// Dawson's integral for x >= 0 (approximate, relative error < 1.2e-15).
inline double dawson_nonneg(double x) {
    if (x < detail::kSpecialAsymptoticX) {
        return x * detail::special_table_eval<10>(detail::kDawsonOverXTable, x);
    }
    const double r = 1.0 / x;
    const double v = 0.5 * r * r;
    return 0.5 * r * (1.0 + v * (1.0 + v * (3.0 + v * 15.0)));
}

}  // namespace vo
