// The oracle image: exact lists composited with the shared integrator, and against the software
// renderer given an order consistent with the lists.
#include "fixtures.h"
#include "oracle/oracle_image.h"
#include "oracle/verify.h"
#include "render/renderer.h"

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
    Image img = oracle_image(lists, cam, constant_red(2.0));
    img.validate();
    int covered = 0;
    for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 9; ++i) {
            auto segs = lists.pixel(i, j);
            const float* p = img.at(i, j);
            if (segs.empty()) {
                EXPECT_EQ(p[3], 0.0f);
                continue;
            }
            ++covered;
            double len = (segs[0].t_out - segs[0].t_in) * length(cam.pixel_ray(i, j).dir);
            EXPECT_FLOAT_EQ(p[3], static_cast<float>(-std::expm1(-2.0 * len)));
            EXPECT_FLOAT_EQ(p[0], p[3]); // colour 1 * opacity, premultiplied
            EXPECT_EQ(p[1], 0.0f);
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
    Image img = oracle_image(lists, cam, tf);
    auto segs = lists.pixel(4, 4);
    ASSERT_EQ(segs.size(), 2u);
    Integrator exact;
    double dl = length(cam.pixel_ray(4, 4).dir);
    SegmentRGBA near = exact(tf, segs[0].s_in, segs[0].s_out, (segs[0].t_out - segs[0].t_in) * dl);
    SegmentRGBA far = exact(tf, segs[1].s_in, segs[1].s_out, (segs[1].t_out - segs[1].t_in) * dl);
    SegmentRGBA want = over(near, far);
    EXPECT_EQ(img.at(4, 4)[0], static_cast<float>(want.r));
    EXPECT_EQ(img.at(4, 4)[2], static_cast<float>(want.b));
    EXPECT_EQ(img.at(4, 4)[3], static_cast<float>(want.a));
    EXPECT_GT(want.b, 0.0);
}

TEST(OracleImage, ConstantFieldUsesTheRenderersConstant) {
    Mesh m = two_tets_sharing_face();
    m.point_scalars.clear();
    Topology topo(m);
    Oracle oracle(m, topo);
    Camera cam(ortho_view({0.25, 0.25, 5}, {0.25, 0.25, 0}, 5, 5, 1.2, {0, 1, 0}));
    PixelLists lists = oracle.trace(cam, 1);
    EXPECT_TRUE(lists.constant_field);
    TransferFunction tf({{0, 0, 0, 0, 0}, {2, 0, 1, 0, 4}}); // tau(1) = 2, green at s = 1
    Image img = oracle_image(lists, cam, tf);
    double len = (lists.pixel(2, 2).back().t_out - lists.pixel(2, 2).front().t_in) *
                 length(cam.pixel_ray(2, 2).dir);
    EXPECT_NEAR(img.at(2, 2)[3], -std::expm1(-2.0 * len), 1e-6);
    EXPECT_GT(img.at(2, 2)[1], 0.0f);
}

// With an order consistent with the exact lists, the renderer (same coverage rule, same hit
// evaluation, same integrator) composites the same segments: the images are bit-identical.
TEST(OracleImage, RendererWithAnOrderFromTheListsIsBitIdentical) {
    std::mt19937_64 rng(31);
    for (int k = 0; k < 4; ++k) {
        Mesh m = tet_grid(3, 2, 2, 0.25, 40 + static_cast<uint64_t>(k));
        Topology topo(m);
        Oracle oracle(m, topo);
        Bounds3 box = m.bounds();
        Vec3 dir = normalize(Vec3{0.3 + 0.2 * k, -0.7, 0.5 - 0.3 * k});
        Camera cam(k % 2 ? ortho_view(box.center() + 8.0 * dir, box.center(), 24, 20, 4.5)
                         : perspective_view(box.center() + 8.0 * dir, box.center(), 24, 20, 35));
        PixelLists lists = oracle.trace(cam, 2);
        std::vector<int32_t> order = order_from_lists(lists, m.num_cells());
        ASSERT_EQ(order.size(), m.num_cells());
        EXPECT_TRUE(check_order(lists, order, m.num_cells()).ok());
        TransferFunction tf(
            {{0, 0.2, 0.1, 0.9, 0.3}, {6, 0.9, 0.4, 0.1, 1.5}, {12, 0.1, 0.9, 0.3, 0.2}});
        Image want = oracle_image(lists, cam, tf);
        Renderer renderer(topo);
        RenderOptions opt;
        Image got = renderer.render(cam, tf, &order, opt);
        ImageError e = compare_images(want, got);
        EXPECT_EQ(e.differing, 0) << "view " << k << ": max " << e.max_abs << " at " << e.first_i
                                  << "," << e.first_j;
        EXPECT_GT(lists.segments.size(), 100u);
    }
}
