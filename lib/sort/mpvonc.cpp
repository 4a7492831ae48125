// MPVONC (Williams 1992; paper section 3.3): MPVO's arrows and depth-first search, rooted at
// the exterior cells facing the viewer, farthest centroid first.
#include "core/check.h"
#include "core/parallel.h"
#include "core/timer.h"
#include "sort/baselines.h"
#include "sort/relation_graph.h"
#include "sort/sxmpvo.h"

#include <atomic>

namespace vo {

namespace {

// Filtered exact: front[c] = 1 for every cell with a front-facing exterior triangle.
std::vector<uint8_t> front_exterior_cells(const Topology& topo, const FacePlanes& planes,
                                          const Camera& cam, unsigned threads, ExactContext& ctx) {
    const auto& ext = topo.exterior_tris();
    const auto& pts = topo.mesh().points;
    std::vector<uint8_t> front(topo.num_cells(), 0);
    FacingTest facing(cam, planes.reference());
    std::vector<ExactContext> ctxs(std::max(threads, 1u), ctx.fresh());
    parallel_for(ext.size(), threads, [&](std::size_t b, std::size_t e, unsigned t) {
        for (std::size_t k = b; k < e; ++k) {
            const ExteriorTri& tri = ext[k];
            Sign s = facing(planes.exterior()[k], pts[static_cast<std::size_t>(tri.v[0])],
                            pts[static_cast<std::size_t>(tri.v[1])],
                            pts[static_cast<std::size_t>(tri.v[2])], ctxs[t]);
            if (s == Sign::positive)
                std::atomic_ref<uint8_t>(front[static_cast<std::size_t>(tri.cell)])
                    .store(1, std::memory_order_relaxed);
        }
    });
    for (const ExactContext& c : ctxs) ctx.stats += c.stats;
    return front;
}

// The roots of the search: the cells with front[c], by decreasing centroid distance to the eye
// (orthographic: depth along f), ties by index. Approximate keys.
std::vector<int32_t> sorted_roots(const std::vector<uint8_t>& front,
                                  const std::vector<Vec3>& centroids, const Camera& cam,
                                  std::size_t& scratch) {
    std::vector<int32_t> cells;
    std::vector<double> keys;
    for (std::size_t c = 0; c < front.size(); ++c) {
        if (!front[c]) continue;
        Vec3 d = centroids[c] - cam.eye();
        cells.push_back(static_cast<int32_t>(c));
        keys.push_back(cam.perspective() ? dot(d, d) : dot(d, cam.forward()));
    }
    std::vector<int32_t> order = order_by_decreasing(keys, &scratch);
    scratch += keys.capacity() * sizeof(double) + order.capacity() * sizeof(int32_t);
    for (int32_t& k : order) k = cells[static_cast<std::size_t>(k)];
    return order;
}

} // namespace

MpvoncSorter::MpvoncSorter(const Topology& topo, unsigned threads)
    : topo_(topo), planes_(topo, threads), centroids_(cell_centroids(topo.mesh())) {}

std::string MpvoncSorter::guarantee() const {
    return "exact for convex connected meshes (MPVO); a heuristic otherwise: exterior cells facing "
           "the viewer are search roots by decreasing centroid distance; arrow cycles are reported";
}

std::size_t MpvoncSorter::memory_bytes() const {
    return planes_.memory_bytes() + centroids_.capacity() * sizeof(Vec3);
}

SortResult MpvoncSorter::sort(const Camera& cam, const SortOptions& opt) const {
    SortResult res;
    SortStats& st = res.stats;
    st.n = static_cast<int64_t>(topo_.num_cells());
    ExactContext ctx{opt.arith, {}, opt.filters};
    Stopwatch clock;
    std::vector<int8_t> arrows;
    std::vector<uint8_t> has_front;
    st.arrows = compute_arrows(topo_, planes_, cam, opt.threads, arrows, has_front, ctx);
    st.times.arrows = clock.lap();

    std::vector<uint8_t> front = front_exterior_cells(topo_, planes_, cam, opt.threads, ctx);
    std::size_t root_bytes = 0;
    std::vector<int32_t> roots = sorted_roots(front, centroids_, cam, root_bytes);
    st.times.exterior = clock.lap();

    PnGraph no_pn;
    RelationGraph graph(topo_, arrows, no_pn);
    DfsResult dfs = depth_first_order(graph, has_front, 64, &roots);
    res.order = std::move(dfs.order);
    res.broken = std::move(dfs.broken);
    st.broken_relations = dfs.broken_count, st.sinks = dfs.sinks;
    st.times.dfs = clock.lap();
    st.peak_bytes = arrows.capacity() + has_front.capacity() + front.capacity() + root_bytes +
                    graph.memory_bytes() + dfs.stack_bytes + res.order.capacity() * sizeof(int32_t);

    if (dfs.broken_count > 0 && opt.find_cycles) {
        res.cycles = find_verified_cycles(graph, opt.max_cycles, st.cyclic_components, topo_, cam);
        st.times.cycles = clock.lap();
    }
    st.exact = ctx.stats;
    return res;
}

} // namespace vo
