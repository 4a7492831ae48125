// The oracle image: exact lists composited with the shared integrator. Built once
// lib/render/integrator.h is in the tree.
#if __has_include("render/integrator.h")
#include "fixtures.h"
#include "oracle/oracle_image.h"

#include <gtest/gtest.h>

using namespace vo;
using namespace vo::testing;

namespace {

TransferFunction constant_red(double tau) {
    return TransferFunction({{0, 1, 0, 0, tau}, {1, 1, 0, 0, tau}});
}

} // namespace

TEST(OracleImage, SingleTetIsOneMinusExpOfTheChordLength) {
    Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    m.add_cell(CellType::tetra, {0, 1, 2, 3});
    Topology topo(m);
    Oracle oracle(m, topo);
    Camera cam(perspective_view({0.2, 0.3, 4}, {0.25, 0.25, 0.2}, 9, 9, 20));
    PixelLists lists = oracle.trace(cam, 2);
    OracleImage img = oracle_image(lists, cam, constant_red(2.0));
    int covered = 0;
    for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 9; ++i) {
            auto segs = lists.pixel(i, j);
            const SegmentRGBA& p = img.at(i, j);
            if (segs.empty()) {
                EXPECT_EQ(p.a, 0.0);
                continue;
            }
            ++covered;
            double len = (segs[0].t_out - segs[0].t_in) * length(cam.pixel_ray(i, j).dir);
            EXPECT_NEAR(p.a, -std::expm1(-2.0 * len), 1e-14);
            EXPECT_NEAR(p.r, p.a, 1e-14); // colour 1 * opacity, premultiplied
            EXPECT_EQ(p.g, 0.0);
        }
    EXPECT_GT(covered, 5);
}

TEST(OracleImage, TwoCellsCompositeNearOverFar) {
    Mesh m = two_tets_sharing_face();
    Topology topo(m);
    Oracle oracle(m, topo);
    Camera cam(ortho_view({0.25, 0.25, 5}, {0.25, 0.25, 0}, 9, 9, 1.2, {0, 1, 0}));
    PixelLists lists = oracle.trace(cam, 1);
    TransferFunction tf({{0, 1, 0, 0, 0.5}, {2, 0, 0, 1, 3.0}});
    OracleImage img = oracle_image(lists, cam, tf);
    auto segs = lists.pixel(4, 4);
    ASSERT_EQ(segs.size(), 2u);
    Integrator exact;
    double dl = length(cam.pixel_ray(4, 4).dir);
    SegmentRGBA near = exact(tf, segs[0].s_in, segs[0].s_out, (segs[0].t_out - segs[0].t_in) * dl);
    SegmentRGBA far = exact(tf, segs[1].s_in, segs[1].s_out, (segs[1].t_out - segs[1].t_in) * dl);
    SegmentRGBA want = over(near, far);
    EXPECT_DOUBLE_EQ(img.at(4, 4).r, want.r);
    EXPECT_DOUBLE_EQ(img.at(4, 4).b, want.b);
    EXPECT_DOUBLE_EQ(img.at(4, 4).a, want.a);
    EXPECT_GT(want.b, 0.0);
}
#endif
