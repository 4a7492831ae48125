#pragma once
// One verification of an order for one view (what `visorder verify` and the fuzz campaigns run):
// the oracle's exact pixel lists, the order's violations against them, and the software
// renderer's image in that order against the oracle's reference image.
#include "mesh/overlap_check.h"
#include "oracle/oracle.h"
#include "oracle/verify.h"
#include "render/image.h"
#include "render/renderer.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vo {

struct VerifyOptions {
    unsigned threads = 1;
    // Runs of the order composited as one unit (a cyclic component): their cells share one place
    // in the order (no violation among them) and the renderer composites them exactly; non-convex
    // cells too. false: every cell by cell projection, every cell its own place.
    const std::vector<OrderUnit>* units = nullptr;
    bool resolve = true;
    bool images = true;            // render and compare images (false: violations only)
    bool keep_images = false;      // keep both images in the result
    Integrator integrator;         // exact by default
    std::size_t max_examples = 10; // violations listed
    // The exact overlap test of the whole mesh (mesh/overlap_check.h) beside the oracle's rays,
    // which see only the overlaps some pixel ray passes through: never, on meshes of at most
    // kSmallMeshCells cells (the command line's and Python's default), or always.
    enum class MeshCheck : uint8_t { never, small_meshes, always };
    MeshCheck mesh_check = MeshCheck::never;
    static constexpr std::size_t kSmallMeshCells = 200000;
};

struct VerifyTimes {
    double mesh_check = 0, trace = 0, check = 0, render = 0, reference = 0;
};

struct VerifyResult {
    OrderCheck order; // exact, given the exact lists
    ImageError image; // renderer in this order vs oracle (when images)
    bool images = false;
    Image rendered, reference; // when keep_images
    OracleStats oracle;
    std::optional<OverlapReport> mesh_check; // when the exact test ran
    RenderStats render;
    VerifyTimes times;
    bool ok() const { return order.ok(); }
    // The documented image tolerance of `verify`: no channel of any pixel off by more than 1e-5
    // (an image-space correct order of convex cells is bit-identical; README "Guarantees").
    static constexpr double kImageTolerance = 1e-5;
    bool image_ok() const { return !images || image.over_1e5 == 0; }
    // Overlapping cells, seen by the oracle's rays or by the exact test of the mesh.
    bool overlaps() const {
        return oracle.overlapping_pairs > 0 || (mesh_check && !mesh_check->ok());
    }
    // What failed, in words (empty: PASS): order violations, overlapping cells (an invalid
    // mesh: no order is right for it), the image off the oracle's, a cyclic view.
    std::vector<std::string> failures(bool cyclic) const;
    bool passed(bool cyclic) const { return failures(cyclic).empty(); }
};

// `order` must be a permutation of the cells (InputError otherwise). Exact coverage and order;
// the images are approximate (double integration, float storage).
VerifyResult verify_order(const Oracle& oracle, const Renderer& renderer, const Camera& cam,
                          const std::vector<int32_t>& order, const TransferFunction& tf,
                          const VerifyOptions& opt);

} // namespace vo
