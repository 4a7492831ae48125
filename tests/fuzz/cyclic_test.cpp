// Cyclic ground truth against the sorter: from the views a family lists as cyclic, SXMPVO
// (lib/sort/sxmpvo.h) must report a verified cycle; from the views listed as acyclic, none.
#include "families/cyclic.h"
#include "families/registry.h"
#include "family_cases.h"
#include "mesh/topology.h"
#include "mesh_checks.h"
#include "sort/sxmpvo.h"

#include <gtest/gtest.h>

using namespace vo;
using namespace vo::families;

namespace {

struct SortOutcome {
    bool cyclic = false, verified = false;
    std::vector<int32_t> cycle_cells; // of the first verified cycle
};

SortOutcome sort_from(const Topology& topo, const View& v) {
    SxmpvoSorter sorter(topo);
    SortResult r = sorter.sort(Camera(v), SortOptions{});
    validate_order(r.order, topo.num_cells());
    SortOutcome o;
    o.cyclic = r.cyclic();
    for (const Cycle& c : r.cycles)
        if (c.verified && !o.verified) o.verified = true, o.cycle_cells = c.cells;
    return o;
}

void expect_truth_holds(const std::map<std::string, std::string>& params, uint64_t seed,
                        bool ring_alone) {
    GeneratedCase g = generate_case("cyclic", params, seed);
    ASSERT_EQ(g.truth.kind, Acyclicity::cyclic);
    ASSERT_EQ(g.truth.cyclic_views.size(), 2u);
    EXPECT_EQ(g.truth.acyclic_views.size(), ring_alone ? 4u : 0u);
    Topology topo(g.mesh);
    for (const NamedView& v : g.truth.cyclic_views) {
        SortOutcome o = sort_from(topo, v.view);
        EXPECT_TRUE(o.cyclic) << v.name;
        EXPECT_TRUE(o.verified) << v.name;
    }
    for (const NamedView& v : g.truth.acyclic_views) EXPECT_FALSE(sort_from(topo, v.view).cyclic);
}

} // namespace

TEST(CyclicTruth, RingsOfSticksFromAboveAndBelow) {
    uint64_t seed = 1;
    for (const char* count : {"3", "4", "7", "12"})
        for (const char* cell : {"hex", "tet"}) {
            SCOPED_TRACE(std::string(count) + " " + cell);
            expect_truth_holds({{"count", count}, {"cell", cell}}, seed++, true);
        }
}

TEST(CyclicTruth, ExtremeStickSizes) {
    // The acyclic views' argument has the least margin with thick, wide sticks; the cyclic
    // views' resolution is finest with narrow tetrahedra.
    uint64_t seed = 11;
    for (const char* count : {"3", "12"})
        for (const char* size : {"0.05", "0.5"}) {
            SCOPED_TRACE(std::string(count) + " " + size);
            expect_truth_holds({{"count", count},
                                {"cell", "hex"},
                                {"thickness", "0.5"},
                                {"width", size == std::string("0.05") ? "0.125" : "0.5"}},
                               seed++, true);
        }
    expect_truth_holds({{"count", "3"}, {"cell", "tet"}, {"width", "0.125"}}, 3, true);
}

// The three-stick cycle: the sorter's witness is the ring itself.
TEST(CyclicTruth, TheWitnessIsTheRing) {
    GeneratedCase g = generate_case("cyclic", {{"cell", "hex"}}, 2);
    Topology topo(g.mesh);
    SortOutcome o = sort_from(topo, g.truth.cyclic_views[0].view);
    ASSERT_TRUE(o.verified);
    std::vector<int32_t> cells = o.cycle_cells;
    std::sort(cells.begin(), cells.end());
    EXPECT_EQ(cells, (std::vector<int32_t>{0, 1, 2}));
}

TEST(CyclicTruth, SticksFamilyCarriesTheSameTruth) {
    GeneratedCase g = generate_case("sticks", {{"count", "5"}}, 4);
    ASSERT_EQ(g.truth.kind, Acyclicity::cyclic);
    ASSERT_EQ(g.truth.cyclic_views.size(), 2u);
    Topology topo(g.mesh);
    EXPECT_TRUE(sort_from(topo, g.truth.cyclic_views[1].view).verified);
    // thickness 1 is beyond the acyclic views' argument: none are listed.
    EXPECT_TRUE(generate_case("sticks", {{"thickness", "1"}}, 4).truth.acyclic_views.empty());
}

// Whether (x, y) lies strictly inside the horizontal footprint of stick c: the bottom quad of a
// hexahedron (its top is the bottom moved straight up), or the triangle of a tetrahedron's start
// edge and the point of its vertical end edge.
bool strictly_inside_footprint(const Mesh& m, std::size_t c, double x, double y) {
    auto ids = m.cell(c);
    std::vector<Vec2> poly;
    for (int k = 0; k < (ids.size() == 8 ? 4 : 3); ++k)
        poly.push_back({m.points[ids[k]].x, m.points[ids[k]].y});
    ExactContext ctx;
    int sign = 0;
    for (std::size_t k = 0; k < poly.size(); ++k) {
        int s = to_int(orient2d(poly[k], poly[(k + 1) % poly.size()], {x, y}, ctx));
        if (s == 0 || (sign != 0 && s != sign)) return false;
        sign = s;
    }
    return true;
}

TEST(CyclicTruth, CrossingDiscLiesInBothFootprints) {
    // Every point within the crossing radius of a corner lies strictly inside both sticks'
    // footprints, so its vertical line meets both interiors.
    for (bool hex : {true, false})
        for (double width : {0.125, 0.5}) {
            SticksParams p;
            p.hex = hex, p.count = 5, p.seed = 9, p.thickness = 0.5, p.width = width;
            Mesh m = make_sticks(p);
            const double r = sticks_crossing_radius(p);
            for (const StickCrossing& x : sticks_crossings(p))
                for (int k = 0; k < 16; ++k) {
                    double a = 2 * 3.14159265358979 * k / 16;
                    double px = x.upper.x + r * std::cos(a), py = x.upper.y + r * std::sin(a);
                    EXPECT_TRUE(strictly_inside_footprint(m, x.upper_cell, px, py)) << hex << k;
                    EXPECT_TRUE(strictly_inside_footprint(m, x.lower_cell, px, py)) << hex << k;
                }
        }
}

#ifdef VISORDER_HAVE_TETGEN
// A cycle hidden in one connected conforming mesh: the filler shares the sticks' faces.
TEST(CyclicTruth, EmbeddedCycleInsideAConnectedMesh) {
    for (const char* count : {"3", "5"}) {
        GeneratedCase g = generate_case("cyclic", {{"variant", "embedded"}, {"count", count}}, 6);
        TopologyReport r = test::check_family_topology(g.mesh);
        EXPECT_EQ(r.components, 1);
        const int n = std::stoi(count);
        // The sticks are the last cells, each with four interior faces.
        Topology topo(g.mesh);
        for (std::size_t c = g.mesh.num_cells() - n; c < g.mesh.num_cells(); ++c)
            EXPECT_EQ(topo.link_count(c), 4u);
        expect_truth_holds({{"variant", "embedded"}, {"count", count}}, 6, false);
    }
}
#endif
