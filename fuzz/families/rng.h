#pragma once
// A small seeded random number generator whose streams are the same on every platform: the
// generators of <random> are portable, but the std::uniform_*_distribution adaptors are
// implementation-defined, so families draw everything from here instead.
//
// SplitMix64 (Steele, Lea, Flood 2014) expands a seed into the 256-bit state of xoshiro256**
// (Blackman, Vigna 2018). Uniform doubles are built from the top 53 bits of one output, integers
// in a range by rejection, so every value depends only on the seed and the order of the calls.
#include "core/check.h"

#include <cstdint>

namespace vo::families {

// One SplitMix64 step: advances `state` and returns the next output.
inline uint64_t splitmix64(uint64_t& state) {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

class Rng {
  public:
    // `stream` selects an independent sequence for the same seed (one per purpose, so that
    // adding draws for one purpose does not shift another).
    explicit Rng(uint64_t seed, uint64_t stream = 0) {
        uint64_t sm = seed ^ (stream * 0xd1b54a32d192ed03ull);
        for (uint64_t& w : s_) w = splitmix64(sm);
    }

    // The next 64 raw bits (xoshiro256**).
    uint64_t next() {
        uint64_t result = rotl(s_[1] * 5, 7) * 9;
        uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0], s_[3] ^= s_[1], s_[1] ^= s_[2], s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    // Uniform in [0, 1): the top 53 bits times 2^-53 (exact, no rounding).
    double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    // Uniform in [lo, hi) up to one rounding of the affine map (same on every IEEE platform).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

    // Uniform integer in [0, n), n > 0, unbiased (rejection of the short last block).
    uint64_t below(uint64_t n) {
        VO_CHECK(n > 0);
        uint64_t threshold = (0 - n) % n; // 2^64 mod n
        for (;;) {
            uint64_t r = next();
            if (r >= threshold) return r % n;
        }
    }
    // Uniform integer in [lo, hi], lo <= hi.
    int64_t range(int64_t lo, int64_t hi) {
        VO_CHECK(lo <= hi);
        uint64_t span = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo);
        uint64_t r = span == ~0ull ? next() : below(span + 1);
        return static_cast<int64_t>(static_cast<uint64_t>(lo) + r);
    }
    bool coin(double p) { return uniform01() < p; }

  private:
    static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    uint64_t s_[4];
};

} // namespace vo::families
