#pragma once
// Exactness checks for constructions: whether a sum of doubles is exactly representable (an
// error-free transformation, Knuth's TwoSum), and power-of-two rounding so that scaling is exact.
// Generators use them to build coordinates whose arithmetic is exact, or to refuse parameters
// that would round.
#include "core/vec.h"

#include <cmath>

namespace vo::families {

// Exact: whether fl(a + b) == a + b (TwoSum's error term is zero). Finite inputs, no overflow.
inline bool sum_is_exact(double a, double b) {
    double s = a + b;
    double bb = s - a;
    double err = (a - (s - bb)) + (b - bb);
    return std::isfinite(s) && err == 0;
}
inline bool sum_is_exact(const Vec3& a, const Vec3& b) {
    return sum_is_exact(a.x, b.x) && sum_is_exact(a.y, b.y) && sum_is_exact(a.z, b.z);
}
// Exact: whether fl(a - b) == a - b.
inline bool difference_is_exact(const Vec3& a, const Vec3& b) {
    return sum_is_exact(a, -b);
}

// The power of two nearest to x > 0 (ties between 2^(k-1) and 2^k go up): 2^round(log2 x),
// computed from the binary exponent, deterministic.
inline double nearest_power_of_two(double x) {
    int e = 0;
    double m = std::frexp(x, &e); // x = m 2^e, m in [0.5, 1)
    return m >= 0.70710678118654752440 ? std::ldexp(1.0, e) : std::ldexp(1.0, e - 1);
}
inline bool is_power_of_two(double x) {
    int e = 0;
    return x > 0 && std::frexp(x, &e) == 0.5;
}

} // namespace vo::families
