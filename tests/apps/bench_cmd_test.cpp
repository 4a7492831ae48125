// visorder bench: the table, the JSON document, the CSV columns, --views aggregation and the
// --out-dir images, on tiny generated meshes. No timing assertions: only that times are there.
#include "bench_report.h"
#include "sort/sorter.h"
#include "tool.h"

#include <gtest/gtest.h>
#include <sstream>

using namespace vo;
using namespace vo::test;

namespace {

std::string gen(const std::string& family, std::vector<std::string> params) {
    std::string out = scratch(family + ".vtk");
    std::vector<std::string> args = {"gen", family, "--out", out};
    args.insert(args.end(), params.begin(), params.end());
    EXPECT_EXIT_CODE(run_visorder(args), 0);
    return out;
}

std::string small_slabs() {
    return gen("slabs",
               {"--nx", "4", "--ny", "3", "--nz", "8", "--gaps", "2", "--rx", "30", "--ry", "20"});
}

std::vector<std::vector<std::string>> read_csv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream ls(line);
        while (std::getline(ls, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        rows.push_back(cells);
    }
    return rows;
}

// The member at a dotted path, or null (a failure is then visible in the assertion).
const Json& get(const Json& j, const std::string& dotted) {
    static const Json null;
    const Json* p = member_at(j, dotted);
    return p ? *p : null;
}

const Json* method(const Json& methods, const std::string& name) {
    for (const Json& m : methods.as_array())
        if (get(m, "name").as_string() == name) return &m;
    return nullptr;
}

} // namespace

TEST(Bench, TextTableListsEverySorterAndIntegrator) {
    std::string mesh = small_slabs();
    RunResult r = run_visorder(
        {"bench", mesh, "--view", "auto:0.3,0.2,1", "--size", "40x32", "--repeats", "2"});
    EXPECT_EXIT_CODE(r, 0);
    for (const std::string& s : sorter_names())
        EXPECT_NE(r.out.find("sorter      " + s), std::string::npos) << s;
    for (const char* i : {"exact", "piecewise_constant", "riemann:4", "riemann:16"})
        EXPECT_NE(r.out.find(std::string("integrator  ") + i), std::string::npos) << i << "\n"
                                                                                  << r.out;
    EXPECT_NE(r.out.find("load average"), std::string::npos);
    EXPECT_NE(r.out.find("worst"), std::string::npos);
}

// SXMPVO and the exact integrator reproduce the oracle bit for bit; MPVO on disconnected slabs
// seen from below violates pixels (no MPVO arrow relates two slabs); approximate integrators differ
// but violate nothing.
TEST(Bench, JsonReportsViolationsAndImageErrors) {
    std::string mesh = small_slabs();
    RunResult r = run_visorder({"bench", mesh, "--view", "auto:0.3,0.2,-1", "--size", "48x40",
                                "--repeats", "3", "--sorters", "sxmpvo,mpvo", "--integrators",
                                "exact,piecewise_constant", "--json"});
    EXPECT_EXIT_CODE(r, 0);
    Json j = parse_json(r);
    EXPECT_EQ(number_at(j, "views"), 1);
    EXPECT_EQ(number_at(j, "repeats"), 3);
    EXPECT_EQ(member_at(j, "load_average.start")->as_array().size(), 3u);
    const Json& methods = *member_at(j, "methods");
    ASSERT_EQ(methods.as_array().size(), 4u);
    const Json* sx = method(methods, "sxmpvo");
    const Json* mpvo = method(methods, "mpvo");
    const Json* exact = method(methods, "exact");
    const Json* pc = method(methods, "piecewise_constant");
    ASSERT_TRUE(sx && mpvo && exact && pc);
    EXPECT_EQ(get(*sx, "kind").as_string(), "sorter");
    EXPECT_EQ(get(*pc, "kind").as_string(), "integrator");
    EXPECT_EQ(number_at(*sx, "violating_pixels"), 0);
    EXPECT_EQ(number_at(*sx, "image_error.pixels_differing"), 0);
    EXPECT_EQ(number_at(*exact, "image_error.max_abs"), 0);
    EXPECT_GT(number_at(*mpvo, "violating_pixels"), 0);
    EXPECT_GT(number_at(*mpvo, "image_error.max_abs"), 0);
    EXPECT_EQ(number_at(*pc, "violating_pixels"), 0);
    EXPECT_GT(number_at(*pc, "image_error.max_abs"), 0);
    EXPECT_GT(number_at(*sx, "time_s"), 0);
    EXPECT_GE(number_at(*sx, "cpu_s"), 0);
    const Json& view = member_at(j, "per_view")->as_array().at(0);
    EXPECT_EQ(number_at(view, "pixels"), 48 * 40);
    EXPECT_GT(number_at(view, "covered_pixels"), 0);
    EXPECT_GE(number_at(view, "tiny_cells"), 0);
    const Json& sx_view = get(view, "methods").as_array().at(0);
    EXPECT_EQ(get(sx_view, "times_s").as_array().size(), 3u);
    EXPECT_EQ(get(sx_view, "cpu_times_s").as_array().size(), 3u);
    EXPECT_EQ(number_at(sx_view, "stats.n"), 4 * 3 * 8 * 6);
    EXPECT_EQ(member_at(j, "worst.name")->as_string(), "mpvo");
}

