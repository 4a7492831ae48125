#pragma once
// The exact test for overlapping cells over a whole mesh (issue 11: a mesh whose cells overlap is
// not a partition; no order is right for it).
//
// Why exterior triangles suffice. After Topology every cell is positively oriented and every
// interior triangle has its two cells on opposite sides, so the number of cells containing a
// point is locally constant away from the exterior triangles and changes only across them. If
// some region is covered twice, take a region R of maximal coverage k >= 2 and a generic point x
// of its boundary where the coverage drops: some exterior triangle T through x has its cell on
// R's side, so just inside T's cell near x lie k >= 2 cells. Conversely, a point just inside an
// exterior triangle's cell that lies in another cell is an overlap. Near a generic point x of T,
// another cell C covers T's cell side exactly when x lies in C's interior, or x lies on a face
// triangle F of C coplanar with T with the same orientation (C on the same side). Hence:
//
//   the cells overlap  <=>  some exterior triangle T of a cell a and some cell b != a have
//   (crossing)   T meets the interior of b, or
//   (coincident) a face triangle of b is coplanar with T, oriented alike, and their relative
//                interiors intersect.
//
// Both are decided exactly: a separating-axis test of the closed triangle against the convex
// cell (face planes of b, T's plane, and the planes spanned by an edge of each; weak separation
// = disjoint from b's interior), and for cells that are not convex, the same on the tetrahedra
// of the cell's star from its vertex average when the cell is star-shaped from it (checked
// exactly; the star's internal faces coplanar with T are tested too); cells that are not are
// counted as unchecked. Candidates come from a uniform grid of cell boxes; exact boxes discard
// the rest.
#include "mesh/topology.h"
#include "predicates/predicates.h"

#include <array>
#include <cstdint>
#include <vector>

namespace vo {

struct OverlapPair {
    enum class Kind : uint8_t { crossing, coincident };
    static const char* kind_name(Kind k) {
        return k == Kind::coincident ? "coincident" : "crossing";
    }
    int32_t a = -1, b = -1;       // cells (mesh indices): a's exterior triangle, b's interior
    std::array<int32_t, 3> tri{}; // the exterior triangle of a (point ids)
    Kind kind = Kind::crossing;
};

struct OverlapReport {
    int64_t exterior_tris = 0;      // exterior triangles tested
    int64_t candidates = 0;         // (triangle, cell) pairs whose exact boxes meet
    int64_t pairs = 0;              // distinct overlapping cell pairs (unordered)
    bool pairs_truncated = false;   // so many that only the first 4M per thread were recorded
    int64_t unchecked_cells = 0;    // non-convex cells not star-shaped from their vertex average
    std::vector<OverlapPair> first; // the first few, by triangle
    ExactStats exact;
    double seconds = 0;
    bool ok() const { return pairs == 0; }
};

// Exact (see above). Parallel over exterior triangles with `threads` workers; the result does
// not depend on the thread count. Memory: one box per cell, the grid (about 8 ints per cell) and
// a stamp per cell and thread.
OverlapReport check_overlaps(const Topology& topo, unsigned threads = 1,
                             std::size_t max_examples = 10);

} // namespace vo
