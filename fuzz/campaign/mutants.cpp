#include "campaign/mutants.h"

#include "campaign/mutant_abuffer.h"
#include "sort/pn_relations.h"
#include "sort/relation_graph.h"
#include "sort/sxmpvo.h"

#include <algorithm>

namespace vo::campaign {

namespace {

enum class Bug : uint8_t {
    none,
    arrows_flip_x,
    eye_plane,
    topleft,
    rect,
    tiles,
    pn_offset,
    pn_dedupe,
    convex,
    dfs_done,
    no_witness,
    cycle_search,
    evidence,
    depth_ties,
    float_fallback,
    bound_predicates,
    bound_pixel_edge,
    bound_facing,
    bound_depth,
};

struct Entry {
    MutantInfo info;
    Bug bug;
};

const std::vector<Entry>& entries() {
    static const std::vector<Entry> e = {
        {{"mutant-none", "control", "SXMPVO reimplemented from lib/'s pieces, unbroken"},
         Bug::none},
        {{"mutant-arrows", "arrows",
          "MPVO arrows reversed for interior faces whose normal has x > 0"},
         Bug::arrows_flip_x},
        {{"mutant-eye-plane", "eye in plane",
          "the eye in a face's plane: interior faces get the arrow inner-behind-outer, exterior "
          "faces are scanned as back faces"},
         Bug::eye_plane},
        {{"mutant-topleft", "top-left rule",
          "the top-left rule replaced by >=: a centre on an edge counts for every face there"},
         Bug::topleft},
        {{"mutant-rect", "pixel rectangles",
          "the exact projected pixel rectangle of a face one column short"},
         Bug::rect},
        {{"mutant-tiles", "tiles", "the last row of every 8-pixel A-buffer tile is dropped"},
         Bug::tiles},
        {{"mutant-pn-offset", "PN extraction",
          "PN pairs off by one entry: the occluded cell read from the entry before the front face"},
         Bug::pn_offset},
        {{"mutant-pn-dedupe", "PN dedupe",
          "PN duplicates removed by the occluded cell alone: one occluder per cell survives"},
         Bug::pn_dedupe},
        {{"mutant-convex", "convexity shortcut",
          "the A-buffer skipped for every connected mesh, convex or not"},
         Bug::convex},
        {{"mutant-dfs-done", "DFS visited state",
          "the DFS marks a pushed cell done instead of open: back edges to non-root cells are "
          "missed"},
         Bug::dfs_done},
        {{"mutant-no-witness", "cycle search",
          "relations broken to complete the order, but no witness cycle searched or reported"},
         Bug::no_witness},
        {{"mutant-cycle-search", "cycle search",
          "a witness for the first cyclic component only; the others' broken relations are "
          "unexplained"},
         Bug::cycle_search},
        {{"mutant-evidence", "evidence re-check",
          "the sorter's re-check accepts anything, and PN evidence names the pixel to the right"},
         Bug::evidence},
        {{"mutant-depth-ties", "depth ties",
          "equal depths in a PIX list ordered back faces first (touching components break)"},
         Bug::depth_ties},
        {{"mutant-float", "exact fallback",
          "the exact fallback replaced by floats (Arith::float_only) in the sorter"},
         Bug::float_fallback},
        {{"mutant-bound-predicates", "filter bound: predicates",
          "the error bounds of predicates.h's filters (orient2d/3d, orient_dir, ray_side, det_dir, "
          "cross_dot, volume) 4x too small, everywhere"},
         Bug::bound_predicates},
        {{"mutant-bound-pixel-edge", "filter bound: edge functions",
          "the edge-function bound of the scan conversion 16x too small, everywhere (the "
          "A-buffer's "
          "affine models carry more slack than 4x: mutants.h)"},
         Bug::bound_pixel_edge},
        {{"mutant-bound-facing", "filter bound: face planes",
          "the face planes' facing bound 4x too small, everywhere"},
         Bug::bound_facing},
        {{"mutant-bound-depth", "filter bound: depth comparisons",
          "the depth-comparison bound (A-buffer, renderer, oracle) 16x too small, everywhere (the "
          "A-buffer's affine models carry more slack than 4x: mutants.h)"},
         Bug::bound_depth},
    };
    return e;
}

const Entry* find(const std::string& name) {
    for (const Entry& e : entries())
        if (e.info.name == name) return &e;
    return nullptr;
}

// arrows_flip_x: reverse the arrow of every interior triangle whose normal (from its inner cell
// into its outer cell) has a positive x component (float: a mutant needs no more).
void flip_arrows(const Topology& topo, std::vector<int8_t>& arrows) {
    const auto& pts = topo.mesh().points;
    const auto& tris = topo.interior_tris();
    for (std::size_t k = 0; k < tris.size(); ++k) {
        const InteriorTri& t = tris[k];
        const Vec3& a = pts[static_cast<std::size_t>(t.v[0])];
        Vec3 n = cross(pts[static_cast<std::size_t>(t.v[1])] - a,
                       pts[static_cast<std::size_t>(t.v[2])] - a);
        if (n.x > 0) arrows[k] = static_cast<int8_t>(-arrows[k]);
    }
}

// eye_plane: faces whose plane holds the eye (no arrow) get inner-behind-outer.
void eye_plane_arrows(const Topology& topo, const Camera& cam, std::vector<int8_t>& arrows) {
    ExactContext ctx;
    const auto& pts = topo.mesh().points;
    const auto& tris = topo.interior_tris();
    for (std::size_t k = 0; k < tris.size(); ++k) {
        const InteriorTri& t = tris[k];
        if (arrows[k] == 0 &&
            cam.facing(pts[static_cast<std::size_t>(t.v[0])], pts[static_cast<std::size_t>(t.v[1])],
                       pts[static_cast<std::size_t>(t.v[2])], ctx) == Sign::zero)
            arrows[k] = 1;
    }
}

std::vector<uint8_t> cells_with_front(const Topology& topo, const std::vector<int8_t>& arrows,
                                      const PnGraph& pn) {
    std::vector<uint8_t> has_front(topo.num_cells(), 0);
    const auto& tris = topo.interior_tris();
    for (std::size_t k = 0; k < tris.size(); ++k)
        if (arrows[k] != 0)
            has_front[static_cast<std::size_t>(arrows[k] > 0 ? tris[k].inner : tris[k].outer)] = 1;
    for (std::size_t r = 0; r < pn.relations(); ++r)
        has_front[static_cast<std::size_t>(pn.occluded(static_cast<int64_t>(r)))] = 1;
    return has_front;
}

// Phase IV (section 4.2), the mutants' own: sinks in index order, then the cells left, each the
// root of an iterative DFS emitting a cell after every cell behind it; an edge to an open cell
// closes a cycle and is ignored (recorded). dfs_done marks pushed cells done, not open.
DfsResult mutant_dfs(const RelationGraph& g, const std::vector<uint8_t>& has_front, bool dfs_done) {
    const std::size_t n = g.num_cells();
    DfsResult res;
    enum : uint8_t { fresh = 0, open = 1, done = 2 };
    std::vector<uint8_t> state(n, fresh);
    struct Frame {
        int32_t cell;
        int64_t pos;
    };
    std::vector<Frame> stack;
    auto visit = [&](int32_t root) {
        state[static_cast<std::size_t>(root)] = open;
        stack.push_back({root, 0});
        while (!stack.empty()) {
            Frame& top = stack.back();
            int32_t nb = g.next_behind(top.cell, top.pos);
            if (nb < 0) {
                state[static_cast<std::size_t>(top.cell)] = done;
                res.order.push_back(top.cell);
                stack.pop_back();
                continue;
            }
            uint8_t s = state[static_cast<std::size_t>(nb)];
            if (s == fresh) {
                state[static_cast<std::size_t>(nb)] = dfs_done ? done : open;
                stack.push_back({nb, 0});
            } else if (s == open) {
                if (res.broken.size() < 64)
                    res.broken.push_back(g.relation_before(top.cell, top.pos));
                ++res.broken_count;
            }
        }
    };
    for (std::size_t c = 0; c < n; ++c)
        if (!has_front[c] && state[c] == fresh) ++res.sinks, visit(static_cast<int32_t>(c));
    for (std::size_t c = 0; c < n; ++c)
        if (state[c] == fresh) visit(static_cast<int32_t>(c));
    // dfs_done can emit a cell twice (pushed while already on the stack); keep the first.
    std::vector<uint8_t> seen(n, 0);
    std::vector<int32_t> order;
    for (int32_t c : res.order)
        if (!seen[static_cast<std::size_t>(c)]++) order.push_back(c);
    res.order = std::move(order);
    return res;
}

// evidence: every PN step claims the pixel to its right, every cycle "verified".
void break_evidence(std::vector<Cycle>& cycles) {
    for (Cycle& c : cycles) {
        for (Relation& r : c.steps)
            if (r.kind == Relation::Kind::pn) ++r.i;
        c.verified = true;
    }
}

AbufferBugs abuffer_bugs(Bug b) {
    AbufferBugs a;
    a.pn_off_by_one = b == Bug::pn_offset, a.topleft_inclusive = b == Bug::topleft;
    a.eye_plane = b == Bug::eye_plane, a.rect_short = b == Bug::rect;
    a.tile_seams = b == Bug::tiles, a.ties_back_first = b == Bug::depth_ties;
    a.pn_dedupe_by_cell = b == Bug::pn_dedupe;
    return a;
}

class MutantSorter : public Sorter {
  public:
    MutantSorter(const Topology& topo, const Entry& e) : topo_(topo), planes_(topo), e_(e) {}
    std::string name() const override { return e_.info.name; }
    std::string guarantee() const override {
        return e_.bug == Bug::none
                   ? "SXMPVO reimplemented from lib/'s pieces (the mutants' control)"
                   : "none: a deliberately broken SXMPVO for testing campaigns";
    }
    // Filtered exact like SXMPVO except for the mutated step (single-threaded, one tile).
    SortResult sort(const Camera& cam, const SortOptions& opt) const override;

