// Shared pieces of the baseline sorters: vertex centroids and the decreasing-key radix order.
#include "sort/baselines.h"

#include "core/check.h"
#include "core/parallel.h"

#include <algorithm>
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
constexpr int kPasses = 3; // 33 bits >= 32
constexpr std::size_t kBuckets = std::size_t(1) << kDigitBits;

// The key's image in an unsigned order that sorts decreasing keys first: the order-preserving
// map of IEEE numbers (flip all bits of negatives, the sign bit of the others), complemented.
// NaN last; -0 equals +0.
template <typename U, typename F>
U descending_code(F d) {
    if (std::isnan(d)) return std::numeric_limits<U>::max();
    if (d == 0) d = F(0);
    U u;
    std::memcpy(&u, &d, sizeof u);
    const U sign = U(1) << (8 * sizeof(U) - 1);
    U ascending = (u & sign) ? U(~u) : U(u | sign);
    return U(~ascending);
}

std::size_t digit(uint32_t code, int pass) {
    return static_cast<std::size_t>((code >> (pass * kDigitBits)) & (kBuckets - 1));
}

// Stable LSD radix sort of (code, idx) by code, skipping digits that every code shares.
void radix_by_code(std::vector<uint32_t>& code, std::vector<int32_t>& idx) {
    const std::size_t n = code.size();
    std::vector<uint32_t> code2(n);
    std::vector<int32_t> idx2(n);
    std::vector<std::array<uint32_t, kBuckets>> hist(kPasses);
    for (auto& h : hist) h.fill(0);
    for (uint32_t c : code)
        for (int p = 0; p < kPasses; ++p) ++hist[static_cast<std::size_t>(p)][digit(c, p)];
    for (int p = 0; p < kPasses && n > 1; ++p) {
        auto& h = hist[static_cast<std::size_t>(p)];
        if (h[digit(code[0], p)] == n) continue; // nothing moves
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
}

} // namespace

// Rounding to float is monotone, so sorting by the float image first and then each run of
// equal float images by the full double (then the index) gives exactly the double order, in
// three radix passes instead of six; runs are short unless keys agree to 24 bits.
std::vector<int32_t> order_by_decreasing(const std::vector<double>& keys,
                                         std::size_t* scratch_bytes) {
    const std::size_t n = keys.size();
    VO_CHECK(n <= static_cast<std::size_t>(std::numeric_limits<int32_t>::max()));
    std::vector<uint32_t> code(n);
    std::vector<int32_t> idx(n);
    for (std::size_t i = 0; i < n; ++i) {
        code[i] = descending_code<uint32_t>(static_cast<float>(keys[i]));
        idx[i] = static_cast<int32_t>(i);
    }
    radix_by_code(code, idx);
    std::vector<std::pair<uint64_t, int32_t>> run;
    for (std::size_t b = 0, e; b < n; b = e) {
        for (e = b + 1; e < n && code[e] == code[b];) ++e;
        if (e - b == 1) continue;
        run.clear();
        for (std::size_t k = b; k < e; ++k)
            run.emplace_back(descending_code<uint64_t>(keys[static_cast<std::size_t>(idx[k])]),
                             idx[k]);
        if (std::is_sorted(run.begin(), run.end())) continue; // exact ties: already by index
        std::sort(run.begin(), run.end());
        for (std::size_t k = b; k < e; ++k) idx[k] = run[k - b].second;
    }
    if (scratch_bytes)
        *scratch_bytes =
            2 * n * sizeof(uint32_t) + n * sizeof(int32_t) + sizeof(uint32_t) * kPasses * kBuckets;
    return idx;
}

} // namespace vo
