#include "oracle/verification.h"

#include "core/timer.h"
#include "oracle/exact_compositor.h"
#include "oracle/oracle_image.h"

#include <algorithm>

namespace vo {

VerifyResult verify_order(const Oracle& oracle, const Renderer& renderer, const Camera& cam,
                          const std::vector<int32_t>& order, const TransferFunction& tf,
                          const VerifyOptions& opt) {
    VerifyResult res;
    const std::size_t n = oracle.topology().num_cells();
    check_permutation(order, n);
    opt.integrator.validate();
    Stopwatch clock;
    using MeshCheck = VerifyOptions::MeshCheck;
    if (opt.mesh_check == MeshCheck::always ||
        (opt.mesh_check == MeshCheck::small_meshes && n <= VerifyOptions::kSmallMeshCells))
        res.mesh_check = check_overlaps(oracle.topology(), std::max(1u, opt.threads));
    res.times.mesh_check = clock.lap();
    std::vector<int32_t> pos(n);
    for (std::size_t k = 0; k < order.size(); ++k)
        pos[static_cast<std::size_t>(order[k])] = static_cast<int32_t>(k);
    if (opt.units)
        for (const OrderUnit& u : *opt.units)
            for (int64_t k = u.begin; k < u.end; ++k)
                pos[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] =
                    static_cast<int32_t>(u.begin);
    // The lists are streamed: each pixel's is checked and composited as it is traced, never
    // stored (the memory of the lists is what dominated verify before).
    const unsigned threads = std::max(1u, opt.threads);
    std::vector<OrderCheck> parts(threads);
    Image reference(cam.width(), cam.height());
    const bool constant_field = oracle.mesh().point_scalars.empty();
    const double constant = 0.5 * (tf.smin() + tf.smax());
    res.oracle = oracle.trace_pixels(
        cam, threads,
        [&](unsigned w, int i, int j, std::span<const CellSegment> segs,
            std::span<const SegmentEnds>) {
            check_pixel(segs, pos, i, j, parts[w], opt.max_examples);
            if (!opt.images) return;
            SegmentRGBA c = composite_segments(segs, length(cam.pixel_ray(i, j).dir),
                                               constant_field, constant, tf, opt.integrator);
            float* out = reference.at(i, j);
            out[0] = static_cast<float>(c.r), out[1] = static_cast<float>(c.g);
            out[2] = static_cast<float>(c.b), out[3] = static_cast<float>(c.a);
        });
    for (const OrderCheck& p : parts) merge(res.order, p, opt.max_examples);
    res.times.trace = clock.lap();
    res.times.check = 0; // checked while tracing
    if (!opt.images) return res;
    RenderOptions ro;
    ro.threads = opt.threads, ro.integrator = opt.integrator;
    OracleCompositor exact(oracle);
    if (opt.resolve) ro.exact = &exact, ro.units = opt.units;
    Image rendered = renderer.render(cam, tf, &order, ro, &res.render);
    res.times.render = clock.lap();
    res.times.reference = 0; // composited while tracing
    res.image = compare_images(rendered, reference);
    res.images = true;
    if (opt.keep_images) res.rendered = std::move(rendered), res.reference = std::move(reference);
    return res;
}

std::vector<std::string> VerifyResult::failures(bool cyclic) const {
    std::vector<std::string> f;
    if (!order.ok()) f.push_back("order violations");
    if (overlaps()) f.push_back("overlapping cells (the mesh is invalid)");
    if (!image_ok()) f.push_back("image differs from the oracle's by more than 1e-5");
    if (cyclic) f.push_back("cyclic view");
    return f;
}

} // namespace vo
