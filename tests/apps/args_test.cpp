// Argument parsing of the command line (apps/visorder/args.h), in-process.
#include "args.h"
#include "core/error.h"

#include <functional>
#include <gtest/gtest.h>

using namespace vo;
using namespace vo::cli;

namespace {

Args parse(const std::vector<std::string>& argv, bool collect = false) {
    return Args("t", argv, {{"view", true}, {"json", false}, {"threads", true}}, collect);
}

std::string usage_message(const std::function<void()>& f) {
    try {
        f();
    } catch (const UsageError& e) {
        EXPECT_EQ(e.code(), ExitCode::usage);
        return e.what();
    }
    ADD_FAILURE() << "no UsageError";
    return "";
}

} // namespace

TEST(Args, ValuesFlagsAndPositionals) {
    Args a = parse({"mesh.vtk", "--view", "auto", "--json", "--threads=3"});
    EXPECT_EQ(a.positional(0, "MESH"), "mesh.vtk");
    EXPECT_EQ(a.value("view").value(), "auto");
    EXPECT_TRUE(a.flag("json"));
    EXPECT_EQ(a.integer("threads", 1, 0, 8), 3);
    EXPECT_FALSE(a.value("json").has_value());
}

TEST(Args, DoubleDashEndsOptions) {
    Args a = parse({"--", "--json"});
    EXPECT_EQ(a.positional(0, "MESH"), "--json");
    EXPECT_FALSE(a.flag("json"));
}

TEST(Args, NegativeNumbersArePositionals) {
    Args a = parse({"-3", "-.5"});
    EXPECT_EQ(a.positionals().size(), 2u);
}

TEST(Args, Errors) {
    EXPECT_EQ(usage_message([] { parse({"--bogus"}); }), "t: unknown option '--bogus'");
    EXPECT_EQ(usage_message([] { parse({"-x"}); }), "t: unknown option '-x'");
    EXPECT_EQ(usage_message([] { parse({"--view"}); }), "t: option --view needs a value");
    EXPECT_EQ(usage_message([] { parse({"--json=1"}); }), "t: option --json takes no value");
    EXPECT_EQ(usage_message([] { parse({"--json", "--json"}); }), "t: option --json given twice");
    EXPECT_EQ(usage_message([] { parse({}).positional(0, "MESH"); }), "t: missing MESH");
    EXPECT_EQ(usage_message([] {
                  parse({"a", "b"}).expect_positionals(1);
              }),
              "t: unexpected argument 'b'");
    EXPECT_EQ(usage_message([] {
                  parse({"--threads", "2x"}).integer("threads", 1, 0, 8);
              }),
              "t: --threads: expected an integer in [0, 8], found '2x'");
    EXPECT_EQ(usage_message([] {
                  parse({"--threads", "9"}).integer("threads", 1, 0, 8);
              }),
              "t: --threads: expected an integer in [0, 8], found '9'");
}

TEST(Args, CollectsUnknownOptionsWithValues) {
    Args a = parse({"sticks", "--count", "4", "--width=0.5"}, true);
    ASSERT_EQ(a.extra().size(), 2u);
    EXPECT_EQ(a.extra()[0], (std::pair<std::string, std::string>{"count", "4"}));
    EXPECT_EQ(a.extra()[1], (std::pair<std::string, std::string>{"width", "0.5"}));
}

TEST(Args, Sizes) {
    EXPECT_EQ(parse_size("640x480", "s"), (std::pair<int, int>{640, 480}));
    EXPECT_THROW(parse_size("640", "s"), UsageError);
    EXPECT_THROW(parse_size("0x10", "s"), UsageError);
    EXPECT_THROW(parse_size("10x", "s"), UsageError);
    EXPECT_THROW(parse_size("20000x10", "s"), UsageError);
}

TEST(Args, Vectors) {
    EXPECT_EQ(parse_vec3("1,-2,0.5", "d"), (Vec3{1, -2, 0.5}));
    EXPECT_THROW(parse_vec3("1,2", "d"), UsageError);
    EXPECT_THROW(parse_vec3("1,2,3,4", "d"), UsageError);
    EXPECT_THROW(parse_vec3("1,,3", "d"), UsageError);
    EXPECT_THROW(parse_vec3("1,2,inf", "d"), UsageError);
    EXPECT_THROW(parse_vec3("1,2,x", "d"), UsageError);
}

TEST(Args, Reals) {
    EXPECT_EQ(parse_real("2.5", "r", 0, 10), 2.5);
    EXPECT_THROW(parse_real("nan", "r", 0, 10), UsageError);
    EXPECT_THROW(parse_real("11", "r", 0, 10), UsageError);
    EXPECT_EQ(parse_unsigned("18446744073709551615", "s"), UINT64_MAX);
    EXPECT_THROW(parse_unsigned("-1", "s"), UsageError);
}