  private:
    const Topology& topo_;
    FacePlanes planes_;
    const Entry& e_;
};

SortResult MutantSorter::sort(const Camera& cam, const SortOptions& opt) const {
    const Bug bug = e_.bug;
    SortResult res;
    SortStats& st = res.stats;
    st.n = static_cast<int64_t>(topo_.num_cells());
    ExactContext ctx{bug == Bug::float_fallback ? Arith::float_only : opt.arith, {}, opt.filters};
    std::vector<int8_t> arrows;
    std::vector<uint8_t> unused;
    st.arrows = compute_arrows(topo_, planes_, cam, 1, arrows, unused, ctx);
    if (bug == Bug::arrows_flip_x) flip_arrows(topo_, arrows);
    if (bug == Bug::eye_plane) eye_plane_arrows(topo_, cam, arrows);
    const bool skip = bug == Bug::convex ? topo_.num_components() == 1 : topo_.convex();
    PnGraph pn = skip ? PnGraph() : reference_pn(topo_, cam, abuffer_bugs(bug), ctx);
    st.abuffer_skipped = skip;
    st.pn_relations = static_cast<int64_t>(pn.relations());
    std::vector<uint8_t> has_front = cells_with_front(topo_, arrows, pn);
    RelationGraph graph(topo_, arrows, pn);
    DfsResult dfs = mutant_dfs(graph, has_front, bug == Bug::dfs_done);
    res.order = std::move(dfs.order);
    res.broken = std::move(dfs.broken);
    st.broken_relations = dfs.broken_count, st.sinks = dfs.sinks;
    if (dfs.broken_count > 0 && opt.find_cycles && bug != Bug::no_witness) {
        int max = bug == Bug::cycle_search ? 1 : opt.max_cycles;
        res.cycles = find_verified_cycles(graph, max, st.cyclic_components, topo_, cam);
        if (bug == Bug::evidence) break_evidence(res.cycles);
    }
    st.exact = ctx.stats;
    return res;
}

} // namespace

const std::vector<MutantInfo>& mutants() {
    static const std::vector<MutantInfo> m = [] {
        std::vector<MutantInfo> v;
        for (const Entry& e : entries()) v.push_back(e.info);
        return v;
    }();
    return m;
}

std::vector<std::string> mutant_names() {
    std::vector<std::string> v;
    for (const Entry& e : entries()) v.push_back(e.info.name);
    return v;
}

bool is_mutant(const std::string& name) {
    return find(name) != nullptr;
}

std::unique_ptr<Sorter> make_mutant(const std::string& name, const Topology& topo) {
    const Entry* e = find(name);
    if (!e) return nullptr;
    if (e->bug >= Bug::bound_predicates) return make_sorter("sxmpvo", topo);
    return std::make_unique<MutantSorter>(topo, *e);
}

FilterPolicy mutant_filter_bug(const std::string& name) {
    FilterPolicy p;
    const Entry* e = find(name);
    if (!e) return p;
    auto scale = [&](PredicateKind k, double f = kMutantBoundScale) { p.set_bound_scale(k, f); };
    switch (e->bug) {
    case Bug::bound_predicates:
        for (PredicateKind k :
             {PredicateKind::orient2d, PredicateKind::orient3d, PredicateKind::orient_dir,
              PredicateKind::ray_side, PredicateKind::det_dir, PredicateKind::cross_dot,
              PredicateKind::volume, PredicateKind::orient_edges})
            scale(k);
        break;
    case Bug::bound_pixel_edge:
        scale(PredicateKind::pixel_edge, kMutantAbufferBoundScale);
        break;
    case Bug::bound_facing:
        scale(PredicateKind::arrow);
        break;
    case Bug::bound_depth:
        scale(PredicateKind::hit_depth, kMutantAbufferBoundScale);
        break;
    default:
        break;
    }
    return p;
}

} // namespace vo::campaign
