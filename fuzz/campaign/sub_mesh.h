#pragma once
// A mesh made of some cells of another, for shrinking a failing case. Unlike a compact
// renumbering in first-use order, the kept points keep their relative order: quad faces are
// split through their smallest point id (mesh/cell_types.h: split_quad), so the sub-mesh's cells
// are exactly the same triangulated solids as in the original mesh.
#include "mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace vo::campaign {

// The cells `cells` of `mesh` (cell indices, kept in the given order: cell k of the result is
// mesh cell cells[k]); points used by them, in increasing original id; point scalars kept.
// Exact (copies doubles).
Mesh sub_mesh(const Mesh& mesh, const std::vector<int32_t>& cells);

} // namespace vo::campaign
