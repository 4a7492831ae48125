#pragma once
// From a file's cells to a Mesh's volume cells (internal to lib/mesh/io), shared by the readers:
// every file cell as a VTK type number and its point ids; volume cells are kept (voxels
// reordered into hexahedra), lower-dimensional cells counted and skipped, unknown types and ids
// out of range rejected with "cell K" (the file's 0-based cell index).
#include "mesh/io/scanner.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <span>
#include <vector>

namespace vo::io {

struct RawCells {
    std::vector<int64_t> offsets{0}; // CSR over the file's cells
    std::vector<int32_t> conn;       // point ids, each already in [0, INT32_MAX]
    std::size_t size() const { return offsets.size() - 1; }
};

// Moves the volume cells of `raw` (types: one VTK type number per file cell) into mesh's cell
// arrays, sets file_cell_ids / file_cell_count / skipped_by_vtk_type and adds notices. Points
// must already be in mesh.points. Errors are reported through `at` as "cell K".
void assemble_cells(const Scanner& at, RawCells raw, std::span<const int32_t> types, Mesh& mesh);

} // namespace vo::io
