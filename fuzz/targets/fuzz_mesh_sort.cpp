// libFuzzer target: the view-dependent pipeline on small meshes decoded from the input bytes
// (mesh_decoder.h): Topology (an InputError is a valid outcome), then SxmpvoSorter for one
// small view, then the invariants: Topology::validate, validate_order, every reported cycle
// verified and well formed, cycle statistics consistent; optionally one baseline sorter too
// (a permutation of all cells). Seeds: fuzz/corpus/fuzz_mesh_sort
// (made by fuzz/corpus/make_seeds.py).
#include "core/error.h"
#include "fuzz_common.h"
#include "mesh_decoder.h"
#include "sort/sxmpvo.h"

#include <algorithm>
#include <optional>

namespace vo::fuzz {
namespace {

void check_cycle(const Cycle& c) {
    check(c.verified, "a reported cycle does not verify");
    check(c.cells.size() >= 1 && c.cells.size() == c.steps.size(), "cycle: cells and steps differ");
    for (std::size_t k = 0; k < c.cells.size(); ++k) {
        const Relation& r = c.steps[k];
        check(r.behind == c.cells[k] && r.front == c.cells[(k + 1) % c.cells.size()],
              "cycle: a step does not join consecutive cells");
    }
    check(c.component_size >= static_cast<int64_t>(c.cells.size()), "cycle: component too small");
}

void check_sort_result(const Topology& topo, const SortResult& r, const SortOptions& opt) {
    validate_order(r.order, topo.num_cells());
    const SortStats& st = r.stats;
    check(st.n == static_cast<int64_t>(topo.num_cells()), "stats.n differs from the cell count");
    if (st.broken_relations == 0) {
        check(r.cycles.empty() && st.cyclic_components == 0, "cycles without broken relations");
        return;
    }
    check(st.cyclic_components > 0, "broken relations but no cyclic component");
    const auto expected = std::min<int64_t>(st.cyclic_components, opt.max_cycles);
    check(static_cast<int64_t>(r.cycles.size()) == expected, "cycle count",
          std::to_string(r.cycles.size()) + " reported, " + std::to_string(expected) + " expected");
    for (const Cycle& c : r.cycles) check_cycle(c);
}

// HOOK: the oracle check. Once oracle/ can be linked into the fuzz build, compare the order
// with the Embree + CGAL oracle here (`verify` of SPEC §5): for an acyclic result, no pixel may
// see a cell composited after a cell in front of it; for a cyclic one, every broken relation
// must be one of the reported cycles' relations. Until then it checks nothing.
void verify_with_oracle(const Topology& /*topo*/, const Camera& /*cam*/,
                        const SortResult& /*result*/) {}

void run_case(const DecodedCase& dc) {
    std::optional<Topology> topo;
    try {
        topo.emplace(dc.mesh);
    } catch (const InputError& e) {
        check_input_error(e); // a mesh the algorithm cannot take: a valid outcome
        return;
    }
    topo->validate();
    std::optional<Camera> cam;
    try {
        cam.emplace(dc.view, "fuzz view");
    } catch (const InputError& e) {
        check_input_error(e); // up parallel to the view direction, eye == target ...
        return;
    }
    SxmpvoSorter sorter(*topo, dc.use_abuffer);
    SortResult r = sorter.sort(*cam, dc.options);
    check_sort_result(*topo, r, dc.options);
    verify_with_oracle(*topo, *cam, r);
    if (!dc.baseline.empty()) {
        // The baselines promise a permutation of all cells (sort/baselines.h), nothing more.
        const SortResult b = make_sorter(dc.baseline, *topo)->sort(*cam, dc.options);
        validate_order(b.order, topo->num_cells());
        check(b.stats.n == static_cast<int64_t>(topo->num_cells()), "baseline: stats.n",
              dc.baseline);
    }
}

} // namespace
} // namespace vo::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    vo::fuzz::ByteReader in(data, size);
    vo::fuzz::DecodedCase dc = vo::fuzz::decode_case(in);
    dc.mesh.validate();
    vo::fuzz::run_case(dc);
    return 0;
}
