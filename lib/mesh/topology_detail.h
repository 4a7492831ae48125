#pragma once
// Internals of Topology shared by its two implementation files. Not installed API.
#include "mesh/mesh.h"
#include "predicates/predicates.h"

#include <cstdint>
#include <string>

namespace vo {
class Topology;
}

namespace vo::detail {

// A cell face as an oriented polygon of distinct vertex ids (n <= 4).
struct CellPoly {
    int n = 0;
    int32_t v[4] = {0, 0, 0, 0};
};

std::string poly_name(const CellPoly& p); // "(a b c)"
CellPoly cell_face(const Mesh& m, std::size_t c, int f, bool flipped);
int poly_triangles(const CellPoly& p, int32_t out[2][3]);

// Filtered exact: the sign of the cell's volume in the file's vertex order (tets: orient3d;
// other types: closed volume of the canonically triangulated table faces).
Sign cell_volume_sign(const Mesh& m, std::size_t c, ExactContext& ctx);
// Filtered exact: throws InputError if a quad face is folded or a bow tie (a diagonal split
// whose two triangles have opposite normals).
void check_face_convex(const Mesh& m, std::size_t c, const CellPoly& quad, ExactContext& ctx);
// Filtered exact: sets report().convex when the mesh is one component whose boundary is a
// closed, consistently oriented, vertex-manifold sphere with no reflex edge.
void decide_convexity(Topology& t, ExactContext& ctx);

} // namespace vo::detail
