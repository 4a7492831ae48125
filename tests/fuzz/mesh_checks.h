#pragma once
// Exact checks of generated meshes that need no Topology: cell orientation by closed_volume,
// faces matched by sorted vertex ids, boundary closure by directed edges, components, and a
// sampled overlap test. Used by the family tests.
#include "mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace vo::test {

struct OrientationCounts {
    int64_t positive = 0, negative = 0, zero = 0;
};
// Exact: the sign of each cell's closed volume over its faces (quads split by split_quad).
OrientationCounts count_orientations(const Mesh& m, std::vector<int8_t>* signs = nullptr);

struct FaceReport {
    int64_t faces = 0;            // distinct polygon faces
    int64_t exterior_faces = 0;   // faces of one cell
    int64_t exterior_tris = 0;    // their triangles (quads count 2)
    int64_t interior_faces = 0;   // faces of two cells
    int64_t overshared_faces = 0; // faces of more than two cells
    int64_t same_side_faces = 0;  // shared faces both cells orient the same way (after signs)
    int64_t open_edges = 0;       // exterior directed edges without their reverse
    int64_t components = 0;       // of cells connected through shared faces
};
// Faces by sorted vertex ids. `signs` (from count_orientations, +1/-1) orients each cell's faces
// outward; pass nullptr to take every cell as positive.
FaceReport analyse_faces(const Mesh& m, const std::vector<int8_t>* signs = nullptr);

// Exact: whether point q lies strictly inside convex cell c with planar faces, given its sign.
bool strictly_inside(const Mesh& m, std::size_t c, const Vec3& q, int sign = 1);

// For every cell whose vertex average lies strictly inside it, the number of other cells that
// also contain that point strictly (0 for a mesh without overlaps). Brute force with boxes:
// small meshes only.
int64_t centroid_overlaps(const Mesh& m);

// Exact separating-plane test of two convex cells (face planes and edge-edge planes): true when
// some plane has every vertex of a on one side (or on it) and every vertex of b strictly on the
// other.
bool strictly_separated(const Mesh& m, std::size_t a, std::size_t b);

} // namespace vo::test
