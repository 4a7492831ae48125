#pragma once
// SXMPVO (Cook, Max, Silva, Williams 2004, section 4): MPVO arrows across shared faces (Phase
// I), exterior faces sorted by centroid depth (II), an A-buffer of the scan-converted exterior
// faces giving pseudo-neighbour relations (III), and a depth-first topological sort (IV).
// Image-space correct: for every pixel centre, each cell the pixel's ray meets precedes every
// cell that occludes it along that ray, for meshes whose relations are acyclic; otherwise the
// cycles are reported with evidence and broken at stated relations.
#include "raster/face_planes.h"
#include "sort/sorter.h"

namespace vo {

class SxmpvoSorter : public Sorter {
  public:
    // Precomputes the view-independent face planes (paid once for many views) on `threads`
    // threads (the same planes for any number).
    explicit SxmpvoSorter(const Topology& topo, bool use_abuffer = true, unsigned threads = 1);
    std::string name() const override { return use_abuffer_ ? "sxmpvo" : "mpvo"; }
    std::string guarantee() const override;
    SortResult sort(const Camera& cam, const SortOptions& opt) const override;

    const FacePlanes& planes() const { return planes_; }

  private:
    const Topology& topo_;
    FacePlanes planes_;
    std::vector<int32_t> exterior_points_; // points of the exterior triangles, increasing
    bool use_abuffer_;
};

// Phase I alone (filtered exact): arrows[t] = +1 when interior triangle t's inner cell lies
// behind its outer cell, -1 for the opposite, 0 when the eye is in its plane; has_front[c] = 1
// for every cell with an arrow out of it. Returns the number of arrows.
int64_t compute_arrows(const Topology& topo, const FacePlanes& planes, const Camera& cam,
                       unsigned threads, std::vector<int8_t>& arrows,
                       std::vector<uint8_t>& has_front, ExactContext& ctx);

} // namespace vo
