#include "core/error.h"
#include "render/transfer_function.h"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <string>

using namespace vo;

namespace {

std::string error_of(const std::string& json) {
    try {
        TransferFunction::parse(json, "tf.json");
    } catch (const InputError& e) {
        EXPECT_EQ(e.source(), "tf.json");
        EXPECT_EQ(e.code(), ExitCode::invalid_input);
        return e.what();
    }
    ADD_FAILURE() << "no error for " << json;
    return "";
}

} // namespace

TEST(TransferFunction, ParsesAndEvaluates) {
    const TransferFunction tf = TransferFunction::parse(
        R"({"name": "t", "points": [[0, 0, 0, 1, 0], [2, 1, 0.5, 0, 4]]})", "tf.json");
    tf.validate();
    EXPECT_EQ(tf.name(), "t");
    EXPECT_EQ(tf.size(), 2);
    EXPECT_EQ(tf.smin(), 0);
    EXPECT_EQ(tf.smax(), 2);
    EXPECT_EQ(tf.max_tau(), 4);
    EXPECT_DOUBLE_EQ(tf.tau(0.5), 1.0);
    EXPECT_DOUBLE_EQ(tf.color(1.0).r, 0.5);
    EXPECT_DOUBLE_EQ(tf.color(1.0).g, 0.25);
    EXPECT_DOUBLE_EQ(tf.color(1.0).b, 0.5);
    // Clamped outside the range.
    EXPECT_EQ(tf.tau(-5), 0);
    EXPECT_EQ(tf.color(-5).b, 1);
    EXPECT_EQ(tf.tau(7), 4);
    EXPECT_EQ(tf.color(7).r, 1);
    // Exactly at the points.
    EXPECT_EQ(tf.tau(0), 0);
    EXPECT_EQ(tf.tau(2), 4);
}

TEST(TransferFunction, SinglePointIsConstant) {
    const TransferFunction tf =
        TransferFunction::parse(R"({"points": [[3, 0.2, 0.4, 0.6, 1.5]]})", "tf.json");
    tf.validate();
    for (double s : {-1e300, 0.0, 3.0, 1e300}) {
        EXPECT_EQ(tf.tau(s), 1.5);
        EXPECT_EQ(tf.color(s).g, 0.4);
    }
    EXPECT_TRUE(tf.breakpoints_between(0, 10).size() == 1);
}

TEST(TransferFunction, JumpIsRightContinuous) {
    const TransferFunction tf({{0, 0, 0, 0, 1}, {1, 0, 0, 0, 1}, {1, 1, 1, 1, 5}, {2, 1, 1, 1, 5}});
    tf.validate();
    EXPECT_EQ(tf.tau(1), 5);
    EXPECT_EQ(tf.tau(std::nextafter(1.0, 0.0)), 1);
    EXPECT_EQ(tf.color(1).r, 1);
    // The breakpoint list names the jump once.
    const std::vector<double> b = tf.breakpoints_between(0.5, 1.5);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(b[0], 1);
}

TEST(TransferFunction, BreakpointsBetweenInTravelOrder) {
    const TransferFunction tf({{0, 0, 0, 0, 0}, {1, 0, 0, 0, 1}, {2, 0, 0, 0, 2}, {3, 0, 0, 0, 3}});
    EXPECT_EQ(tf.breakpoints_between(0.5, 2.5), (std::vector<double>{1, 2}));
    EXPECT_EQ(tf.breakpoints_between(2.5, 0.5), (std::vector<double>{2, 1}));
    // Strictly between: the ends themselves are excluded.
    EXPECT_EQ(tf.breakpoints_between(1, 3), (std::vector<double>{2}));
    EXPECT_EQ(tf.breakpoints_between(3, 1), (std::vector<double>{2}));
    EXPECT_TRUE(tf.breakpoints_between(1, 1).empty());
    EXPECT_TRUE(tf.breakpoints_between(-5, -1).empty());
    EXPECT_EQ(tf.breakpoints_between(-5, 5), (std::vector<double>{0, 1, 2, 3}));
}

TEST(TransferFunction, JsonRoundTrip) {
    const TransferFunction a = default_tf(-1.5, 2.25, 3);
    const TransferFunction b = TransferFunction::parse(a.to_json(), "roundtrip");
    ASSERT_EQ(a.size(), b.size());
    for (int i = 0; i < a.size(); ++i) {
        const ControlPoint &p = a.points()[static_cast<size_t>(i)],
                           &q = b.points()[static_cast<size_t>(i)];
        EXPECT_EQ(p.s, q.s);
        EXPECT_EQ(p.r, q.r);
        EXPECT_EQ(p.g, q.g);
        EXPECT_EQ(p.b, q.b);
        EXPECT_EQ(p.tau, q.tau);
    }
    EXPECT_EQ(b.name(), "default");
}

TEST(TransferFunction, LoadsAFile) {
    const std::string path = ::testing::TempDir() + "visorder_tf_test.json";
    {
        std::ofstream out(path);
        out << R"({"points": [[0, 1, 1, 1, 2]]})";
    }
    EXPECT_EQ(TransferFunction::load(path).tau(0), 2);
    EXPECT_THROW(TransferFunction::load(path + ".missing"), InputError);
}

// ---- bad input: one test per case ------------------------------------------------------

