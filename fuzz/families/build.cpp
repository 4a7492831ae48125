#include "families/build.h"

#include "core/error.h"

#include <limits>

namespace vo::families {

void check_mesh_size(const std::string& family, uint64_t points, uint64_t cells,
                     uint64_t connectivity, const Limits& limits) {
    uint64_t id_limit = static_cast<uint64_t>(std::numeric_limits<int32_t>::max());
    uint64_t bytes = points * (sizeof(Vec3) + sizeof(double)) +
                     cells * (sizeof(int64_t) + sizeof(CellType)) + connectivity * sizeof(int32_t);
    std::string what;
    if (points > limits.max_points || points > id_limit)
        what = std::to_string(points) + " points, more than the limit " +
               std::to_string(std::min(limits.max_points, id_limit));
    else if (cells > limits.max_cells)
        what = std::to_string(cells) + " cells, more than the limit " +
               std::to_string(limits.max_cells);
    else if (bytes > limits.max_bytes)
        what = std::to_string(bytes) + " bytes, more than the limit " +
               std::to_string(limits.max_bytes);
    if (!what.empty()) throw ResourceError("gen " + family + ": the mesh would have " + what);
}

void reserve_mesh(Mesh& m, uint64_t points, uint64_t cells, uint64_t connectivity) {
    m.points.reserve(points);
    m.point_scalars.reserve(points);
    m.cell_types.reserve(cells);
    m.offsets.reserve(cells + 1);
    m.connectivity.reserve(connectivity);
}

void append_kuhn_tets(Mesh& m, const int32_t corner[8]) {
    // The six monotone paths 0 -> 7 through the cube's vertices: axis bits in each order. The
    // tet (0, e_a, e_a + e_b, 7) has orientation sign(det(e_a, e_b, e_c)), the permutation's
    // parity; odd ones swap their middle vertices.
    static constexpr int kPaths[6][3] = {{1, 2, 4}, {2, 4, 1}, {4, 1, 2},
                                         {1, 4, 2}, {2, 1, 4}, {4, 2, 1}};
    for (int p = 0; p < 6; ++p) {
        int a = kPaths[p][0], ab = kPaths[p][0] | kPaths[p][1];
        if (p < 3)
            push_tet(m, corner[0], corner[a], corner[ab], corner[7]);
        else
            push_tet(m, corner[0], corner[ab], corner[a], corner[7]);
    }
}

void finish_mesh(Mesh& m, const std::string& family, uint64_t seed, const std::string& note) {
    m.file_cell_ids.clear();
    m.file_cell_count = static_cast<int64_t>(m.num_cells());
    m.scalar_name = kScalarName;
    m.scalar_note = note;
    m.source = "gen " + family + " --seed " + std::to_string(seed);
    m.validate();
}

} // namespace vo::families
