#include "common/brute_force.h"
#include "common/test_meshes.h"
#include "raster/ray_hit.h"
#include "render/renderer.h"
#include "sort/sxmpvo.h"

#include <algorithm>
#include <gtest/gtest.h>

using namespace vo;

namespace {

TransferFunction test_tf() {
    return TransferFunction(
        {{0.0, 0.1, 0.3, 0.9, 0.4}, {0.5, 0.9, 0.8, 0.2, 2.0}, {1.0, 0.9, 0.1, 0.3, 0.8}});
}

void add_scalar(Mesh& m) {
    m.point_scalars.clear();
    for (const Vec3& p : m.points)
        m.point_scalars.push_back(0.5 + 0.4 * std::sin(1.3 * p.x + 0.7 * p.y - 0.9 * p.z));
}

// Reference image: per pixel, the cells met (double clipping, convex cells), sorted by depth,
// their entry/exit scalars by the shared ray_triangle_hit on canonical vertex order, composited
// back to front with the exact integrator.
Image reference(const Topology& topo, const Camera& cam, const TransferFunction& tf) {
    Image img(cam.width(), cam.height());
    std::vector<std::array<int32_t, 3>> tris;
    const Mesh& m = topo.mesh();
    auto hit = [&](const Ray& r, std::array<int32_t, 3> t) {
        std::sort(t.begin(), t.end());
        auto P = [&](int32_t v) { return m.points[static_cast<std::size_t>(v)]; };
        auto S = [&](int32_t v) { return m.point_scalars[static_cast<std::size_t>(v)]; };
        return ray_triangle_hit(r, P(t[0]), P(t[1]), P(t[2]), S(t[0]), S(t[1]), S(t[2]));
    };
    for (int j = 0; j < cam.height(); ++j)
        for (int i = 0; i < cam.width(); ++i) {
            Ray r = cam.pixel_ray(i, j);
            struct Seg {
                double t0, t1, s0, s1;
            };
            std::vector<Seg> segs;
            for (std::size_t c = 0; c < topo.num_cells(); ++c) {
                double t0, t1;
                bool sure;
                int in, out;
                if (!test::clip_cell(topo, c, r, cam.perspective(), tris, t0, t1, sure, &in, &out))
                    continue;
                if (out < 0) continue;
                RayHit b = hit(r, tris[static_cast<std::size_t>(out)]);
                if (in < 0) { // the eye's cell: the whole line's entry lies behind the eye
                    double u0, u1;
                    test::clip_cell(topo, c, r, false, tris, u0, u1, sure, &in, &out);
                    RayHit a = hit(r, tris[static_cast<std::size_t>(in)]);
                    segs.push_back({0.0, b.t, eye_scalar(a.t, a.s, b.t, b.s), b.s});
                    continue;
                }
                RayHit a = hit(r, tris[static_cast<std::size_t>(in)]);
                segs.push_back({a.t, b.t, a.s, b.s});
            }
            std::sort(segs.begin(), segs.end(),
                      [](const Seg& x, const Seg& y) { return x.t0 > y.t0; });
            SegmentRGBA acc;
            for (const Seg& s : segs)
                acc = over(integrate_segment(tf, s.s0, s.s1, (s.t1 - s.t0) * length(r.dir)), acc);
            float* px = img.at(i, j);
            px[0] = float(acc.r), px[1] = float(acc.g), px[2] = float(acc.b), px[3] = float(acc.a);
        }
    return img;
}

View view_of(const Mesh& m, Vec3 dir, Projection p, int n = 40) {
    return framed_view(m.bounds(), dir, n, n, p);
}

} // namespace

// In SXMPVO order the rendered image equals the per-pixel reference up to float rounding,
// for perspective and orthographic views of a convex grid and of disjoint slabs.
TEST(Renderer, MatchesPerPixelReferenceInACorrectOrder) {
    Mesh grid = test::tet_grid(3, 3, 2, 1.0),
         slabs = test::tet_grid(3, 3, 4, 1.0, {0, 0, 0}, nullptr, [](int, int, int k) {
             return Vec3{0, 0, 0.4 * (k / 2)};
         });
    TransferFunction tf = test_tf();
    for (Mesh* m : {&grid, &slabs}) {
        add_scalar(*m);
        Topology topo(*m);
        SxmpvoSorter sorter(topo);
        Renderer renderer(topo);
        for (Projection p : {Projection::perspective, Projection::orthographic}) {
            for (Vec3 dir : {Vec3{0.3, 0.4, -0.85}, Vec3{-0.6, 0.2, 0.7}}) {
                Camera cam(view_of(*m, dir, p));
                SortResult order = sorter.sort(cam, {});
                RenderStats st;
                Image img = renderer.render(cam, tf, &order.order, {}, &st);
                img.validate();
                ImageError e = compare_images(img, reference(topo, cam, tf));
                EXPECT_LT(e.max_abs, 1e-6) << "pixel " << e.first_i << "," << e.first_j;
                EXPECT_GT(st.fragments, 500);
                EXPECT_EQ(st.unpaired, 0);
            }
        }
    }
}

