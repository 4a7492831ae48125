#include "core/error.h"
#include "core/json.h"

#include <gtest/gtest.h>

using namespace vo;

TEST(Json, ParsesNestedDocument) {
    Json j = Json::parse(
        R"({"a": [1, 2.5e3, -0.25], "b": {"c": "x\u00e9\n"}, "d": true, "e": null})", "t");
    ASSERT_TRUE(j.is_object());
    const Json* a = j.find("a");
    ASSERT_NE(a, nullptr);
    ASSERT_EQ(a->as_array().size(), 3u);
    EXPECT_EQ(a->as_array()[1].as_number(), 2500.0);
    EXPECT_EQ(a->as_array()[2].as_number(), -0.25);
    EXPECT_EQ(j.find("b")->find("c")->as_string(), "x\xc3\xa9\n");
    EXPECT_TRUE(j.find("d")->as_bool());
    EXPECT_TRUE(j.find("e")->is_null());
    EXPECT_EQ(j.find("zz"), nullptr);
}

TEST(Json, ErrorsNameLineAndColumn) {
    try {
        Json::parse("{\n  \"a\": [1, 2,,]\n}", "view.json");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.source(), "view.json");
        EXPECT_EQ(e.where(), "line 2 column 14");
        EXPECT_EQ(e.code(), ExitCode::invalid_input);
    }
}

TEST(Json, RejectsBadInput) {
    for (const char* bad : {"", "{", "[1 2]", "{\"a\" 1}", "1e999", "-", "01x", "\"abc", "[1,]",
                            "{\"a\":1,}", "nul", "\"\\q\"", "\"\\ud800\"", "{} x", "[-.5]"}) {
        EXPECT_THROW(Json::parse(bad, "t"), InputError) << bad;
    }
}

TEST(Json, RejectsDeepNesting) {
    std::string deep(100, '[');
    deep += std::string(100, ']');
    EXPECT_THROW(Json::parse(deep, "t"), InputError);
    std::string ok(60, '[');
    ok += std::string(60, ']');
    EXPECT_NO_THROW(Json::parse(ok, "t"));
}

TEST(JsonWriter, RoundTripsThroughTheParser) {
    JsonWriter w;
    w.begin_object()
        .field("n", 12936)
        .field("x", 0.1)
        .field("big", 1e300)
        .field("s", "a\"b\\c\td")
        .key("list")
        .begin_array()
        .value(1)
        .value(false)
        .null()
        .end_array()
        .key("empty")
        .begin_object()
        .end_object()
        .field("nan", std::numeric_limits<double>::quiet_NaN())
        .end_object();
    Json j = Json::parse(w.str(), "w");
    EXPECT_EQ(j.find("n")->as_number(), 12936);
    EXPECT_EQ(j.find("x")->as_number(), 0.1); // shortest round-trip is exact
    EXPECT_EQ(j.find("big")->as_number(), 1e300);
    EXPECT_EQ(j.find("s")->as_string(), "a\"b\\c\td");
    EXPECT_EQ(j.find("list")->as_array().size(), 3u);
    EXPECT_TRUE(j.find("empty")->is_object());
    EXPECT_TRUE(j.find("nan")->is_null());
}
