#pragma once
// `stiff`: numerically stiff and extreme meshes (slivers, needles, huge and tiny scales, offsets,
// near-coplanar faces one ulp apart, cells smaller than a pixel), all acyclic by construction.
#include "core/limits.h"
#include "families/registry.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace vo::families {

// shape grid: an n^3 rectilinear grid whose box sides along each axis are 1 or `thin` (a power
// of two; each axis has both), six Kuhn tetrahedra per box: flat tetrahedra, needles (1 x thin x
// thin boxes) and tiny ones (thin^3).
// shape sliver: `count` bipyramids in a row along x, each five tetrahedra: a sliver a = (0,0,0),
// b = (1,1,0), c = (1,0,h), d = (0,1,h) whose four dihedral angles at its edges ac, ad, bc, bd
// equal atan(2 h sqrt(1 + h^2)) = `angle` (h a multiple of 2^-32, so within relative 2e-4 of it
// at 1e-4 degrees, closer for larger angles), and four caps joining its faces to apexes below and
// above (at distance L in [1, 2] from its mid plane: the six points are in Delaunay position,
// which the tests check exactly), each bipyramid under a random signed permutation of the axes.
// shape coplanar: `count` pairs of Kuhn grid blocks, one above the other, sheared by the exact
// map z += s x (s = 0 or 2^-k): the lower block's top face and the upper block's bottom face
// lie in parallel planes `ulps` ulps of 1 apart (ulps * 2^-52 vertically; 0 = coincident,
// unshared faces), triangulated differently.
// shape tiny: `count` tetrahedra each inside one quadrant of a pixel square of the orthographic
// lattice view with pixel size `pixel` (views.h lattice_view, phase 0.5: pixel centres at
// (k + 1/2) pixel), so that none covers a pixel centre, next to a block of ordinary cells.
// Every shape is then scaled by `scale` (rounded to a power of two) and offset by (ox, oy, oz):
// exactly, or the parameters are refused (UsageError) when a coordinate would round.
struct StiffParams {
    enum class Shape : uint8_t { grid, sliver, coplanar, tiny };
    Shape shape = Shape::sliver;
    int count = 4;
    int n = 4;             // grid: boxes per axis
    double thin = 1e-6;    // grid: the thin side (rounded to a power of two)
    double angle = 1e-3;   // sliver: smallest dihedral angle in degrees
    int ulps = 1;          // coplanar: the gap between the near-coplanar faces
    double pixel = 0.0625; // tiny: the lattice view's pixel (rounded to a power of two)
    double scale = 1;      // rounded to a power of two
    double ox = 0, oy = 0, oz = 0;
    uint64_t seed = 0;
};

// How a stiff mesh was built: the cells of each part (a bipyramid, a coplanar block, a tiny
// cell, the grid, the tiny shape's block) and, for coplanar, each pair's shear s (z += s x,
// before scale and offset).
struct StiffLayout {
    std::vector<int64_t> part_first_cell; // part k has cells [first[k], first[k + 1])
    std::vector<double> shears;
};

// Deterministic. Throws UsageError for bad parameters (also a scale and offset that would round
// coordinates), ResourceError beyond `limits`.
Mesh make_stiff(const StiffParams& p, const Limits& limits = default_limits(),
                StiffLayout* layout = nullptr);

// The sliver height h for an angle in degrees (a multiple of 2^-32), and the smallest dihedral
// angle (degrees) of that sliver, atan(2 h sqrt(1 + h^2)) (approximate: libm).
double sliver_height(double angle_deg);
double sliver_angle_deg(double h);

// For shape tiny: the lattice view (after scale and offset) from which the first `count` cells
// cover no pixel centre; throws UsageError when the offsets are not multiples of the world
// pixel (the lattice would not line up).
View stiff_tiny_view(const StiffParams& p);

FamilyInfo stiff_family();

} // namespace vo::families
