#pragma once
// A mesh of some cells of another (points renumbered compactly, point scalars kept), for writing
// the cells a report is about as their own VTK file. Not CLI-specific.
#include "mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace vo::cli {

// The cells of `mesh` listed in `cells` (cell indices, in that order); the result's cell k is
// mesh cell cells[k], its file ids are 0..k-1 (as written by write_vtk).
Mesh submesh(const Mesh& mesh, const std::vector<int32_t>& cells);

} // namespace vo::cli
