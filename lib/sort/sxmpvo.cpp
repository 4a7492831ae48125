#include "sort/sxmpvo.h"

#include "core/check.h"
#include "core/parallel.h"
#include "core/timer.h"
#include "raster/coverage.h"
#include "sort/exterior_pass.h"
#include "sort/relation_graph.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace vo {

// Phase I (section 3.2): one filtered exact facing per interior triangle, against the
// precomputed plane; parallel over triangles, each thread its own predicate counters.
int64_t compute_arrows(const Topology& topo, const FacePlanes& planes, const Camera& cam,
                       unsigned threads, std::vector<int8_t>& arrows,
                       std::vector<uint8_t>& has_front, ExactContext& ctx) {
    const auto& tris = topo.interior_tris();
    const auto& pl = planes.interior();
    const auto& pts = topo.mesh().points;
    arrows.assign(tris.size(), 0);
    has_front.assign(topo.num_cells(), 0);
    FacingTest facing(cam, planes.reference());
    std::vector<ExactContext> ctxs(std::max(threads, 1u), ctx.fresh());
    std::vector<int64_t> counts(ctxs.size(), 0);
    parallel_for(tris.size(), threads, [&](std::size_t b, std::size_t e, unsigned t) {
        ExactContext& c = ctxs[t];
        int64_t n = 0;
        for (std::size_t k = b; k < e; ++k) {
            const InteriorTri& tri = tris[k];
            Sign s = facing(pl[k], pts[static_cast<std::size_t>(tri.v[0])],
                            pts[static_cast<std::size_t>(tri.v[1])],
                            pts[static_cast<std::size_t>(tri.v[2])], c);
            if (s == Sign::zero) continue; // the eye in the face's plane: no ray crosses it
            ++n;
            // Eye on the outer side: the outer cell occludes the inner one (inner < outer).
            arrows[k] = s == Sign::positive ? 1 : -1;
            auto behind = static_cast<std::size_t>(s == Sign::positive ? tri.inner : tri.outer);
            std::atomic_ref<uint8_t>(has_front[behind]).store(1, std::memory_order_relaxed);
        }
        counts[t] = n;
    });
    int64_t total = 0;
    for (std::size_t t = 0; t < ctxs.size(); ++t) ctx.stats += ctxs[t].stats, total += counts[t];
    return total;
}

