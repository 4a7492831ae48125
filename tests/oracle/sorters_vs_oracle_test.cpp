// Issue "renderer / oracle", what must hold: on every mesh family and spx, over seeded random
// views (perspective and orthographic, eye inside and outside), SXMPVO orders have zero
// violations against the oracle and render the oracle's image (bit for bit: convex cells), or
// the view is cyclic and reported with verified cycles; a centroid sort has violations on the
// helix and the slabs that verification reports.
#include "families/helix.h"
#include "families/slabs.h"
#include "families/spheres.h"
#include "families/sticks.h"
#include "mesh/io/mesh_io.h"
#include "oracle/verification.h"
#include "sort/sxmpvo.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <random>

using namespace vo;

namespace {

struct Scene {
    std::string name;
    Mesh mesh;
};

std::vector<Scene> scenes() {
    std::vector<Scene> s;
    families::SlabsParams sp;
    sp.nx = 4, sp.ny = 5, sp.nz = 9, sp.gaps = 3, sp.rx = 20, sp.ry = 35, sp.jitter = 0.05;
    s.push_back({"slabs", families::make_slabs(sp)});
    families::HelixParams hp;
    hp.cells = 3000;
    s.push_back({"helix", families::make_helix(hp)});
    families::SpheresParams zp;
    s.push_back({"spheres", families::make_spheres(zp)});
    families::SticksParams kp;
    s.push_back({"sticks", families::make_sticks(kp)});
    std::string spx = std::string(VISORDER_SHARED_DATA) + "/spx.inp";
    if (std::filesystem::exists(spx)) s.push_back({"spx", read_mesh(spx)});
    return s;
}

TransferFunction tf_for(const Mesh& m) {
    double lo = 0, hi = 1;
    if (!m.point_scalars.empty()) {
        auto [a, b] = std::minmax_element(m.point_scalars.begin(), m.point_scalars.end());
        lo = *a, hi = *b > *a ? *b : *a + 1;
    }
    return default_tf(lo, hi, 4.0 / m.bounds().diagonal());
}

View random_view(const Bounds3& b, std::mt19937_64& rng, int trial) {
    std::uniform_real_distribution<double> U(-1, 1), P(0, 1);
    Vec3 dir = normalize(Vec3{U(rng), U(rng), U(rng)});
    Projection proj = trial % 3 == 1 ? Projection::orthographic : Projection::perspective;
    View v = framed_view(b, dir, 40, 32, proj);
    if (trial % 3 == 2) { // eye inside the bounding box (perhaps inside a cell, or in a gap)
        v.eye = b.lo + Vec3{P(rng) * b.extent().x, P(rng) * b.extent().y, P(rng) * b.extent().z};
        v.target = v.eye + dir;
        v.fovy_deg = 70;
    }
    return v;
}

} // namespace

TEST(SortersVsOracle, SxmpvoIsImageSpaceCorrectOnEveryFamilyAndSpx) {
    std::mt19937_64 rng(20261214);
    for (const Scene& sc : scenes()) {
        Topology topo(sc.mesh);
        SxmpvoSorter sorter(topo);
        Oracle oracle(sc.mesh, topo);
        Renderer renderer(topo);
        TransferFunction tf = tf_for(sc.mesh);
        int64_t covered = 0, cyclic = 0;
        for (int trial = 0; trial < 6; ++trial) {
            Camera cam(random_view(sc.mesh.bounds(), rng, trial));
            SortResult r = sorter.sort(cam, {});
            if (r.cyclic()) {
                ++cyclic;
                for (const Cycle& c : r.cycles) EXPECT_TRUE(c.verified) << sc.name;
                continue;
            }
            VerifyResult v = verify_order(oracle, renderer, cam, r.order, tf, {});
            EXPECT_EQ(v.order.violating_pixels, 0) << sc.name << " trial " << trial;
            EXPECT_EQ(v.image.differing, 0)
                << sc.name << " trial " << trial << " max " << v.image.max_abs;
            covered += v.order.covered_pixels;
        }
        EXPECT_GT(covered, 400) << sc.name;
        if (sc.name != "sticks") {
            EXPECT_EQ(cyclic, 0) << sc.name;
        }
    }
}

// The centroid sort is wrong on the helix and the slabs, and verification says so.
TEST(SortersVsOracle, CentroidViolationsAreReported) {
    for (const Scene& sc : scenes()) {
        if (sc.name != "helix" && sc.name != "slabs") continue;
        Topology topo(sc.mesh);
        auto centroid = make_sorter("centroid", topo);
        Oracle oracle(sc.mesh, topo);
        Renderer renderer(topo);
        int64_t violations = 0;
        for (Vec3 dir : sphere_directions(4)) {
            Camera cam(framed_view(sc.mesh.bounds(), dir, 48, 40, Projection::perspective));
            VerifyOptions opt;
            opt.images = false;
            VerifyResult v = verify_order(oracle, renderer, cam, centroid->sort(cam, {}).order,
                                          tf_for(sc.mesh), opt);
            violations += v.order.violating_pixels;
            if (v.order.violating_pixels > 0) {
                EXPECT_FALSE(v.order.first.empty());
            }
        }
        EXPECT_GT(violations, 0) << sc.name;
    }
}
