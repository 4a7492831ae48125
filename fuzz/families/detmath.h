#pragma once
// Sine and cosine from IEEE +, -, * only, so that generated coordinates are bit-identical on
// every platform (libm's sin/cos may differ in the last bit between C libraries). Approximate:
// a few ulps for |x| < 2^20, which is all the families use; std::sqrt is correctly rounded by
// IEEE 754 and may be used freely. Requires -ffp-contract=off (the project default).
#include "core/check.h"

#include <cmath>

namespace vo::families {

inline constexpr double kPi = 3.14159265358979323846;

namespace detail {
// 1/n! for the Taylor series, evaluated at compile time (correctly rounded divisions).
constexpr double inv_factorial(int n) {
    double f = 1;
    for (int i = 2; i <= n; ++i) f /= i;
    return f;
}
// Taylor coefficients (-1)^m / n! for sin (n = 3, 5, ..., 17) and cos (n = 2, 4, ..., 18).
struct TaylorTables {
    double sin_c[8], cos_c[9];
    constexpr TaylorTables() : sin_c{}, cos_c{} {
        for (int m = 0; m < 8; ++m) sin_c[m] = (m % 2 ? 1.0 : -1.0) * inv_factorial(2 * m + 3);
        for (int m = 0; m < 9; ++m) cos_c[m] = (m % 2 ? 1.0 : -1.0) * inv_factorial(2 * m + 2);
    }
};
inline constexpr TaylorTables kTaylor{};
// sin and cos on |r| <= pi/4 (truncation below 1e-17), Horner in r^2.
inline double sin_kernel(double r) {
    double r2 = r * r, p = kTaylor.sin_c[7];
    for (int m = 6; m >= 0; --m) p = p * r2 + kTaylor.sin_c[m];
    return r + r * r2 * p;
}
inline double cos_kernel(double r) {
    double r2 = r * r, p = kTaylor.cos_c[8];
    for (int m = 7; m >= 0; --m) p = p * r2 + kTaylor.cos_c[m];
    return 1.0 + r2 * p;
}
} // namespace detail

// Approximate (a few ulps), deterministic: s = sin(x), c = cos(x) for |x| < 2^20.
inline void det_sincos(double x, double& s, double& c) {
    VO_CHECK(std::fabs(x) < 0x1.0p20);
    // Cody-Waite reduction by pi/2 with a 33-bit leading part (k * pio2_1 is exact).
    constexpr double two_over_pi = 6.36619772367581382433e-01;
    constexpr double pio2_1 = 1.57079632673412561417e+00;
    constexpr double pio2_1t = 6.07710050650619224932e-11;
    double k = std::nearbyint(x * two_over_pi);
    double r = (x - k * pio2_1) - k * pio2_1t;
    double sr = detail::sin_kernel(r), cr = detail::cos_kernel(r);
    int q = static_cast<int>(static_cast<long long>(k) & 3);
    switch (q) {
    case 0:
        s = sr, c = cr;
        break;
    case 1:
        s = cr, c = -sr;
        break;
    case 2:
        s = -sr, c = -cr;
        break;
    default:
        s = -cr, c = sr;
        break;
    }
}
inline double det_sin(double x) {
    double s, c;
    det_sincos(x, s, c);
    return s;
}
inline double det_cos(double x) {
    double s, c;
    det_sincos(x, s, c);
    return c;
}

} // namespace vo::families
