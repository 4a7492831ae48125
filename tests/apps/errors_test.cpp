// Exit codes and messages of the command line: usage (2), invalid input (3), help, version.
#include "tool.h"

using namespace vo;
using namespace vo::test;

namespace {

std::string two_tets() {
    return source_path("meshes/two_tets.vtk");
}

void expect_one_line_then_hint(const RunResult& r, const std::string& hint) {
    EXPECT_EQ(r.err.rfind("visorder: ", 0), 0u) << r.err;
    std::size_t nl = r.err.find('\n');
    ASSERT_NE(nl, std::string::npos);
    EXPECT_EQ(r.err.substr(nl + 1), "Try '" + hint + "'.\n");
    EXPECT_EQ(r.out, "");
}

} // namespace

TEST(Errors, UnknownCommandAndMissingCommand) {
    RunResult r = run_visorder({"srot", two_tets()});
    EXPECT_EXIT_CODE(r, 2);
    expect_one_line_then_hint(r, "visorder --help");
    EXPECT_NE(r.err.find("unknown command 'srot'"), std::string::npos);
    EXPECT_EXIT_CODE(run_visorder({}), 2);
    EXPECT_EXIT_CODE(run_visorder({"--bogus"}), 2);
}

TEST(Errors, UnknownOptionPointsToTheCommandsHelp) {
    RunResult r = run_visorder({"info", two_tets(), "--bogus"});
    EXPECT_EXIT_CODE(r, 2);
    expect_one_line_then_hint(r, "visorder info --help");
    EXPECT_NE(r.err.find("unknown option '--bogus'"), std::string::npos);
    EXPECT_EXIT_CODE(run_visorder({"info"}), 2);
    EXPECT_EXIT_CODE(run_visorder({"info", two_tets(), two_tets()}), 2);
}

