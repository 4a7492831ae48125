#pragma once
// Rectilinear grids for the families: the kept cells of a grid with arbitrary increasing
// coordinates along each axis, as hexahedra or six Kuhn tetrahedra each, mapped by an
// orientation-preserving function. A rectilinear grid (and any affine image of one) is acyclic
// from every viewpoint: the grid planes form a binary space partition that orders its boxes for
// any eye, and the six Kuhn tetrahedra of a box form a fan around its main diagonal, which is
// ordered by the angle about that axis. Any subset of its cells keeps that order.
#include "mesh/mesh.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace vo::families {

enum class GridCell : uint8_t { tet, hex };

struct RectGrid {
    std::vector<double> x, y, z; // strictly increasing grid coordinates
    int nx() const { return static_cast<int>(x.size()) - 1; }
    int ny() const { return static_cast<int>(y.size()) - 1; }
    int nz() const { return static_cast<int>(z.size()) - 1; }
    int64_t boxes() const { return int64_t(nx()) * ny() * nz(); }
};

// Unit spacing 0, 1, ..., n along an axis.
std::vector<double> unit_coordinates(int n);

struct GridMaps {
    // Whether box (i, j, k) is kept (nullptr keeps all).
    std::function<bool(int, int, int)> keep;
    // Grid coordinates to world (nullptr: identity). Must preserve orientation (det > 0) and be
    // affine for the acyclicity argument to carry over.
    std::function<Vec3(const Vec3&)> place;
    // The scalar of a point from its grid coordinates normalised to [0, 1]^3.
    std::function<double(const Vec3&)> scalar;
};

// Appends the kept boxes of `g` with the points they use (in grid order); returns the number of
// cells appended. Deterministic; the caller checks sizes (grid_cell_count) against Limits first.
int64_t append_grid(Mesh& m, const RectGrid& g, GridCell kind, const GridMaps& maps);

// Cells a full grid would have (6 per box for tets).
inline int64_t grid_cell_count(const RectGrid& g, GridCell kind) {
    return g.boxes() * (kind == GridCell::tet ? 6 : 1);
}

// Appends one point and its scalar; returns its id.
int32_t push_point(Mesh& m, const Vec3& p, double scalar);

} // namespace vo::families
