#include "core/check.h"
#include "sort/relation_graph.h"

namespace vo {

Relation RelationGraph::relation_before(int32_t c, int64_t pos) const {
    const auto cc = static_cast<std::size_t>(c);
    const auto nl = static_cast<int64_t>(topo_.link_count(cc));
    Relation r;
    r.front = c;
    if (pos - 1 < nl) {
        const CellLink& l = topo_.links_begin(cc)[pos - 1];
        r.kind = Relation::Kind::mpvo;
        r.behind = l.neighbour;
        r.tri = l.tri();
    } else {
        int64_t k = pn_.begin(cc) + (pos - 1 - nl);
        const PnEvidence& ev = pn_.evidence(k);
        r.kind = Relation::Kind::pn;
        r.behind = pn_.occluded(k);
        r.back_tri = ev.back_tri, r.front_tri = ev.front_tri, r.i = ev.i, r.j = ev.j;
    }
    return r;
}

DfsResult depth_first_order(const RelationGraph& g, const std::vector<uint8_t>& has_front,
                            std::size_t keep_broken, const std::vector<int32_t>* roots) {
    const std::size_t n = g.num_cells();
    DfsResult res;
    res.order.reserve(n);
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
            if (nb < 0) { // every cell behind it is out: emit it
                state[static_cast<std::size_t>(top.cell)] = done;
                res.order.push_back(top.cell);
                stack.pop_back();
                continue;
            }
            uint8_t s = state[static_cast<std::size_t>(nb)];
            if (s == fresh) {
                state[static_cast<std::size_t>(nb)] = open;
                stack.push_back({nb, 0});
            } else if (s == open) { // a visibility cycle closes here: ignore this relation
                if (res.broken.size() < keep_broken)
                    res.broken.push_back(g.relation_before(top.cell, top.pos));
                ++res.broken_count;
            }
        }
    };
    if (roots)
        for (int32_t r : *roots)
            if (state[static_cast<std::size_t>(r)] == fresh) ++res.sinks, visit(r);
    for (std::size_t c = 0; c < n; ++c)
        if (!has_front[c] && state[c] == fresh) ++res.sinks, visit(static_cast<int32_t>(c));
    for (std::size_t c = 0; c < n; ++c)
        if (state[c] == fresh) visit(static_cast<int32_t>(c));
    res.stack_bytes = stack.capacity() * sizeof(Frame) + state.capacity();
    VO_CHECK(res.order.size() == n);
    return res;
}

} // namespace vo
