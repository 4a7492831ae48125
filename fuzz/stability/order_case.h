#pragma once
// Internal: one mesh prepared for many views (topology, oracle, sorter, renderer) and the run of
// one view in both arithmetic variants (stability.h, OrderCase).
#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "oracle/oracle.h"
#include "render/image.h"
#include "render/renderer.h"
#include "render/transfer_function.h"
#include "sort/sxmpvo.h"
#include "stability/stability.h"
#include "view/view.h"

#include <memory>
#include <string>
#include <vector>

namespace vo::stability {

// The view-independent structures of one mesh. Not copyable (they refer to each other).
class MeshRig {
  public:
    explicit MeshRig(Mesh mesh);
    MeshRig(const MeshRig&) = delete;
    MeshRig& operator=(const MeshRig&) = delete;

    const Mesh& mesh() const { return *mesh_; }
    const Topology& topology() const { return *topo_; }
    const Oracle& oracle() const { return *oracle_; }
    const SxmpvoSorter& sorter() const { return *sorter_; }
    const Renderer& renderer() const { return *renderer_; }

  private:
    std::unique_ptr<Mesh> mesh_;
    std::unique_ptr<Topology> topo_;
    std::unique_ptr<Oracle> oracle_;
    std::unique_ptr<SxmpvoSorter> sorter_;
    std::unique_ptr<Renderer> renderer_;
};

struct CaseLabel {
    std::string sweep, group, name, param;
    bool expect_cyclic = false;
};

// What the exact variant produced, kept for the invariance comparisons of a group.
struct ExactArtifacts {
    std::vector<int32_t> order;
    Image image;
};

// Runs `view` on the rig: the oracle's exact lists and reference image once, then the exact
// variant in this process and the float-only variant (in a child process when opt.isolate).
// `keep` (optional) receives the exact variant's order and image.
OrderCase run_order_case(const MeshRig& rig, const View& view, const TransferFunction& tf,
                         const CaseLabel& label, const Options& opt,
                         ExactArtifacts* keep = nullptr);

// The case's exact image and order against a base case's (fills base_image_diff and
// base_order_same).
void compare_with_base(OrderCase& c, const ExactArtifacts& mine, const ExactArtifacts& base);

// A transfer function for a mesh: the default preset over its scalar range with tau_max =
// `optical_depth` / (bounding-box diagonal), so that a ray through the whole mesh sees an
// optical depth of about `optical_depth`. `diagonal` > 0 overrides the mesh's own (to scale
// tau exactly with the mesh).
TransferFunction case_tf(const Mesh& m, double optical_depth = 3.0, double diagonal = 0);

} // namespace vo::stability
