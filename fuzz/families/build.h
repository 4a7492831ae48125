#pragma once
// Helpers shared by the family generators: size checks against Limits before allocating,
// appending cells to a Mesh's flat arrays without per-cell allocation, and the Kuhn
// (Freudenthal) split of a structured hexahedron into six tetrahedra.
#include "core/limits.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <string>

namespace vo::families {

// Throws ResourceError when a mesh of this size would exceed `limits` (points, cells, bytes) or
// the 32-bit point ids of Mesh::connectivity.
void check_mesh_size(const std::string& family, uint64_t points, uint64_t cells,
                     uint64_t connectivity, const Limits& limits);

// Reserves the flat arrays for the given totals.
void reserve_mesh(Mesh& m, uint64_t points, uint64_t cells, uint64_t connectivity);

// Appends a cell of n vertices (no checks: generators call finish_mesh(), which validates).
inline void push_cell(Mesh& m, CellType t, const int32_t* ids, int n) {
    m.cell_types.push_back(t);
    m.connectivity.insert(m.connectivity.end(), ids, ids + n);
    m.offsets.push_back(static_cast<int64_t>(m.connectivity.size()));
}
inline void push_tet(Mesh& m, int32_t a, int32_t b, int32_t c, int32_t d) {
    const int32_t ids[4] = {a, b, c, d};
    push_cell(m, CellType::tetra, ids, 4);
}

// Appends the six tetrahedra of the Kuhn subdivision of a hexahedron whose corners are given by
// bit index (bit 0: +a, bit 1: +b, bit 2: +c for a right-handed frame (a, b, c)). Every tet
// contains the diagonal corner[0]-corner[7] and each quad face is split by the diagonal through
// its corners of smallest and largest index, so neighbouring hexes of a structured grid agree.
// Each tet is positively oriented (VTK order) when the hex is a right-handed parallelepiped.
void append_kuhn_tets(Mesh& m, const int32_t corner[8]);

// Sets the bookkeeping of a generated mesh (file cell count, scalar name and note, source
// "gen FAMILY --seed N") and checks Mesh::validate().
void finish_mesh(Mesh& m, const std::string& family, uint64_t seed, const std::string& note);

// The name of the point scalar of every family.
inline constexpr const char* kScalarName = "scalar";

} // namespace vo::families
