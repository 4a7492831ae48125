#pragma once
// The sorter interface (ARCHITECTURE.md): every sorter takes a Topology (view-independent,
// built once) and a view, and returns a back-to-front order of all cells with its statistics,
// the visibility cycles it found (each with evidence) and where it broke them.
#include "mesh/order_unit.h"
#include "mesh/topology.h"
#include "predicates/predicates.h"
#include "raster/abuffer.h"
#include "view/view.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vo {

struct SortOptions {
    unsigned threads = 1;
    Arith arith = Arith::exact; // float_only: the same code without exact fallbacks
    bool force_abuffer = false; // run Phase III even when MPVO alone is exact (convex meshes)
    int tile = 64;              // A-buffer tile side in pixels (a power of two in [8, 256])
    bool find_cycles = true;    // strongly connected components and witnesses on a cycle
    int max_cycles = 16;        // witness cycles reported (components beyond are counted)
    // Cyclic views (sxmpvo): an order by strongly connected components, back to front, with the
    // cyclic components as units to composite exactly (SortResult::units).
    bool resolve = false;
    FilterPolicy filters; // audit and bound scales of every predicate context (context.h)
};

// An order grouped by components (relation_graph.h condensation_order).
struct Condensation {
    std::vector<int32_t> order;
    std::vector<OrderUnit> units;
};

// One relation behind < front (front occludes behind) with its evidence.
struct Relation {
    enum class Kind : uint8_t { mpvo, pn };
    Kind kind = Kind::mpvo;
    int32_t behind = -1, front = -1;
    int32_t tri = -1;       // mpvo: the interior triangle crossed
    int32_t back_tri = -1;  // pn: the front cell's back-facing exterior triangle
    int32_t front_tri = -1; // pn: the behind cell's front-facing exterior triangle
    int32_t i = -1, j = -1; // pn: the pixel whose ray crosses the ray-gap
};

struct Cycle {
    std::vector<int32_t> cells;  // c0 < c1 < ... < c_{k-1} < c0 (each behind the next)
    std::vector<Relation> steps; // steps[k]: cells[k] < cells[k+1 mod size]
    int64_t component_size = 0;  // cells in its strongly connected component
    bool verified = false;       // every step re-checked with exact predicates
};

struct PhaseTimes {
    double arrows = 0, exterior = 0, abuffer = 0, dfs = 0, cycles = 0;
    double total() const { return arrows + exterior + abuffer + dfs + cycles; }
};

struct SortStats {
    int64_t n = 0;  // cells
    int64_t b = 0;  // exterior triangles scanned (not edge-on)
    int64_t a = 0;  // pixels scanned over all exterior faces (fragments)
    int64_t wh = 0; // pixels of the A-buffer rectangle (w * h of the covered part)
    int64_t tiles = 0;
    int64_t pn_relations = 0; // after removing duplicates
    int64_t pn_pairs = 0;     // before
    int64_t head_insertions = 0;
    int64_t arrows = 0; // interior triangles with an arrow
    int64_t sinks = 0;
    int64_t cyclic_components = 0;
    int64_t broken_relations = 0; // back edges ignored to complete the order
    bool abuffer_skipped = false; // convex connected mesh: MPVO alone is exact
    PixStats pix;
    ExactStats exact;
    PhaseTimes times;
    std::size_t peak_bytes = 0; // the sorter's own data at its largest
};

struct SortResult {
    std::vector<int32_t> order; // cell indices, back to front (first composited first)
    SortStats stats;
    std::vector<Cycle> cycles;    // witness cycles (up to SortOptions::max_cycles)
    std::vector<Relation> broken; // relations ignored to complete the order (first few)
    // With SortOptions::resolve on a cyclic view: the order is by components and these are its
    // cyclic ones (empty otherwise).
    std::vector<OrderUnit> units;
    bool cyclic() const { return stats.cyclic_components > 0 || stats.broken_relations > 0; }
};

class Sorter {
  public:
    virtual ~Sorter() = default;
    virtual std::string name() const = 0;
    // What the order guarantees, in one sentence (for reports and --help).
    virtual std::string guarantee() const = 0;
    virtual SortResult sort(const Camera& cam, const SortOptions& opt) const = 0;
};

// "sxmpvo", "mpvo", "mpvonc", "centroid", "centroid-vtk", "power" (sorter_names()).
std::unique_ptr<Sorter> make_sorter(const std::string& name, const Topology& topo,
                                    unsigned threads = 1);
std::vector<std::string> sorter_names();

// Checks that `order` is a permutation of 0..n-1 (VO_CHECK).
void validate_order(const std::vector<int32_t>& order, std::size_t n);

} // namespace vo
