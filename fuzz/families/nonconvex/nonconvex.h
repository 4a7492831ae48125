#pragma once
// `nonconvex`: random closed surfaces (OpenMesh) tetrahedralized with TetGen. Built only with
// both (VISORDER_HAVE_TETGEN and VISORDER_HAVE_OPENMESH).
#include "core/limits.h"
#include "families/openmesh/surfaces.h"
#include "families/registry.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace vo::families {

// A torus, a bent tube, a star-shaped blob with deep concavities, or nested shells with a cavity
// and a core (openmesh/surfaces.h), meshed one of three ways:
//   delaunay: TetGen's Delaunay tetrahedralization of a point set (no PLC: the surface vertices,
//     jittered by up to 1e-4 of the surface size to break the grids' cospherical
//     degeneracies, and `points` random points inside), carved by dropping every tetrahedron
//     whose centroid is not inside the surfaces (exact parity of crossings along +x; undecided
//     cases are dropped). The rest is a subset of a Delaunay tetrahedralization, hence acyclic
//     from every view; its tetrahedra have empty circumspheres (the tests check it exactly);
//   plc: TetGen's constrained Delaunay tetrahedralization of the surfaces ('p'), holes in the
//     cavities;
//   quality: the same with quality refinement ('pq' with radius-edge bound `ratio`).
struct NonconvexParams {
    enum class Mesher : uint8_t { delaunay, plc, quality };
    SurfaceShape shape = SurfaceShape::blob;
    Mesher mesher = Mesher::delaunay;
    int resolution = 8;
    int points = 150;
    double ratio = 2;
    uint64_t seed = 0; // the surface's shape, the jitter and the inner points
};

// Deterministic. Throws UsageError for bad parameters and TetGen failures, ResourceError beyond
// `limits`.
Mesh make_nonconvex(const NonconvexParams& p, const Limits& limits = default_limits());

// Exact: whether a point q is inside the solid bounded by the surfaces (+1), outside (-1) or
// undecided (0: the ray from q along +x meets an edge or a vertex, or q lies on a triangle): the
// parity of the ray's crossings, each decided by orient2d in the (y, z) plane and orient3d.
// Triangles are bucketed by their (y, z) bounding boxes on a grid (conservatively, so only the
// work, not the answer, depends on it).
class SurfaceInsideTest {
  public:
    explicit SurfaceInsideTest(const SurfaceSet& s);
    int operator()(const Vec3& q) const;

  private:
    struct Tri {
        Vec3 a, b, c;
    };
    std::vector<Tri> tris_;
    std::vector<int64_t> start_; // CSR over the buckets
    std::vector<int32_t> items_;
    double y0_ = 0, z0_ = 0, hy_ = 1, hz_ = 1;
    int n_ = 1;
    int bucket_y(double y) const;
    int bucket_z(double z) const;
};
int inside_surfaces(const SurfaceSet& s, const Vec3& q);

FamilyInfo nonconvex_family();

} // namespace vo::families
