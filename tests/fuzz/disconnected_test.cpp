// The `disconnected` family: components at very different scales, touching without sharing a
// face.
#include "core/error.h"
#include "families/disconnected.h"
#include "families/registry.h"
#include "family_cases.h"
#include "predicates/predicates.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <set>

using namespace vo;
using namespace vo::families;

namespace {

int shared_ids(const Mesh& m, std::size_t a, std::size_t b) {
    int n = 0;
    for (int32_t i : m.cell(a))
        for (int32_t j : m.cell(b)) n += i == j;
    return n;
}

int coincident_points(const Mesh& m, std::size_t a, std::size_t b) {
    int n = 0;
    for (int32_t i : m.cell(a))
        for (int32_t j : m.cell(b)) n += i != j && m.points[i] == m.points[j];
    return n;
}

// Vertices of cell b exactly in the plane of some face of cell a.
int on_face_planes(const Mesh& m, std::size_t a, std::size_t b) {
    ExactContext ctx;
    auto ia = m.cell(a);
    int n = 0;
    for (int32_t v : m.cell(b)) {
        const CellFaceTable& t = face_table(CellType::tetra);
        bool on = false;
        for (int f = 0; f < 4; ++f)
            on = on || orient3d(m.points[ia[t.face[f][0]]], m.points[ia[t.face[f][1]]],
                                m.points[ia[t.face[f][2]]], m.points[v], ctx) == Sign::zero;
        n += on;
    }
    return n;
}

bool common_edge_midpoint(const Mesh& m, std::size_t a, std::size_t b) {
    auto ia = m.cell(a), ib = m.cell(b);
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            for (int k = 0; k < 4; ++k)
                for (int l = k + 1; l < 4; ++l)
                    if (m.points[ia[i]] + m.points[ia[j]] == m.points[ib[k]] + m.points[ib[l]])
                        return true;
    return false;
}

} // namespace

TEST(Disconnected, EveryKindOfComponentAppears) {
    std::set<std::string> kinds;
    for (uint64_t seed = 1; seed <= 12; ++seed) {
        DisconnectedParams p;
        p.slots = 3, p.seed = seed;
        std::vector<DisconnectedItem> items;
        make_disconnected(p, default_limits(), &items);
        for (const DisconnectedItem& it : items) kinds.insert(it.kind);
    }
    const std::set<std::string> all = {"tet",
                                       "cluster",
                                       "hexahedron",
                                       "wedge",
                                       "pyramid",
                                       "sphere",
                                       "touch-vertex-shared",
                                       "touch-vertex-coincident",
                                       "touch-edge-shared",
                                       "touch-edge-coincident",
                                       "touch-vertex-in-face",
                                       "touch-edge-in-face",
                                       "touch-edges-crossing"};
    EXPECT_EQ(kinds, all);
}

TEST(Disconnected, TouchingPairsMeetWithoutSharingAFace) {
    int pairs = 0;
    for (uint64_t seed = 1; seed <= 8; ++seed) {
        DisconnectedParams p;
        p.slots = 3, p.spheres = 0, p.seed = seed;
        std::vector<DisconnectedItem> items;
        Mesh m = make_disconnected(p, default_limits(), &items);
        Topology topo(m);
        for (const DisconnectedItem& it : items) {
            if (it.kind.rfind("touch-", 0) != 0) continue;
            ASSERT_EQ(it.cells, 2);
            ++pairs;
            const std::size_t a = static_cast<std::size_t>(it.first_cell), b = a + 1;
            EXPECT_NE(topo.component(a), topo.component(b)) << it.kind; // no shared face
            EXPECT_EQ(topo.link_count(a), 0u);
            int ids = shared_ids(m, a, b), same = coincident_points(m, a, b);
            if (it.kind == "touch-vertex-shared")
                EXPECT_EQ(ids, 1);
            else if (it.kind == "touch-edge-shared")
                EXPECT_EQ(ids, 2);
            else
                EXPECT_EQ(ids, 0) << it.kind;
            if (it.kind == "touch-vertex-coincident")
                EXPECT_EQ(same, 1);
            else if (it.kind == "touch-edge-coincident")
                EXPECT_EQ(same, 2);
            else
                EXPECT_EQ(same, 0) << it.kind;
            if (it.kind == "touch-edges-crossing") {
                // An edge of each whose midpoints are the same point: they cross there.
                EXPECT_EQ(on_face_planes(m, a, b), 0);
                EXPECT_TRUE(common_edge_midpoint(m, a, b));
                continue;
            }
            // The contact: B's contact vertices lie exactly in the plane of a face of A.
            int expected = it.kind.find("edge") != std::string::npos ? 2 : 1;
            EXPECT_EQ(on_face_planes(m, a, b), expected) << it.kind;
        }
    }
    EXPECT_GT(pairs, 10);
}

TEST(Disconnected, ScalesSpanSixOrdersOfMagnitude) {
    DisconnectedParams p;
    p.slots = 4, p.spheres = 0, p.seed = 3;
    std::vector<DisconnectedItem> items;
    Mesh m = make_disconnected(p, default_limits(), &items);
    double lo = 1e300, hi = 0;
    for (const DisconnectedItem& it : items) {
        Vec3 e = it.slot.extent();
        lo = std::min({lo, e.x, e.y, e.z}), hi = std::max({hi, e.x, e.y, e.z});
        // The component stays inside its slot.
        for (int64_t c = it.first_cell; c < it.first_cell + it.cells; ++c)
            for (int32_t id : m.cell(static_cast<std::size_t>(c))) {
                const Vec3& q = m.points[id];
                for (int a = 0; a < 3; ++a) {
                    EXPECT_GT(q[a], it.slot.lo[a]);
                    EXPECT_LT(q[a], it.slot.hi[a]);
                }
            }
    }
    EXPECT_LE(lo, 0x1.0p-8);
    EXPECT_GE(hi, 0x1.0p8);
    TopologyReport r = test::check_family_topology(m);
    EXPECT_GE(r.components, static_cast<int64_t>(items.size()));
}

TEST(Disconnected, SpheresAndTruth) {
    for (int spheres : {0, 3}) {
        DisconnectedParams p;
        p.slots = 3, p.spheres = spheres, p.min_scale = 0.5, p.max_scale = 4, p.seed = 2;
        std::vector<DisconnectedItem> items;
        make_disconnected(p, default_limits(), &items);
        int n = 0;
        for (const DisconnectedItem& it : items) n += it.kind == "sphere";
        EXPECT_EQ(n, spheres);
        GroundTruth t =
            generate_case("disconnected", {{"slots", "3"}, {"spheres", std::to_string(spheres)}}, 2)
                .truth;
        EXPECT_EQ(t.kind, spheres == 0 ? Acyclicity::acyclic : Acyclicity::unknown);
    }
    EXPECT_THROW(generate("disconnected", {{"slots", "1"}, {"spheres", "2"}}, 1), UsageError);
}
