#pragma once
// LSD radix sort of indices by float keys (Phase II: b exterior faces by centroid depth in
// O(b) rather than O(b log b)). Approximate keys are fine: the order only speeds insertion.
#include <cstdint>
#include <cstring>
#include <vector>

namespace vo {

// Indices 0..keys.size()-1 ordered by increasing key (stable; NaN keys sort last).
inline std::vector<int32_t> radix_order(const std::vector<float>& keys) {
    const std::size_t n = keys.size();
    std::vector<uint32_t> k(n), k2(n);
    std::vector<int32_t> idx(n), idx2(n);
    for (std::size_t i = 0; i < n; ++i) {
        uint32_t u;
        std::memcpy(&u, &keys[i], sizeof u);
        k[i] = (u & 0x80000000u) ? ~u : (u | 0x80000000u); // order-preserving map to unsigned
        idx[i] = static_cast<int32_t>(i);
    }
    for (int shift = 0; shift < 32; shift += 11) {
        std::size_t count[2049] = {};
        for (std::size_t i = 0; i < n; ++i) ++count[((k[i] >> shift) & 2047u) + 1];
        for (std::size_t d = 0; d < 2048; ++d) count[d + 1] += count[d];
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t dst = count[(k[i] >> shift) & 2047u]++;
            k2[dst] = k[i], idx2[dst] = idx[i];
        }
        k.swap(k2), idx.swap(idx2);
    }
    return idx;
}

} // namespace vo
