// The --view argument (apps/visorder/view_arg.h), in-process.
#include "core/error.h"
#include "view_arg.h"

#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>

using namespace vo;
using namespace vo::cli;

namespace {

Bounds3 unit_box() {
    Bounds3 b;
    b.extend({0, 0, 0}), b.extend({1, 2, 4});
    return b;
}

} // namespace

TEST(ViewArg, AutoPutsTheEyeInTheGivenDirection) {
    ViewArg a("auto:0,0,1", "t");
    EXPECT_TRUE(a.is_auto());
    View v = a.resolve(unit_box(), std::nullopt);
    EXPECT_EQ(v.width, 512);
    EXPECT_EQ(v.projection, Projection::perspective);
    EXPECT_GT(v.eye.z, 4); // above the box, looking down
    EXPECT_EQ(v.eye.x, v.target.x);
    EXPECT_EQ(v.target, unit_box().center());
    Camera cam(v); // a valid view
    EXPECT_LT(cam.forward().z, 0);
}

TEST(ViewArg, AutoDefaultAndSize) {
    ViewArg a("auto", "t");
    EXPECT_EQ(a.label(), "auto:1,1,1");
    View v = a.resolve(unit_box(), std::pair<int, int>{64, 32});
    EXPECT_EQ(v.width, 64);
    EXPECT_EQ(v.height, 32);
    Vec3 d = v.eye - v.target;
    EXPECT_GT(d.x, 0);
    EXPECT_NEAR(d.x, d.y, 1e-9 * length(d));
    EXPECT_NEAR(d.x, d.z, 1e-9 * length(d));
}

TEST(ViewArg, InlineJsonAndSizeOverride) {
    ViewArg a(
        R"({"width": 10, "height": 20, "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0]})",
        "t");
    EXPECT_FALSE(a.is_auto());
    EXPECT_EQ(a.resolve(unit_box(), std::nullopt).height, 20);
    EXPECT_EQ(a.resolve(unit_box(), std::pair<int, int>{7, 8}).width, 7);
}

TEST(ViewArg, FileNamedLikeAutoIsAFile) {
    std::string path = ::testing::TempDir() + "/auto_view_test.json";
    std::ofstream(path) << R"({"width": 3, "height": 4, "eye": [5, 0, 0], "target": [0, 0, 0]})";
    ViewArg a(path, "t");
    EXPECT_EQ(a.label(), path);
    EXPECT_EQ(a.resolve(unit_box(), std::nullopt).width, 3);
    std::remove(path.c_str());
}

TEST(ViewArg, Errors) {
    EXPECT_THROW(ViewArg("auto:0,0,0", "t"), UsageError);
    EXPECT_THROW(ViewArg("auto:1,2", "t"), UsageError);
    EXPECT_THROW(ViewArg("/nonexistent/view.json", "t"), InputError);
    try {
        ViewArg(R"({"width": 10, "height": 20, "eye": [0, 0, 5], "target": "origin"})", "t");
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.source(), "--view");
        EXPECT_EQ(e.where(), "key 'target'");
    }
}
