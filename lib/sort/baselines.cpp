// Shared pieces of the baseline sorters: vertex centroids and the decreasing-key radix order.
#include "sort/baselines.h"

#include "core/check.h"
#include "core/parallel.h"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace vo {

std::vector<Vec3> cell_centroids(const Mesh& mesh, unsigned threads) {
    std::vector<Vec3> out(mesh.num_cells());
    parallel_for(out.size(), threads, [&](std::size_t b, std::size_t e, unsigned) {
        for (std::size_t c = b; c < e; ++c) {
            Vec3 s;
            auto ids = mesh.cell(c);
            for (int32_t v : ids) s += mesh.points[static_cast<std::size_t>(v)];
            out[c] = s / static_cast<double>(ids.size());
        }
    });
    return out;
}

namespace {

constexpr int kDigitBits = 11;
constexpr int kPasses = 6; // 66 bits >= 64
constexpr std::size_t kBuckets = std::size_t(1) << kDigitBits;

// The key's image in an unsigned order that sorts decreasing keys first: the order-preserving
// map of IEEE doubles (flip all bits of negatives, the sign bit of the others), complemented.
uint64_t descending_code(double d) {
    if (std::isnan(d)) return std::numeric_limits<uint64_t>::max();
    if (d == 0) d = 0.0; // -0 and +0 are equal keys
    uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    const uint64_t sign = uint64_t(1) << 63;
    uint64_t ascending = (u & sign) ? ~u : (u | sign);
    return ~ascending;
}

std::size_t digit(uint64_t code, int pass) {
    return static_cast<std::size_t>((code >> (pass * kDigitBits)) & (kBuckets - 1));
}

} // namespace

std::vector<int32_t> order_by_decreasing(const std::vector<double>& keys,
                                         std::size_t* scratch_bytes) {
    const std::size_t n = keys.size();
    VO_CHECK(n <= static_cast<std::size_t>(std::numeric_limits<int32_t>::max()));
    std::vector<uint64_t> code(n), code2(n);
    std::vector<int32_t> idx(n), idx2(n);
    std::vector<std::array<uint32_t, kBuckets>> hist(kPasses);
    for (auto& h : hist) h.fill(0);
    for (std::size_t i = 0; i < n; ++i) {
        code[i] = descending_code(keys[i]);
        idx[i] = static_cast<int32_t>(i);
        for (int p = 0; p < kPasses; ++p) ++hist[static_cast<std::size_t>(p)][digit(code[i], p)];
    }
    // Stable LSD passes: equal codes keep increasing index order.
    for (int p = 0; p < kPasses && n > 1; ++p) {
        auto& h = hist[static_cast<std::size_t>(p)];
        if (h[digit(code[0], p)] == n) continue; // every key has this digit: nothing moves
        uint32_t start = 0;
        for (uint32_t& count : h) {
            uint32_t c = count;
            count = start, start += c;
        }
        for (std::size_t i = 0; i < n; ++i) {
            uint32_t dst = h[digit(code[i], p)]++;
            code2[dst] = code[i], idx2[dst] = idx[i];
        }
        code.swap(code2), idx.swap(idx2);
    }
    if (scratch_bytes)
        *scratch_bytes =
            2 * n * sizeof(uint64_t) + n * sizeof(int32_t) + sizeof(uint32_t) * kPasses * kBuckets;
    return idx;
}

} // namespace vo
