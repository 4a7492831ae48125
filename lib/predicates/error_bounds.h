#pragma once
// Named, derived error bounds for the float filters of predicates.h and raster/.
//
// Model: IEEE-754 binary64, round to nearest, no contraction (-ffp-contract=off), unit roundoff
// u = 2^-53: fl(x op y) = (x op y)(1 + d), |d| <= u, barring underflow and overflow.
//
// A polynomial evaluated as a sum of monomials m_i, where the path of each monomial through the
// evaluation has at most k roundings, is computed as S~ = sum m_i (1 + t_i), |t_i| <= gamma_k =
// k u / (1 - k u) (Higham, Accuracy and Stability of Numerical Algorithms, Lemma 3.1). Hence
// |S~ - S| <= gamma_k M with M = sum |m_i|. The magnitude M~ we compute in floats from the same
// rounded factors satisfies M~ >= M (1 - gamma_k), and the product coeff * M~ is rounded once
// more, so the filter test |S~| > fl(filter_coeff(k) * M~) + slack is sound when
//     filter_coeff(k) >= gamma_k / ((1 - u)^2 (1 - gamma_k)),
// which k u (1 + (2k + 8) u) satisfies with margin for its own rounding.
//
// Underflow: every filter first checks that the largest factor magnitude F lies in
// [kMinFactor, kMaxFactor] = [2^-200, 2^200]; otherwise it does not decide and the exact path
// runs. Within that range no product overflows, and an underflowed product (absolute error
// <= 2^-1075) multiplied by at most (degree - 1) further factors of magnitude <= 2^200 errs by
// at most 2^-1075 * 2^(200 (degree - 1)) per monomial. underflow_slack(degree) bounds the sum of
// those errors over at most 64 monomials and is added to every bound.
namespace vo::bounds {

inline constexpr double kUnitRoundoff = 0x1p-53;
inline constexpr double kMinFactor = 0x1p-200;
inline constexpr double kMaxFactor = 0x1p+200;

// Coefficient c with c * M >= the worst-case error of a k-rounding polynomial evaluation.
constexpr double filter_coeff(int k) {
    return k * kUnitRoundoff * (1.0 + (2.0 * k + 8.0) * kUnitRoundoff);
}

// gamma_k = k u / (1 - k u), rounded up by a relative 4u margin.
constexpr double gamma(int k) {
    return k * kUnitRoundoff / (1.0 - k * kUnitRoundoff) * (1.0 + 4.0 * kUnitRoundoff);
}

// Absolute slack covering underflow in a polynomial of the given degree (see above):
// 64 * 2^-1075 * 2^(200 (degree - 1)) <= 2^(200 degree - 1269).
constexpr double underflow_slack(int degree) {
    double s = 0x1p-1069; // 64 * 2^-1075
    for (int i = 1; i < degree; ++i) s *= kMaxFactor;
    return s;
}

// True when the largest factor magnitude f keeps the filter's error model valid.
constexpr bool factor_in_range(double f) {
    return f >= kMinFactor && f <= kMaxFactor;
}

} // namespace vo::bounds
