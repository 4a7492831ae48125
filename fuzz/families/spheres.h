#pragma once
// `spheres`: disconnected layered zoo spheres, the paper's Fig. 14.
#include "core/limits.h"
#include "families/registry.h"
#include "mesh/mesh.h"

#include <cstdint>

namespace vo::families {

// count disjoint balls, each a latitude-longitude grid of longitudes x latitudes bands in
// layers + 1 radial layers: the layer touching the centre is tetrahedra around the poles and
// pyramids elsewhere (apex at the centre), each further layer is wedges (prisms) around the
// poles and hexahedra elsewhere (Fig. 14: 6 spheres of 20 x 10 x (1 + 5) give 240 tets, 960
// pyramids, 1,200 wedges, 4,800 hexes). Shell k is the unit shell scaled by 1 + k/2, and the
// coordinates are dyadic with few enough bits that every quad face is exactly planar (a
// trapezoid or a face through the centre) and convex. VTK vertex order; with inverted = none
// every cell is positively oriented, with `alternate` the cells whose band + longitude + layer
// index is odd are written mirrored (negative volume), with `all` every cell is.
struct SpheresParams {
    enum class Inverted : uint8_t { none, alternate, all };
    int count = 6;
    int longitudes = 20, latitudes = 10;
    int layers = 5; // layers of wedges and hexahedra around the central layer
    Inverted inverted = Inverted::none;
    uint64_t seed = 0; // the placement of the spheres (dyadic offsets) and the scalar field
};

struct SpheresCounts {
    int64_t tets = 0, pyramids = 0, wedges = 0, hexes = 0;
    int64_t cells() const { return tets + pyramids + wedges + hexes; }
};
SpheresCounts spheres_counts(const SpheresParams& p);
// Exterior polygon faces, derived: per sphere the outer shell's 2 longitudes triangles and
// (latitudes - 2) longitudes quads.
int64_t spheres_exterior_faces(const SpheresParams& p);

// Deterministic. Throws UsageError for bad parameters, ResourceError beyond `limits`.
Mesh make_spheres(const SpheresParams& p, const Limits& limits = default_limits());

FamilyInfo spheres_family();

} // namespace vo::families
