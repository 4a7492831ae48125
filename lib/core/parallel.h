#pragma once
// A minimal fork-join helper on std::thread: parallel_for(n, threads, fn) calls fn(begin, end,
// thread_index) on `threads` contiguous chunks of [0, n). threads <= 1 runs inline.
#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace vo {

inline unsigned hardware_threads() {
    unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1u : n;
}

template <typename Fn>
void parallel_for(std::size_t n, unsigned threads, Fn&& fn) {
    threads = std::max(
        1u, std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(n, 1))));
    if (threads == 1) {
        fn(std::size_t(0), n, 0u);
        return;
    }
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    std::size_t chunk = (n + threads - 1) / threads;
    for (unsigned t = 1; t < threads; ++t) {
        std::size_t b = std::min(n, t * chunk), e = std::min(n, b + chunk);
        pool.emplace_back([&fn, b, e, t] { fn(b, e, t); });
    }
    fn(std::size_t(0), std::min(n, chunk), 0u);
    for (auto& th : pool) th.join();
}

} // namespace vo