TEST(Errors, MissingMeshIsInvalidInput) {
    RunResult r = run_visorder({"info", scratch("absent.vtk")});
    EXPECT_EXIT_CODE(r, 3);
    EXPECT_EQ(r.err.rfind("visorder: ", 0), 0u);
    EXPECT_NE(r.err.find("absent.vtk"), std::string::npos);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

TEST(Errors, MalformedMeshNamesTheLine) {
    write_file(scratch("bad.vtk"),
               "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
               "POINTS 4 double\n0 0 0 1 0 0 0 1 0\n");
    RunResult r = run_visorder({"info", scratch("bad.vtk")});
    EXPECT_EXIT_CODE(r, 3);
    EXPECT_NE(r.err.find("bad.vtk"), std::string::npos) << r.err;
}

TEST(Errors, ThreeCellsOnOneFaceIsInvalidInput) {
    // Three tetrahedra on the face (0 1 2): not a valid mesh for the topology.
    write_file(scratch("fan.vtk"),
               "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
               "POINTS 6 double\n0 0 0 1 0 0 0 1 0 0 0 1 0 0 -1 0.2 0.2 2\n"
               "CELLS 3 15\n4 0 1 2 3\n4 0 2 1 4\n4 0 1 2 5\nCELL_TYPES 3\n10 10 10\n");
    RunResult r = run_visorder({"info", scratch("fan.vtk")});
    EXPECT_EXIT_CODE(r, 3);
    EXPECT_NE(r.err.find("fan.vtk"), std::string::npos) << r.err;
}

TEST(Errors, BadViewJsonNamesTheKey) {
    std::string view = scratch("view.json");
    write_file(view, R"({"width": 64, "height": 64, "eye": [0, 0], "target": [0, 0, 0]})");
    RunResult r = run_visorder({"sort", two_tets(), "--view", view});
    EXPECT_EXIT_CODE(r, 3);
    EXPECT_NE(r.err.find(view), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("key 'eye'"), std::string::npos) << r.err;
    RunResult inline_bad = run_visorder(
        {"sort", two_tets(), "--view",
         R"({"width": 64, "height": 64, "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 200})"});
    EXPECT_EXIT_CODE(inline_bad, 3);
    EXPECT_NE(inline_bad.err.find("fovy_deg"), std::string::npos) << inline_bad.err;
    RunResult syntax = run_visorder({"sort", two_tets(), "--view", "{\"width\": 64,"});
    EXPECT_EXIT_CODE(syntax, 3);
    EXPECT_NE(syntax.err.find("line 1"), std::string::npos) << syntax.err;
    EXPECT_EXIT_CODE(run_visorder({"sort", two_tets(), "--view", scratch("absent.json")}), 3);
    RunResult unknown = run_visorder(
        {"sort", two_tets(), "--view",
         R"({"width": 64, "height": 64, "eye": [0, 0, 5], "target": [0, 0, 0], "zoom": 2})"});
    EXPECT_EXIT_CODE(unknown, 3);
    EXPECT_NE(unknown.err.find("key 'zoom'"), std::string::npos) << unknown.err;
}

TEST(Errors, HelpOnEveryCommandHasExamples) {
    RunResult top = run_visorder({"--help"});
    EXPECT_EXIT_CODE(top, 0);
    for (const char* cmd : {"info", "gen", "sort", "cycles", "view"}) {
        EXPECT_NE(top.out.find(std::string("  ") + cmd), std::string::npos) << cmd;
        RunResult r = run_visorder({cmd, "--help"});
        EXPECT_EXIT_CODE(r, 0);
        EXPECT_EQ(r.out.rfind(std::string("usage: visorder ") + cmd, 0), 0u) << r.out;
        EXPECT_NE(r.out.find("examples:"), std::string::npos) << cmd;
    }
    RunResult v = run_visorder({"--version"});
    EXPECT_EXIT_CODE(v, 0);
    EXPECT_EQ(v.out.rfind("visorder ", 0), 0u);
}

TEST(Errors, ViewCommand) {
    RunResult r =
        run_visorder({"view", two_tets(), "--dir", "0,0,1", "--ortho", "--size", "30x20"});
    EXPECT_EXIT_CODE(r, 0);
    Json j = parse_json(r);
    EXPECT_EQ(member_at(j, "projection")->as_string(), "orthographic");
    EXPECT_GT(number_at(j, "ortho_height"), 0);
    EXPECT_EQ(number_at(j, "width"), 30);
    EXPECT_EXIT_CODE(run_visorder({"view", two_tets(), "--fov", "0"}), 2);
    EXPECT_EXIT_CODE(run_visorder({"view", two_tets(), "--dir", "0,0,0"}), 2);
    EXPECT_EXIT_CODE(run_visorder({"view", two_tets(), "--ortho", "--fov", "20"}), 2);
}

TEST(Errors, ResourceLimits) {
    // More points than Limits::max_points: refused before allocating.
    RunResult huge = run_visorder({"gen", "slabs", "--nx", "4000", "--ny", "4000", "--nz", "4000",
                                   "--out", scratch("huge.vtk")});
    EXPECT_EXIT_CODE(huge, 4);
    RunResult pixels =
        run_visorder({"sort", two_tets(), "--view", "auto", "--size", "16000x16000"});
    EXPECT_EXIT_CODE(pixels, 4);
    EXPECT_NE(pixels.err.find("--size"), std::string::npos) << pixels.err;
}

// An allocation failure (std::bad_alloc) is exit 4 with one line, never a crash, and leaves no
// partial output file.
TEST(Errors, OutOfMemoryIsExitFour) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer needs more address space than the limit";
#endif
    std::string out = scratch("slabs.vtk");
    RunResult r = run_visorder_limited(60000, {"gen", "slabs", "--nx", "50", "--ny", "50", "--nz",
                                               "100", "--gaps", "5", "--out", out});
    EXPECT_EXIT_CODE(r, 4);
    EXPECT_EQ(r.err, "visorder: out of memory\n");
    EXPECT_FALSE(file_exists(out));
}
