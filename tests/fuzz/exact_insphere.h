#pragma once
// An exact insphere test for the tests (GMP integers): every double is an integer times a power
// of two, so after scaling the five points by a common power of two the determinant is an exact
// integer polynomial. A double evaluation with a generous error bound decides first; the exact
// one runs when it cannot. And dihedral angles for the stiff family's claims.
#include "core/vec.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace vo::test {

// Exact: +1 when e lies strictly outside the sphere through a, b, c, d, 0 on it, -1 strictly
// inside. (a, b, c, d) must not be coplanar.
int insphere_exact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e);
// The same, filtered: double first, insphere_exact when the double value is within a bound.
int insphere(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e,
             int64_t* exact_calls = nullptr);

struct DelaunayReport {
    int64_t tets = 0, checks = 0, inside = 0, cospherical = 0, exact_calls = 0;
};
// For every tetrahedron of `m` and every point of `points` that is not one of its vertices (by
// coordinates), the exact position against its circumsphere. A Delaunay tetrahedralization of
// points in general position has inside == cospherical == 0. Points outside a tetrahedron's
// bounding box grown by its longest edge times 2 are skipped only when clearly outside.
DelaunayReport check_delaunay(const Mesh& m, const std::vector<Vec3>& points);

// Approximate (long double): the six interior dihedral angles of tetrahedron (a, b, c, d), in
// degrees.
std::vector<double> dihedral_angles_deg(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

} // namespace vo::test
