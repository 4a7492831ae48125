#pragma once
// The baseline sorters users compare SXMPVO against (paper section 3.3): the MPVONC heuristic,
// centroid sorts (ours and VTK's vtkCellCenterDepthSort variant) and the power sort. Each
// returns every cell exactly once (degenerate cells included), with ties broken by increasing
// cell index, so that orders are deterministic. Only MPVONC builds relations (it inherits
// MPVO's depth-first search and so reports the relations it had to break); the key sorts never
// detect cycles (cyclic() is false).
//
// Keys are computed in double from the mesh's coordinates (approximate); only the MPVO arrows
// and the facing of exterior triangles used by MPVONC are filtered exact. stats.peak_bytes
// counts the per-view data; the view-independent precomputation is memory_bytes().
#include "raster/face_planes.h"
#include "sort/sorter.h"

#include <cstdint>
#include <vector>

namespace vo {

// MPVONC (Williams 1992; paper section 3.3): MPVO arrows (filtered exact, Phase I), then the
// exterior cells with a front-facing exterior triangle, by decreasing distance of their vertex
// centroid to the eye (orthographic: decreasing depth along the view direction), are the roots
// of the depth-first search, so that the cells behind each are emitted first; then the
// remaining sinks and any cell left, in index order.
// Guarantee: exact (image- and object-space) for convex connected meshes whose arrows are
// acyclic, like MPVO; a heuristic on nonconvex or disconnected meshes (it misses occlusions
// across ray-gaps whenever the occluder's centroid is the farther one). Visibility cycles of
// the arrows are broken where the search closes them and reported (stats.broken_relations,
// broken, cycles). stats: times.arrows (Phase I), times.exterior (exterior facing and the root
// sort), times.dfs; sinks = the search roots taken from the sorted list and the sink list.
class MpvoncSorter : public Sorter {
  public:
    // Precomputes the face planes and the cell centroids (view independent).
    explicit MpvoncSorter(const Topology& topo, unsigned threads = 1); // threads: the planes
    std::string name() const override { return "mpvonc"; }
    std::string guarantee() const override;
    SortResult sort(const Camera& cam, const SortOptions& opt) const override;
    std::size_t memory_bytes() const;

  private:
    const Topology& topo_;
    FacePlanes planes_;
    std::vector<Vec3> centroids_;
};

// Centroid sorts (approximate keys, a heuristic: no guarantee beyond "every cell once").
//  - distance ("centroid"): decreasing distance of the cell's vertex centroid to the eye
//    (perspective); orthographic: decreasing depth (c - eye) . f along the view direction f.
//  - view_depth ("centroid-vtk"): VTK's vtkCellCenterDepthSort evaluates each cell's
//    parametric centre in world space (float) and, back to front, sorts by increasing dot
//    product with the vector from the focal point to the camera position, i.e. by decreasing
//    depth along the direction of projection, for perspective and parallel projections alike,
//    by a quicksort (equal depths in no defined order). Here: decreasing (c - eye) . f with the
//    vertex centroid c (VTK's parametric centre is the vertex centroid for tetrahedra,
//    hexahedra and wedges, not for pyramids: (0.4, 0.4, 0.2)), in double, ties by index.
// stats.times.dfs holds the whole per-view time (keys and sort).
class CentroidSorter : public Sorter {
  public:
    enum class Metric : uint8_t { distance, view_depth };
    CentroidSorter(const Topology& topo, Metric metric);
    std::string name() const override {
        return metric_ == Metric::distance ? "centroid" : "centroid-vtk";
    }
    std::string guarantee() const override;
    SortResult sort(const Camera& cam, const SortOptions& opt) const override;
    std::size_t memory_bytes() const { return centroids_.capacity() * sizeof(Vec3); }

  private:
    const Topology& topo_;
    Metric metric_;
    std::vector<Vec3> centroids_;
};

// A cell's sphere for the power sort: centre and squared radius (approximate, in double).
struct PowerSphere {
    Vec3 centre;
    double radius2 = 0;
};

// Power sort (Max, Hanrahan, Crawfis 1990; Cignoni et al.; paper section 3.3): cells by
// decreasing power |c - e|^2 - r^2 of the eye e with respect to their circumspheres.
// Orthographic: the eye is the point at infinity e = o - L f (L -> infinity); the power is
// L^2 + 2 L (c - o) . f + |c - o|^2 - r^2, whose order for large L is that of the circumcentre
// depth (c - o) . f: cells by decreasing circumcentre depth (the radius drops out).
// Guarantee: image- and object-space correct (and acyclic by construction) for every
// conforming mesh whose cells each have their vertices on a sphere that strictly excludes
// every other vertex of the mesh: a strictly Delaunay tetrahedralization, any subset of its
// cells, a Delaunay subdivision into cubes. Proof: pow_i(x) = |x|^2 - h_i(x) with h_i affine
// and h_i = |p|^2 at the vertices p of cell i, so inside cell a (a convex combination of its
// vertices, some not on b's sphere) h_a > h_b; along a ray from e through a, then b, the affine
// h_a - h_b is positive in a and negative in b, hence positive at e: pow_a(e) < pow_b(e) and
// a composites after b. Cospherical neighbours (a cube split into tets) tie, broken by index,
// and may be wrong; non-Delaunay meshes may be wrong from every view. The spheres are computed
// in double (approximate), so near-ties are decided approximately.
// stats.times.dfs holds the whole per-view time (keys and sort).
class PowerSorter : public Sorter {
  public:
    // Precomputes every cell's sphere (power_sphere).
    explicit PowerSorter(const Topology& topo);
    std::string name() const override { return "power"; }
    std::string guarantee() const override;
    SortResult sort(const Camera& cam, const SortOptions& opt) const override;
    const std::vector<PowerSphere>& spheres() const { return spheres_; }
    std::size_t memory_bytes() const { return spheres_.capacity() * sizeof(PowerSphere); }

  private:
    const Topology& topo_;
    std::vector<PowerSphere> spheres_;
};

// Approximate: the circumsphere of a tetrahedron; for other cells the least-squares sphere of
// their vertices (minimising sum (|p - c|^2 - r^2)^2, i.e. the least-squares plane through the
// vertices lifted to the paraboloid; it is the circumsphere when the vertices are cospherical,
// e.g. a cube). A degenerate cell, or one whose fit is singular in double, gets the point
// sphere (radius 0) at its vertex centroid, so its power is its squared centroid distance.
PowerSphere power_sphere(const Mesh& mesh, std::size_t cell, bool degenerate);

// Approximate: the vertex centroids of all cells (mean of the vertex coordinates).
std::vector<Vec3> cell_centroids(const Mesh& mesh, unsigned threads = 1);

// Indices 0..keys.size()-1 by decreasing key, equal keys by increasing index (-0 equals +0,
// NaN keys come last), exactly in double: an LSD radix sort (11-bit digits, digits that all
// keys share skipped) of the keys rounded to float, then each run of equal floats sorted by
// the doubles. O(n) time unless many keys agree to 24 bits; 12 n + 24K bytes of scratch
// (*scratch_bytes, when given).
std::vector<int32_t> order_by_decreasing(const std::vector<double>& keys,
                                         std::size_t* scratch_bytes = nullptr);

} // namespace vo
