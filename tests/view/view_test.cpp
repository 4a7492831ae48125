#include "core/error.h"
#include "view/view.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace vo;

namespace {

void expect_invalid(const std::string& json, const std::string& fragment) {
    try {
        parse_view(json, "view.json");
        ADD_FAILURE() << "accepted: " << json;
    } catch (const InputError& e) {
        EXPECT_EQ(e.code(), ExitCode::invalid_input);
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        EXPECT_EQ(e.source(), "view.json");
    }
}

} // namespace

TEST(View, ParsesSpecExample) {
    View v = parse_view(R"({"width": 64, "height": 32, "eye": [1, 2, 3], "target": [0, 0, 0],
                            "up": [0, 0, 1], "projection": "perspective", "fovy_deg": 45.0})",
                        "v");
    EXPECT_EQ(v.width, 64);
    EXPECT_EQ(v.height, 32);
    EXPECT_EQ(v.eye, (Vec3{1, 2, 3}));
    EXPECT_EQ(v.fovy_deg, 45.0);
    View o = parse_view(
        R"({"width": 8, "height": 8, "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0],
                            "projection": "orthographic", "ortho_height": 2.5, "name": "top"})",
        "v");
    EXPECT_EQ(o.projection, Projection::orthographic);
    EXPECT_EQ(o.ortho_height, 2.5);
    // Round trip through the writer.
    View back = parse_view(view_to_json(o), "v");
    EXPECT_EQ(back.eye, o.eye);
    EXPECT_EQ(back.ortho_height, o.ortho_height);
    EXPECT_EQ(back.projection, o.projection);
}

TEST(View, InvalidViewsAreRejected) {
    const std::string base = R"("eye": [0, 5, 1], "target": [0, 0, 0])"; // default up +z
    expect_invalid(R"({"width": 0, "height": 8, )" + base + "}", "width");
    expect_invalid(R"({"width": 8.5, "height": 8, )" + base + "}", "width");
    expect_invalid(R"({"width": 8, "height": 8, "eye": [0, 0, 0], "target": [0, 0, 0]})",
                   "target equals eye");
    expect_invalid(R"({"width": 8, "height": 8, )" + base + R"(, "up": [0, 0, 0]})", "zero vector");
    expect_invalid(R"({"width": 8, "height": 8, )" + base + R"(, "up": [0, 5, 1]})", "parallel");
    expect_invalid(R"({"width": 8, "height": 8, )" + base + R"(, "fovy_deg": 180})", "fovy_deg");
    expect_invalid(R"({"width": 8, "height": 8, )" + base + R"(, "fovy_deg": 0})", "fovy_deg");
    expect_invalid(R"({"width": 8, "height": 8, )" + base +
                       R"(, "projection": "orthographic", "ortho_height": 0})",
                   "ortho_height");
    expect_invalid(R"({"width": 8, "height": 8, )" + base + R"(, "projection": "orthographic"})",
                   "ortho_height");
    expect_invalid(R"({"width": 8, "height": 8, )" + base + R"(, "projection": "fisheye"})",
                   "projection");
    expect_invalid(R"({"width": 8, "height": 8, )" + base + R"(, "fov": 30})", "unknown key");
    expect_invalid(R"({"width": 8, "height": 8, "eye": [0, 0], "target": [0, 0, 0]})", "3 numbers");
    expect_invalid(R"({"width": 8, "height": 8, "eye": [0, 0, 1e999], "target": [0, 0, 0]})",
                   "range");
    expect_invalid(R"({"height": 8, )" + base + "}", "width");
    expect_invalid(R"({"width": 100000, "height": 100000, )" + base + "}", "width");
    expect_invalid("[1, 2]", "object");
}

// SPEC §1: f = normalize(target - eye), r = normalize(f x up), u = r x f; pixel centres.
TEST(Camera, PixelRaysFollowTheSpec) {
    View v;
    v.width = 4, v.height = 2, v.eye = {0, 0, 0}, v.target = {0, 0, -1}, v.up = {0, 1, 0},
    v.fovy_deg = 90;
    Camera cam(v);
    EXPECT_EQ(cam.forward(), (Vec3{0, 0, -1}));
    EXPECT_EQ(cam.right(), (Vec3{1, 0, 0}));
    EXPECT_EQ(cam.up(), (Vec3{0, 1, 0}));
    double t = std::tan(0.5 * 90.0 * std::numbers::pi / 180.0), aspect = 2.0;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) {
            Ray r = cam.pixel_ray(i, j);
            double nx = 2 * (i + 0.5) / 4 - 1, ny = 1 - 2 * (j + 0.5) / 2;
            EXPECT_EQ(r.origin, v.eye);
            EXPECT_DOUBLE_EQ(r.dir.x, nx * aspect * t);
            EXPECT_DOUBLE_EQ(r.dir.y, ny * t);
            EXPECT_DOUBLE_EQ(r.dir.z, -1.0);
            // The decomposition used by the rasterizer is bit-identical.
            Vec3 d = cam.column_base(i) + cam.row_offset(j);
            EXPECT_EQ(d, r.dir);
            // Projecting a point on the ray lands on the pixel centre.
            Vec2 p = cam.project(r.origin + 3.0 * r.dir);
            EXPECT_NEAR(p.x, i + 0.5, 1e-12);
            EXPECT_NEAR(p.y, j + 0.5, 1e-12);
        }
    View o = v;
    o.projection = Projection::orthographic, o.ortho_height = 2;
    Camera oc(o);
    Ray r = oc.pixel_ray(3, 0);
    EXPECT_EQ(r.dir, oc.forward());
    EXPECT_DOUBLE_EQ(r.origin.x, (2 * 3.5 / 4 - 1) * aspect * 1.0);
    EXPECT_DOUBLE_EQ(r.origin.y, 0.5);
    EXPECT_EQ(oc.column_base(3) + oc.row_offset(0), r.origin);
}

TEST(Camera, FacingIsExactAndZeroWhenEdgeOn) {
    View v;
    v.eye = {0, 0, 5}, v.target = {0, 0, 0}, v.up = {0, 1, 0};
    Camera cam(v);
    ExactContext ctx;
    Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
    EXPECT_EQ(cam.facing(a, b, c, ctx), Sign::positive); // normal +z, towards the eye
    EXPECT_EQ(cam.facing(a, c, b, ctx), Sign::negative);
    EXPECT_EQ(cam.facing({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, ctx),
              Sign::zero); // the eye in the plane y = 0
    View o = v;
    o.projection = Projection::orthographic, o.ortho_height = 1;
    Camera oc(o);
    EXPECT_EQ(oc.facing(a, b, c, ctx), Sign::positive);
    EXPECT_EQ(oc.facing({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, ctx), Sign::zero);
}

TEST(FramedView, SeesTheWholeBox) {
    Bounds3 b;
    b.extend({-1, -2, -3});
    b.extend({4, 5, 6});
    for (Vec3 dir : sphere_directions(12))
        for (Projection p : {Projection::perspective, Projection::orthographic}) {
            Camera cam(framed_view(b, dir, 64, 48, p));
            for (int k = 0; k < 8; ++k) {
                Vec3 corner{k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y,
                            k & 4 ? b.hi.z : b.lo.z};
                Vec2 q = cam.project(corner);
                EXPECT_GE(q.x, 0);
                EXPECT_LE(q.x, 64);
                EXPECT_GE(q.y, 0);
                EXPECT_LE(q.y, 48);
            }
        }
    auto dirs = sphere_directions(100);
    for (const Vec3& d : dirs) EXPECT_NEAR(length(d), 1.0, 1e-12);
}
