#pragma once
// The three-valued sign every geometric predicate returns.
#include <cstdint>

namespace vo {

enum class Sign : int8_t { negative = -1, zero = 0, positive = 1 };

constexpr Sign operator-(Sign s) {
    return static_cast<Sign>(-static_cast<int8_t>(s));
}
constexpr Sign operator*(Sign a, Sign b) {
    return static_cast<Sign>(static_cast<int8_t>(a) * static_cast<int8_t>(b));
}
constexpr int to_int(Sign s) {
    return static_cast<int>(s);
}
template <typename T>
constexpr Sign sign_of(T v) {
    return v > T(0) ? Sign::positive : (v < T(0) ? Sign::negative : Sign::zero);
}
constexpr const char* to_string(Sign s) {
    return s == Sign::positive ? "+" : (s == Sign::negative ? "-" : "0");
}

} // namespace vo