TEST(TransferFunctionBad, EmptyList) {
    EXPECT_NE(error_of(R"({"points": []})").find("empty"), std::string::npos);
}
TEST(TransferFunctionBad, Unsorted) {
    const std::string m = error_of(R"({"points": [[0,0,0,0,1],[2,0,0,0,1],[1,0,0,0,1]]})");
    EXPECT_NE(m.find("point 2"), std::string::npos) << m;
    EXPECT_NE(m.find("sorted"), std::string::npos) << m;
}
TEST(TransferFunctionBad, WrongArity) {
    const std::string m = error_of(R"({"points": [[0,0,0,0,1],[1,0,0,1]]})");
    EXPECT_NE(m.find("point 1"), std::string::npos) << m;
    EXPECT_NE(m.find("5 numbers"), std::string::npos) << m;
    EXPECT_NE(error_of(R"({"points": [[0,0,0,0,1,7]]})").find("found 6"), std::string::npos);
}
TEST(TransferFunctionBad, NegativeTau) {
    EXPECT_NE(error_of(R"({"points": [[0,0,0,0,-0.5]]})").find("negative tau"), std::string::npos);
}
TEST(TransferFunctionBad, ColourOutsideUnitRange) {
    EXPECT_NE(error_of(R"({"points": [[0,0,1.5,0,1]]})").find("colour g"), std::string::npos);
    EXPECT_NE(error_of(R"({"points": [[0,-0.1,0,0,1]]})").find("colour r"), std::string::npos);
}
TEST(TransferFunctionBad, NonFiniteNumbers) {
    // JSON cannot spell infinities (the parser rejects 1e999); the API can.
    EXPECT_THROW(TransferFunction::parse(R"({"points": [[1e999,0,0,0,1]]})", "tf.json"),
                 InputError);
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(TransferFunction({{0, 0, 0, 0, inf}}), InputError);
    EXPECT_THROW(TransferFunction({{nan, 0, 0, 0, 1}}), InputError);
    EXPECT_THROW(TransferFunction({{0, nan, 0, 0, 1}}), InputError);
}
TEST(TransferFunctionBad, ThreePointsAtOneScalar) {
    EXPECT_NE(
        error_of(R"({"points": [[0,0,0,0,1],[0,0,0,0,2],[0,0,0,0,3]]})").find("more than two"),
        std::string::npos);
}
TEST(TransferFunctionBad, WrongTypes) {
    EXPECT_NE(error_of(R"([1, 2])").find("JSON object"), std::string::npos);
    EXPECT_NE(error_of(R"({"pts": []})").find("unknown key"), std::string::npos);
    EXPECT_NE(error_of(R"({})").find("needs \"points\""), std::string::npos);
    EXPECT_NE(error_of(R"({"points": 3})").find("expected an array"), std::string::npos);
    EXPECT_NE(error_of(R"({"points": [3]})").find("point 0"), std::string::npos);
    EXPECT_NE(error_of(R"({"points": [[0,0,"x",0,1]]})").find("element 2"), std::string::npos);
    EXPECT_NE(error_of(R"({"name": 3, "points": [[0,0,0,0,1]]})").find("name"), std::string::npos);
}
TEST(TransferFunctionBad, SyntaxErrorNamesTheSource) {
    const std::string m = error_of(R"({"points": [[0,0,0,0,1],]})");
    EXPECT_EQ(m.rfind("tf.json", 0), 0u) << m;
}

// ---- presets -----------------------------------------------------------------------------

TEST(TransferFunctionPresets, DefaultSpansTheRange) {
    const TransferFunction tf = default_tf(10, 20, 2);
    tf.validate();
    EXPECT_EQ(tf.smin(), 10);
    EXPECT_EQ(tf.smax(), 20);
    EXPECT_EQ(tf.max_tau(), 2);
    EXPECT_LT(tf.tau(10), tf.tau(15));
    EXPECT_LT(tf.tau(15), tf.tau(20));
    EXPECT_GT(tf.color(10).b, tf.color(10).r); // cool end
    EXPECT_GT(tf.color(20).r, tf.color(20).b); // warm end
}

TEST(TransferFunctionPresets, ConstantFieldAndHugeRange) {
    const TransferFunction c = default_tf(5, 5);
    c.validate();
    EXPECT_EQ(c.size(), 1);
    EXPECT_GT(c.tau(5), 0);
    const TransferFunction h = grey_ramp_tf(-1e308, 1e308, 1);
    h.validate();
    EXPECT_EQ(h.smin(), -1e308);
    EXPECT_EQ(h.smax(), 1e308);
    EXPECT_DOUBLE_EQ(h.tau(0), 0.5);
}

TEST(TransferFunctionPresets, HelixTwoTone) {
    const TransferFunction tf = helix_two_tone_tf(4, 1);
    tf.validate();
    for (double s : {0.0, 0.2, 0.4}) { // inner tube: green
        EXPECT_GT(tf.color(s).g, tf.color(s).r) << s;
        EXPECT_EQ(tf.tau(s), 4) << s;
    }
    for (double s : {0.6, 0.8, 1.0}) { // outer tube: pink
        EXPECT_GT(tf.color(s).r, tf.color(s).g) << s;
        EXPECT_GT(tf.color(s).b, tf.color(s).g) << s;
        EXPECT_EQ(tf.tau(s), 1) << s;
    }
}

TEST(TransferFunctionPresets, ByName) {
    EXPECT_EQ(preset_tf("grey", 0, 1).name(), "grey");
    EXPECT_EQ(preset_tf("helix", 0, 1).name(), "helix");
    EXPECT_EQ(preset_tf("default", 0, 1).name(), "default");
    EXPECT_THROW(preset_tf("rainbow", 0, 1), UsageError);
}