TEST(Renderer, WrongOrderChangesTheImage) {
    Mesh m = test::tet_grid(3, 3, 4, 1.0, {0, 0, 0}, nullptr, [](int, int, int k) {
        return Vec3{0, 0, 0.4 * (k / 2)};
    });
    add_scalar(m);
    Topology topo(m);
    Camera cam(view_of(m, {0.3, 0.4, -0.85}, Projection::perspective));
    SortResult good = SxmpvoSorter(topo).sort(cam, {});
    std::vector<int32_t> reversed(good.order.rbegin(), good.order.rend());
    Renderer r(topo);
    ImageError e = compare_images(r.render(cam, test_tf(), &good.order, {}),
                                  r.render(cam, test_tf(), &reversed, {}));
    EXPECT_GT(e.max_abs, 1e-3);
}

TEST(Renderer, EyeInsideACellStartsAtTheEye) {
    Mesh m = test::tet_grid(3, 3, 3, 1.0);
    add_scalar(m);
    Topology topo(m);
    View v;
    v.width = v.height = 32, v.eye = {1.3, 1.45, 1.6}, v.target = {3, 2.5, 0.2}, v.fovy_deg = 80;
    Camera cam(v);
    SortResult order = SxmpvoSorter(topo).sort(cam, {});
    RenderStats st;
    Image img = Renderer(topo).render(cam, test_tf(), &order.order, {}, &st);
    img.validate();
    EXPECT_EQ(st.eye_segments, 32 * 32 - 0); // every pixel's ray starts inside the eye's cell
    EXPECT_LT(compare_images(img, reference(topo, cam, test_tf())).max_abs, 1e-6);
}

TEST(Renderer, XrayAndMipNeedNoOrder) {
    Mesh m = test::tet_grid(3, 3, 4, 1.0, {0, 0, 0}, nullptr, [](int, int, int k) {
        return Vec3{0, 0, 0.4 * (k / 2)};
    });
    add_scalar(m);
    Topology topo(m);
    Camera cam(view_of(m, {0.3, 0.4, -0.85}, Projection::perspective));
    Renderer r(topo);
    std::vector<int32_t> a(topo.num_cells()), b;
    for (std::size_t k = 0; k < a.size(); ++k) a[k] = static_cast<int32_t>(k);
    b.assign(a.rbegin(), a.rend());
    for (RenderMode mode : {RenderMode::xray, RenderMode::mip}) {
        RenderOptions opt;
        opt.mode = mode;
        Image none = r.render(cam, test_tf(), nullptr, opt),
              rev = r.render(cam, test_tf(), &b, opt);
        none.validate();
        EXPECT_LT(compare_images(none, rev).max_abs, 1e-6) << to_string(mode);
        float alpha_sum = 0;
        for (std::size_t k = 3; k < none.rgba.size(); k += 4) alpha_sum += none.rgba[k];
        EXPECT_GT(alpha_sum, 10.0f);
    }
}

TEST(Renderer, TwoThreadsGiveTheSameImage) {
    Mesh m = test::tet_grid(4, 3, 3, 1.0);
    add_scalar(m);
    Topology topo(m);
    Camera cam(view_of(m, {0.3, 0.4, -0.85}, Projection::perspective, 64));
    SortResult order = SxmpvoSorter(topo).sort(cam, {});
    Renderer r(topo);
    RenderOptions two;
    two.threads = 2;
    ImageError e = compare_images(r.render(cam, test_tf(), &order.order, {}),
                                  r.render(cam, test_tf(), &order.order, two));
    EXPECT_EQ(e.differing, 0);
}

TEST(Image, NpyRoundTrip) {
    Image img(5, 3);
    for (std::size_t k = 0; k < img.rgba.size(); ++k) img.rgba[k] = static_cast<float>(k) / 64.0f;
    std::string path = testing::TempDir() + "/img.npy";
    write_npy(img, path);
    Image back = read_npy(path);
    EXPECT_EQ(back.width, 5);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.rgba, img.rgba);
}
