#pragma once
// Size limits that turn would-be out-of-memory conditions into clear errors (exit 3 for a file
// that declares more than a limit allows, exit 4 for a computation that would exceed one).
#include <cstddef>
#include <cstdint>

namespace vo {

struct Limits {
    std::uint64_t max_points = 1ull << 28; // 268M points
    std::uint64_t max_cells = 1ull << 28;  // 268M cells
    std::uint64_t max_bytes = 16ull << 30; // memory one reader or stage may allocate
    std::uint64_t max_pixels = 1ull << 26; // 8192 x 8192
    std::uint64_t max_image_side = 16384;
};

// The limits used where a caller passes none.
inline const Limits& default_limits() {
    static const Limits limits{};
    return limits;
}

} // namespace vo
