// visorder cycles: cyclic views of the sticks, the summary, the VTK of the cyclic cells.
#include "tool.h"

using namespace vo;
using namespace vo::test;

namespace {

std::string sticks() {
    std::string out = scratch("sticks.vtk");
    EXPECT_EXIT_CODE(run_visorder({"gen", "sticks", "--out", out}), 0);
    return out;
}

} // namespace

// The Fibonacci directions of 12 views include two within the cone of directions near the
// vertical from which the sticks overlap cyclically (4 or 8 views do not come that close).
TEST(Cycles, SticksOverASphereOfViews) {
    std::string mesh = sticks(), vtk = scratch("cyclic.vtk");
    RunResult r = run_visorder(
        {"cycles", mesh, "--views", "12", "--size", "128x128", "--out-vtk", vtk, "--json"});
    EXPECT_EXIT_CODE(r, 1);
    Json j = parse_json(r);
    EXPECT_EQ(number_at(j, "views_total"), 24);
    double cyclic = number_at(j, "cyclic_views");
    EXPECT_GE(cyclic, 1);
    EXPECT_EQ(number_at(j, "cells_in_cycles"), 3);
    int counted = 0;
    for (const Json& v : member_at(j, "views")->as_array()) {
        if (!v.find("cyclic")->as_bool()) continue;
        ++counted;
        for (const Json& c : v.find("cycles")->as_array())
            EXPECT_TRUE(c.find("verified")->as_bool());
    }
    EXPECT_EQ(counted, cyclic);
    const Json* top = member_at(j, "top_cells");
    ASSERT_TRUE(top && top->as_array().size() == 3u);
    EXPECT_EQ(top->as_array()[0].find("views")->as_number(),
              cyclic); // every cell in every cyclic view

    // The VTK file holds the three cells with their arrays; info reads it.
    RunResult info = run_visorder({"info", vtk, "--scalar", "cycle_views", "--json"});
    EXPECT_EXIT_CODE(info, 0);
    Json ij = parse_json(info);
    EXPECT_EQ(number_at(ij, "cells.volume"), 3);
    EXPECT_EQ(member_at(ij, "scalar.name")->as_string(), "cycle_views");
    EXPECT_EQ(number_at(ij, "scalar.max"), cyclic);
    RunResult ids = run_visorder({"info", vtk, "--scalar", "file_cell_id", "--json"});
    EXPECT_EXIT_CODE(ids, 0);
    EXPECT_EQ(number_at(parse_json(ids), "scalar.max"), 2);
}

TEST(Cycles, TextReportAndSingleView) {
    std::string mesh = sticks();
    RunResult r = run_visorder({"cycles", mesh, "--view", "auto:0,0,1", "--size", "96x96"});
    EXPECT_EXIT_CODE(r, 1);
    EXPECT_NE(r.out.find("CYCLIC"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("cyclic views              1 of 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("top cells"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("exterior triangle ("), std::string::npos) << r.out;
}

TEST(Cycles, AcyclicMeshExitsZero) {
    std::string vtk = scratch("none.vtk");
    RunResult r = run_visorder({"cycles", source_path("meshes/mixed_cells.vtk"), "--views", "3",
                                "--size", "64x64", "--out-vtk", vtk, "--json"});
    EXPECT_EXIT_CODE(r, 0);
    Json j = parse_json(r);
    EXPECT_EQ(number_at(j, "views_total"), 6);
    EXPECT_EQ(number_at(j, "cyclic_views"), 0);
    EXPECT_EQ(number_at(j, "cells_in_cycles"), 0);
    RunResult info = run_visorder({"info", vtk, "--json"}); // a file with no cells
    EXPECT_EXIT_CODE(info, 0);
    EXPECT_EQ(number_at(parse_json(info), "cells.volume"), 0);
}

TEST(Cycles, ProgressLineOnRequest) {
    RunResult r = run_visorder({"cycles", source_path("meshes/two_tets.vtk"), "--views", "2",
                                "--size", "32x32", "--progress"});
    EXPECT_EXIT_CODE(r, 0);
    EXPECT_NE(r.err.find("\rcycles: view 1/4"), std::string::npos) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.back(), '\n');
    RunResult quiet = run_visorder(
        {"cycles", source_path("meshes/two_tets.vtk"), "--views", "2", "--size", "32x32"});
    EXPECT_EQ(quiet.err, ""); // not a terminal
}

TEST(Cycles, Errors) {
    std::string mesh = source_path("meshes/two_tets.vtk");
    EXPECT_EXIT_CODE(run_visorder({"cycles", mesh, "--view", "auto", "--views", "4"}), 2);
    EXPECT_EXIT_CODE(run_visorder({"cycles", mesh, "--views", "0"}), 2);
    EXPECT_EXIT_CODE(run_visorder({"cycles", mesh, "--views", "four"}), 2);
    EXPECT_EXIT_CODE(run_visorder({"cycles", mesh, "--view", "{\"width\": 8}"}), 3);
    EXPECT_EXIT_CODE(run_visorder({"cycles", scratch("absent.vtk")}), 3);
}
