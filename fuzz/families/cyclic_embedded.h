#pragma once
// The embedded variant of `cyclic` (fuzz/families/tetgen/embedded.cpp, built with TetGen only).
#include "core/limits.h"
#include "families/cyclic.h"
#include "mesh/mesh.h"

namespace vo::families {

// The ring of tetrahedral sticks inside a box of clearance p.margin, the space between filled by
// TetGen ('pY': a constrained Delaunay tetrahedralization that keeps every input facet as it is,
// holes at the sticks), with the sticks themselves added as cells: one connected conforming mesh
// (the sticks share their faces with the filler). Scalar: the sticks' values on their points, a
// smooth function of the position elsewhere.
Mesh make_embedded_cycle(const CyclicParams& p, const Limits& limits);

} // namespace vo::families
