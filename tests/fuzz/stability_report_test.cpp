// The machinery of `visorder stability`: crash isolation, verdicts, checks, and the text, JSON
// and CSV reports (synthetic cases, no sweep run).
#ifdef VISORDER_WITH_STABILITY
#include "core/check.h"
#include "core/json.h"
#include "stability/isolate.h"
#include "stability/report.h"
#include "stability/stability.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <stdexcept>

using namespace vo;
using namespace vo::stability;

namespace {

OrderCase synthetic(const std::string& name) {
    OrderCase c;
    c.sweep = "geometry", c.group = "offset", c.name = name, c.param = "1e+06";
    c.cells = 10, c.pixels = 16, c.covered = 8;
    return c;
}

} // namespace

// A failed invariant in the child (VO_CHECK aborts) becomes an error with the message; the
// parent goes on.
TEST(StabilityReport, ACrashInTheChildBecomesAnError) {
    IsolatedRun r = run_isolated(
        []() -> std::string {
            VO_CHECK(1 + 1 == 3);
            return "unreachable";
        },
        true);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("crash (signal 6)"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("internal invariant failed"), std::string::npos) << r.error;
    IsolatedRun ok = run_isolated([] { return std::string("payload\0bytes", 13); }, true);
    ASSERT_TRUE(ok.ok) << ok.error;
    EXPECT_EQ(ok.payload, std::string("payload\0bytes", 13));
}

TEST(StabilityReport, ExceptionsBecomeErrorsInAndOutOfTheChild) {
    for (bool isolate : {true, false}) {
        IsolatedRun r =
            run_isolated([]() -> std::string { throw std::runtime_error("bad sign"); }, isolate);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.error, "exception: bad sign");
    }
}

TEST(StabilityReport, Verdicts) {
    OrderCase c = synthetic("perspective");
    EXPECT_EQ(c.verdict(true), Verdict::pass);
    c.exact.image_differing = 1;
    EXPECT_EQ(c.verdict(true), Verdict::image);
    c.exact.violating_pixels = 2;
    EXPECT_EQ(c.verdict(true), Verdict::violations);
    c.exact.cyclic_components = 1, c.exact.witnesses = 1, c.exact.witnesses_verified = 1;
    EXPECT_EQ(c.verdict(true), Verdict::false_cycle); // the oracle has an order
    c.oracle_cyclic = true;
    EXPECT_EQ(c.verdict(true), Verdict::cyclic);
    c.exact.witnesses_verified = 0;
    EXPECT_EQ(c.verdict(true), Verdict::false_cycle); // unverified evidence never passes
    c.exact = {};
    EXPECT_EQ(c.verdict(true), Verdict::missed_cycle);
    c.floats.error = "crash (signal 6)";
    EXPECT_EQ(c.verdict(false), Verdict::error);
}

TEST(StabilityReport, ChecksFailOnAnyExactViolation) {
    Report r;
    r.geometry = {synthetic("perspective"), synthetic("orthographic")};
    r.geometry[0].base_image_diff = 0, r.geometry[0].base_order_same = 1;
    r.geometry[1].base_image_diff = 1e-8, r.geometry[1].base_order_same = 0;
    EXPECT_TRUE(all_required_ok(checks(r)));
    r.geometry[1].base_image_diff = 1e-3; // more than float rounding
    EXPECT_FALSE(all_required_ok(checks(r)));
    r.geometry[1].base_image_diff = 1e-8;
    r.geometry[0].exact.violating_pixels = 1;
    std::vector<Check> k = checks(r);
    EXPECT_FALSE(all_required_ok(k));
    EXPECT_NE(k[0].detail.find("1 of 2 pass"), std::string::npos) << k[0].detail;
}

TEST(StabilityReport, TextJsonAndCsv) {
    Report r;
    r.geometry = {synthetic("perspective")};
    r.geometry[0].floats.violating_pixels = 3;
    r.geometry[0].base_image_diff = 0, r.geometry[0].base_order_same = 1;
    r.integration = {{"depth", "constant", "D 1e-12", 1e-12, 5e-17, 2e-5, true, false, 18, 60}};
    std::vector<Check> k = checks(r);
    std::string text = format_text(r, k);
    for (const char* s : {"geometry", "VIOLATIONS", "integration", "NaN/Inf", "checks", "PASS"})
        EXPECT_NE(text.find(s), std::string::npos) << s << "\n" << text;
    JsonWriter w;
    write_json(w, r, k);
    Json j = Json::parse(w.str(), "report");
    EXPECT_TRUE(j.find("ok")->as_bool());
    const Json& g = j.find("geometry")->as_array().at(0);
    EXPECT_EQ(g.find("float_only_verdict")->as_string(), "VIOLATIONS");
    EXPECT_EQ(g.find("float_only")->find("violating_pixels")->as_number(), 3);
    EXPECT_TRUE(j.find("integration")->as_array().at(0).find("naive_rel_error")->is_number());
    std::string csv = format_csv(r.geometry);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2);
    EXPECT_NE(csv.find("geometry,offset,\"perspective\""), std::string::npos) << csv;
    const std::string icsv = format_csv(r.integration);
    EXPECT_EQ(std::count(icsv.begin(), icsv.end(), '\n'), 2);
}
#endif