TEST(Bench, CsvHasTheDocumentedColumnsAndOneRowPerMethod) {
    std::string mesh = small_slabs(), csv = scratch("bench.csv");
    RunResult r =
        run_visorder({"bench", mesh, "--view", "auto", "--size", "32x32", "--repeats", "1",
                      "--sorters", "sxmpvo,mpvo", "--integrators", "riemann:2", "--csv", csv});
    EXPECT_EXIT_CODE(r, 0);
    auto rows = read_csv(read_file(csv));
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[0], cli::bench_csv_columns());
    EXPECT_EQ(rows[0][0], "kind");
    EXPECT_EQ(rows[0][2], "time_s");
    EXPECT_EQ(rows[0][5], "max_abs");
    EXPECT_EQ(rows[1][0], "sorter");
    EXPECT_EQ(rows[1][1], "sxmpvo");
    EXPECT_EQ(rows[3][0], "integrator");
    EXPECT_EQ(rows[3][1], "riemann:2");
    for (std::size_t k = 1; k < rows.size(); ++k) {
        ASSERT_EQ(rows[k].size(), rows[0].size()) << k;
        EXPECT_GT(std::stod(rows[k][2]), 0) << k;
    }
    EXPECT_EQ(rows[3][3], ""); // render_s belongs to sorter rows
}

// --views N: one entry per view; totals are sums, the error a maximum, the time a median.
TEST(Bench, ViewsAggregateOverTheSphere) {
    std::string mesh = small_slabs();
    RunResult r =
        run_visorder({"bench", mesh, "--views", "3", "--size", "32x24", "--repeats", "1",
                      "--sorters", "mpvo", "--integrators", "piecewise_constant", "--json"});
    EXPECT_EXIT_CODE(r, 0);
    Json j = parse_json(r);
    const auto& views = member_at(j, "per_view")->as_array();
    ASSERT_EQ(views.size(), 3u);
    double violations = 0, max_abs = 0;
    for (const Json& v : views) {
        EXPECT_EQ(get(v, "methods").as_array().size(), 2u);
        violations += number_at(get(v, "methods").as_array()[0], "violating_pixels");
        max_abs =
            std::max(max_abs, number_at(get(v, "methods").as_array()[1], "image_error.max_abs"));
    }
    const Json* mpvo = method(*member_at(j, "methods"), "mpvo");
    const Json* pc = method(*member_at(j, "methods"), "piecewise_constant");
    ASSERT_TRUE(mpvo && pc);
    EXPECT_EQ(number_at(*mpvo, "violating_pixels"), violations);
    EXPECT_EQ(number_at(*pc, "image_error.max_abs"), max_abs);
    EXPECT_EQ(number_at(*mpvo, "views"), 3);
    EXPECT_NE(get(views[0], "label").as_string(), get(views[1], "label").as_string());
}

TEST(Bench, OutDirHoldsTheWorstDifferenceImageAndTheCsv) {
    std::string mesh = gen("helix", {"--cells", "3000"}), dir = scratch("out");
    RunResult r =
        run_visorder({"bench", mesh, "--view", "auto:0,1,0.3", "--size", "40x32", "--repeats", "1",
                      "--sorters", "sxmpvo,mpvo", "--integrators", "none", "--out-dir", dir});
    EXPECT_EXIT_CODE(r, 0);
    for (const char* f : {"bench.csv", "worst_diff.png", "worst.png", "oracle.png"})
        EXPECT_TRUE(file_exists(dir + "/" + f)) << f;
    std::string png = read_file(dir + "/worst_diff.png");
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    EXPECT_EQ(read_csv(read_file(dir + "/bench.csv")).size(), 3u);
}

TEST(Bench, NoOracleGivesTimesOnlyAndNoImagesSkipsIntegrators) {
    std::string mesh = small_slabs();
    RunResult a =
        run_visorder({"bench", mesh, "--view", "auto", "--size", "32x32", "--repeats", "1",
                      "--sorters", "sxmpvo", "--integrators", "exact", "--no-oracle", "--json"});
    EXPECT_EXIT_CODE(a, 0);
    Json ja = parse_json(a);
    const Json& sa = member_at(ja, "methods")->as_array().at(0);
    ASSERT_NE(member_at(sa, "violating_pixels"), nullptr);
    ASSERT_NE(member_at(sa, "image_error"), nullptr);
    EXPECT_TRUE(get(sa, "violating_pixels").is_null());
    EXPECT_TRUE(get(sa, "image_error").is_null());
    EXPECT_EQ(member_at(ja, "methods")->as_array().size(), 2u);
    RunResult b = run_visorder({"bench", mesh, "--view", "auto", "--size", "32x32", "--repeats",
                                "1", "--sorters", "sxmpvo", "--no-images", "--json"});
    EXPECT_EXIT_CODE(b, 0);
    Json jb = parse_json(b);
    ASSERT_EQ(member_at(jb, "methods")->as_array().size(), 1u);
    EXPECT_EQ(number_at(member_at(jb, "methods")->as_array()[0], "violating_pixels"), 0);
    EXPECT_GE(number_at(member_at(jb, "per_view")->as_array()[0], "tiny_cells"), 0);
}

TEST(Bench, BadUsageExitsTwo) {
    std::string mesh = small_slabs();
    std::vector<std::vector<std::string>> bad = {
        {"bench", mesh},
        {"bench", mesh, "--view", "auto", "--views", "2"},
        {"bench", mesh, "--view", "auto", "--sorters", "nope"},
        {"bench", mesh, "--view", "auto", "--integrators", "riemann:0"},
        {"bench", mesh, "--view", "auto", "--repeats", "0"},
        {"bench", mesh, "--view", "auto", "--no-images", "--integrators", "exact"},
        {"bench", mesh, "--view", "auto", "--no-oracle", "--out-dir", scratch("o")},
    };
    for (const auto& args : bad) {
        RunResult r = run_visorder(args);
        EXPECT_EXIT_CODE(r, 2);
        EXPECT_NE(r.err.find("bench"), std::string::npos) << r.err;
    }
    EXPECT_EXIT_CODE(run_visorder({"bench", scratch("missing.vtk"), "--view", "auto"}), 3);
}
