// Every family through Topology (lib/mesh/topology.h): it must build, validate, and agree with
// the counts the families derive and the test's own face matching (mesh_checks.h).
#include "families/helix.h"
#include "families/registry.h"
#include "families/slabs.h"
#include "families/spheres.h"
#include "families/sticks.h"
#include "mesh/topology.h"
#include "mesh_checks.h"

#include <gtest/gtest.h>

using namespace vo;
using namespace vo::families;

namespace {

// Builds and validates the topology and checks it against analyse_faces; returns the report.
TopologyReport check_topology(const Mesh& m) {
    Topology t(m);
    t.validate();
    const TopologyReport& r = t.report();
    std::vector<int8_t> signs;
    test::count_orientations(m, &signs);
    test::FaceReport f = test::analyse_faces(m, &signs);
    EXPECT_EQ(r.cells, static_cast<int64_t>(m.num_cells()));
    EXPECT_EQ(r.degenerate, 0);
    EXPECT_EQ(r.nonconvex_cells, 0);
    EXPECT_EQ(r.zero_area_tris, 0);
    EXPECT_EQ(r.faces, f.faces);
    EXPECT_EQ(r.exterior_faces, f.exterior_faces);
    EXPECT_EQ(r.interior_faces, f.interior_faces);
    EXPECT_EQ(r.exterior_tris, f.exterior_tris);
    EXPECT_EQ(r.components, f.components);
    return r;
}

} // namespace

TEST(TopologyOfFamilies, SlabsMatchTheDerivedCounts) {
    for (int gaps : {0, 1, 4}) {
        SlabsParams p;
        p.nx = 4, p.ny = 3, p.nz = 6, p.gaps = gaps, p.seed = 2;
        TopologyReport r = check_topology(make_slabs(p));
        EXPECT_EQ(r.exterior_tris, slabs_exterior_triangles(p));
        EXPECT_EQ(r.components, gaps + 1);
        EXPECT_EQ(r.reoriented, 0);
        EXPECT_EQ(r.convex, gaps == 0); // one box is convex
    }
}

TEST(TopologyOfFamilies, JitteredRotatedSlabsWithTinyGaps) {
    SlabsParams p;
    p.nx = 5, p.ny = 4, p.nz = 8, p.gaps = 3, p.gap_width = 1e-7, p.jitter = 0.09;
    p.rx = 17, p.ry = -40, p.rz = 123, p.seed = 8;
    TopologyReport r = check_topology(make_slabs(p));
    EXPECT_EQ(r.exterior_tris, slabs_exterior_triangles(p));
    EXPECT_EQ(r.components, 4);
    EXPECT_FALSE(r.convex);
}

TEST(TopologyOfFamilies, HelixHasTwoNonconvexComponents) {
    HelixParams p;
    p.ring = 3, p.segments = 10, p.turns = 2.5, p.seed = 1;
    TopologyReport r = check_topology(make_helix(p));
    EXPECT_EQ(r.exterior_tris, helix_exterior_triangles(helix_layout(p)));
    EXPECT_EQ(r.components, 2);
    EXPECT_EQ(r.reoriented, 0);
    EXPECT_FALSE(r.convex);
}

TEST(TopologyOfFamilies, SticksAreSeparateCells) {
    for (bool hex : {true, false}) {
        SticksParams p;
        p.count = 5, p.hex = hex;
        TopologyReport r = check_topology(make_sticks(p));
        EXPECT_EQ(r.components, 5);
        EXPECT_EQ(r.interior_faces, 0);
        EXPECT_EQ(r.exterior_tris, 5 * (hex ? 12 : 4));
        EXPECT_EQ(r.reoriented, 0);
        EXPECT_FALSE(r.convex);
    }
}

TEST(TopologyOfFamilies, SpheresCountsAndInvertedCells) {
    SpheresParams p;
    TopologyReport r = check_topology(make_spheres(p));
    EXPECT_EQ(r.exterior_faces, spheres_exterior_faces(p));
    EXPECT_EQ(r.components, 6);
    EXPECT_EQ(r.reoriented, 0);
    p.count = 2, p.inverted = SpheresParams::Inverted::alternate;
    Mesh m = make_spheres(p);
    r = check_topology(m);
    EXPECT_EQ(r.reoriented, static_cast<int64_t>(m.num_cells()) / 2);
    p.inverted = SpheresParams::Inverted::all;
    m = make_spheres(p);
    EXPECT_EQ(check_topology(m).reoriented, static_cast<int64_t>(m.num_cells()));
}

TEST(TopologyOfFamilies, OneSphereIsConvex) {
    // The outer shell of a lat-long ball is a convex polyhedron; Topology decides it exactly.
    for (int layers : {0, 5}) {
        SpheresParams p;
        p.count = 1, p.layers = layers;
        TopologyReport r = check_topology(make_spheres(p));
        EXPECT_EQ(r.components, 1);
        EXPECT_TRUE(r.convex) << layers;
    }
}

TEST(TopologyOfFamilies, EveryFamilyWithDefaults) {
    for (const std::string& name : family_names()) {
        SCOPED_TRACE(name);
        check_topology(families::generate(name, {}, 3));
    }
}