namespace {

// The sorter's own memory over one sort: what is alive now, and the largest total so far.
struct Footprint {
    std::size_t now = 0, peak = 0;
    void add(std::size_t b) { now += b, peak = std::max(peak, now); }
    void remove(std::size_t b) { now -= std::min(now, b); }
};

struct Collected {
    std::vector<PnCollector> pn;
    std::vector<PnSegment> order; // the pairs in tile order
    PixStats pix;
    ExactStats exact;
    int64_t tiles = 0;
    std::size_t bytes = 0;
};

// Phase III (section 4.1), tiled: the non-empty tiles in screen order, scanned and walked in
// parallel (each thread takes the next tile), PN pairs collected per thread, to be merged in
// tile order (the result does not depend on the number of threads).
Collected run_abuffer(const Topology& topo, const PixelGrid& grid, const ExteriorPass& pass,
                      const SortOptions& opt) {
    Collected out;
    std::vector<uint32_t> tiles;
    for (std::size_t t = 0; t + 1 < pass.bin_start.size(); ++t)
        if (pass.bin_start[t + 1] > pass.bin_start[t]) tiles.push_back(static_cast<uint32_t>(t));
    out.tiles = static_cast<int64_t>(tiles.size());
    if (tiles.empty()) return out;
    const unsigned nthreads =
        std::max(1u, std::min<unsigned>(opt.threads, static_cast<unsigned>(tiles.size())));
    // Each thread's state on cache lines of its own (no false sharing of counters).
    struct alignas(64) Worker {
        PixTile tile;
        PnCollector pn;
        std::vector<std::pair<uint32_t, PnSegment>> segments; // (tile, its pairs)
        PixStats stats;
        ExactContext ctx;
    };
    std::vector<Worker> workers(nthreads);
    std::atomic<std::size_t> next{0};
    parallel_for(nthreads, nthreads, [&](std::size_t, std::size_t, unsigned th) {
        Worker& w = workers[th];
        w.ctx = ExactContext{opt.arith, {}, opt.filters};
        for (std::size_t k; (k = next.fetch_add(1)) < tiles.size();) {
            const uint32_t t = tiles[k];
            const uint32_t b = pass.bin_start[t];
            const std::size_t first = w.pn.size();
            w.tile.run(grid, topo, pass.tile_rect(t, grid.screen()), pass.faces.data(),
                       pass.bins.data() + b, pass.bin_start[t + 1] - b, w.ctx, w.stats,
                       [&](const PnFound& p) { w.pn.add(p); });
            w.segments.push_back({t, PnSegment{th, first, w.pn.size()}});
        }
    });
    std::vector<std::pair<uint32_t, PnSegment>> all;
    for (Worker& w : workers) {
        all.insert(all.end(), w.segments.begin(), w.segments.end());
        out.pix += w.stats, out.exact += w.ctx.stats;
        out.bytes += w.tile.memory_bytes() + w.pn.memory_bytes();
        out.pn.push_back(std::move(w.pn));
    }
    std::sort(all.begin(), all.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    out.order.reserve(all.size());
    for (const auto& s : all) out.order.push_back(s.second);
    out.bytes += out.order.capacity() * sizeof(PnSegment);
    return out;
}

// The A-buffer tile side: opt.tile rounded down to a power of two in [8, 256].
int tile_shift(int tile) {
    int shift = 3;
    while (shift < 8 && (2 << shift) <= tile) ++shift;
    return shift;
}

} // namespace

SxmpvoSorter::SxmpvoSorter(const Topology& topo, bool use_abuffer, unsigned threads)
    : topo_(topo), planes_(topo, threads), exterior_points_(exterior_points(topo)),
      use_abuffer_(use_abuffer) {}

std::string SxmpvoSorter::guarantee() const {
    return use_abuffer_ ? "image-space correct for every acyclic view: at every pixel centre each "
                          "cell precedes "
                          "the cells that occlude it; cycles are reported with evidence"
                        : "exact for convex connected meshes (MPVO); misses relations across "
                          "ray-gaps otherwise";
}

SortResult SxmpvoSorter::sort(const Camera& cam, const SortOptions& opt) const {
    SortResult res;
    SortStats& st = res.stats;
    st.n = static_cast<int64_t>(topo_.num_cells());
    ExactContext ctx{opt.arith, {}, opt.filters};
    Stopwatch clock;
    std::vector<int8_t> arrows;
    std::vector<uint8_t> has_front;
    st.arrows = compute_arrows(topo_, planes_, cam, opt.threads, arrows, has_front, ctx);
    st.times.arrows = clock.lap();
    Footprint mem;
    mem.add(arrows.capacity() + has_front.capacity());

    PnGraph pn;
    st.abuffer_skipped = !use_abuffer_ || (topo_.convex() && !opt.force_abuffer);
    if (!st.abuffer_skipped) {
        PixelGrid grid(cam);
        const std::size_t grid_bytes = (grid.width() + grid.height()) * sizeof(Vec3);
        mem.add(grid_bytes);
        Collected found;
        {
            ExteriorPass pass = exterior_pass(topo_, planes_, exterior_points_, grid,
                                              tile_shift(opt.tile), opt.threads, ctx);
            st.times.exterior = clock.lap();
            st.b = pass.scanned;
            st.wh = pass.covered.area();
            mem.add(pass.peak_bytes);
            mem.remove(pass.peak_bytes - pass.bytes);
            found = run_abuffer(topo_, grid, pass, opt);
            mem.add(found.bytes);
            mem.remove(pass.bytes);
        }
        mem.remove(found.bytes); // the collectors are the merge's now
        pn = PnGraph(topo_.num_cells(), std::move(found.pn), found.order, opt.threads);
        mem.add(pn.merge_bytes());
        mem.remove(pn.merge_bytes() + grid_bytes);
        mem.add(pn.memory_bytes());
        for (std::size_t c = 0; c < pn.relations(); ++c)
            has_front[static_cast<std::size_t>(pn.occluded(static_cast<int64_t>(c)))] = 1;
        st.pix = found.pix, st.a = found.pix.fragments, st.tiles = found.tiles;
        st.head_insertions = found.pix.head_insertions, st.pn_pairs = found.pix.pairs;
        st.pn_relations = static_cast<int64_t>(pn.relations());
        ctx.stats += found.exact;
        st.times.abuffer = clock.lap();
    }

    RelationGraph graph(topo_, arrows, pn, opt.threads);
    mem.add(graph.memory_bytes());
    mem.remove(pn.memory_bytes());
    pn.drop_occluded(); // the graph has them
    mem.add(pn.memory_bytes());
    DfsResult dfs = depth_first_order(graph, has_front, 64);
    res.order = std::move(dfs.order);
    res.broken = std::move(dfs.broken);
    st.broken_relations = dfs.broken_count, st.sinks = dfs.sinks;
    st.times.dfs = clock.lap();
    mem.add(dfs.stack_bytes + res.order.capacity() * sizeof(int32_t));
    st.peak_bytes = mem.peak;

    if (dfs.broken_count > 0 && opt.find_cycles) {
        res.cycles = find_verified_cycles(graph, opt.max_cycles, st.cyclic_components, topo_, cam);
        st.times.cycles = clock.lap();
    }
    if (dfs.broken_count > 0 && opt.resolve) { // components back to front, cyclic ones as units
        Condensation c = condensation_order(graph);
        res.order = std::move(c.order), res.units = std::move(c.units);
        st.times.cycles += clock.lap();
    }
    st.exact = ctx.stats;
    return res;
}

} // namespace vo
