// Issue 11 regressions: meshes and orders a new user hands over. Two tetrahedra that overlap
// without sharing a face (the corner tetrahedron and the same shifted by (0.1, 0.1, 0.1)). `verify`
// printed PASS with an image error of 0.153 and `info` accepted the mesh; now every command that
// can see it says the mesh is invalid, with evidence, and exits 1.
#include "tool.h"

#include <gtest/gtest.h>

using namespace vo;
using namespace vo::test;

namespace {

// The corner tetrahedron (points 0-3) and a second tetrahedron of points 4-7 (`second`, four
// points as VTK text), in one legacy file.
std::string two_tets(const std::string& name, const std::string& second) {
    std::string path = scratch(name);
    write_file(path, "# vtk DataFile Version 3.0\ntwo tets\nASCII\n"
                     "DATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" +
                         second + "CELLS 2 10\n4 0 1 2 3\n4 4 5 6 7\nCELL_TYPES 2\n10\n10\n");
    return path;
}

std::string overlapping_tets() {
    return two_tets("overlap.vtk", "0.1 0.1 0.1\n1.1 0.1 0.1\n0.1 1.1 0.1\n0.1 0.1 1.1\n");
}

// Two tetrahedra that overlap only in a sliver near the corner (1, 0, 0) of the first: no pixel
// centre of a 16x16 view sees it, so the oracle's rays do not; `verify` printed PASS.
std::string corner_overlap() {
    return two_tets("corner_overlap.vtk", "0.999 0.0003 0.0003\n2 0 0\n1 1 0\n1 0 1\n");
}

} // namespace

// The exact mesh check runs by default on small meshes: an overlap the rays miss fails too, with
// the cells and the exterior face as evidence; --no-check leaves only the rays' evidence.
TEST(Overlaps, VerifyChecksTheMeshWhereNoRaySeesTheOverlap) {
    const std::vector<std::string> base = {"verify", corner_overlap(), "--view",
                                           "auto",   "--size",         "16x16"};
    RunResult r = run_visorder(base);
    EXPECT_EXIT_CODE(r, 1);
    EXPECT_NE(r.out.find("FAIL: overlapping cells"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("cells 0 and 1: the exterior face"), std::string::npos) << r.out;
    std::vector<std::string> js = base;
    js.push_back("--json");
    Json j = parse_json(run_visorder(js));
    EXPECT_FALSE(member_at(j, "ok")->as_bool());
    EXPECT_EQ(number_at(j, "overlaps.mesh_check.pairs"), 1);
    std::vector<std::string> skip = base;
    skip.push_back("--no-check");
    RunResult unchecked = run_visorder(skip);
    EXPECT_NE(unchecked.out.find("mesh check                not run"), std::string::npos)
        << unchecked.out;
    skip.push_back("--check");
    EXPECT_EXIT_CODE(run_visorder(skip), 2); // exclusive options
}

TEST(Overlaps, VerifyFailsAndNamesTheCellsAndAPixel) {
    RunResult r = run_visorder({"verify", overlapping_tets(), "--view", "auto"});
    EXPECT_EXIT_CODE(r, 1);
    EXPECT_NE(r.out.find("FAIL: overlapping cells"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("PASS"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("runs inside both cell"), std::string::npos) << r.out;
    RunResult j = run_visorder({"verify", overlapping_tets(), "--view", "auto", "--json"});
    EXPECT_EXIT_CODE(j, 1);
    Json js = parse_json(j);
    EXPECT_FALSE(member_at(js, "ok")->as_bool());
    EXPECT_GT(number_at(js, "overlaps.segment_pairs"), 0);
    const Json* ex = member_at(js, "overlaps.examples");
    ASSERT_TRUE(ex && ex->is_array() && !ex->as_array().empty());
}

TEST(Overlaps, InfoCheckIsExactAndGivesTheTriangle) {
    RunResult plain = run_visorder({"info", overlapping_tets()});
    EXPECT_EXIT_CODE(plain, 0); // no check asked
    RunResult r = run_visorder({"info", overlapping_tets(), "--check", "--json"});
    EXPECT_EXIT_CODE(r, 1);
    Json j = parse_json(r);
    EXPECT_EQ(number_at(j, "overlaps.pairs"), 1);
    RunResult t = run_visorder({"info", overlapping_tets(), "--check"});
    EXPECT_NE(t.out.find("enters the interior of"), std::string::npos) << t.out;
}

TEST(Overlaps, RenderAndBenchReportTheMeshFault) {
    RunResult r = run_visorder(
        {"render", overlapping_tets(), "--view", "auto", "--out", scratch("o.npy"), "--check"});
    EXPECT_EXIT_CODE(r, 1);
    EXPECT_NE(r.err.find("cells overlap"), std::string::npos) << r.err;
    RunResult plain =
        run_visorder({"render", overlapping_tets(), "--view", "auto", "--out", scratch("p.npy")});
    EXPECT_NE(plain.err.find("do not alternate"), std::string::npos) << plain.err;
    RunResult b = run_visorder(
        {"bench", overlapping_tets(), "--view", "auto", "--size", "64x64", "--repeats", "1"});
    EXPECT_EXIT_CODE(b, 1);
    EXPECT_NE(b.err.find("runs inside both cell"), std::string::npos) << b.err;
}

TEST(Overlaps, AValidMeshPassesEverywhere) {
    std::string mesh = scratch("block.vtk");
    EXPECT_EXIT_CODE(run_visorder({"gen", "block", "--split", "five", "--out", mesh}), 0);
    EXPECT_EXIT_CODE(run_visorder({"info", mesh, "--check"}), 0);
    RunResult v = run_visorder({"verify", mesh, "--view", "auto", "--size", "48x48"});
    EXPECT_EXIT_CODE(v, 0);
    EXPECT_NE(v.out.find("mesh check                none (exact"), std::string::npos) << v.out;
    EXPECT_NE(v.out.find("PASS"), std::string::npos);
}

// Issue 11.3: an order of sfepy's bridge mesh as VTK's sorts write it (all 601 cells, the 25
// line cells included) is checked, with the ignored ids said on standard error and in the JSON.
TEST(OrderWithLowerDimensionalCells, VerifyIgnoresAndCountsThem) {
    const std::string mesh = shared_path("bridge3d.vtk");
    if (!file_exists(mesh)) GTEST_SKIP() << "no " << mesh;
    std::string order;
    for (int id = 600; id >= 0; --id) order += std::to_string(id) + "\n";
    const std::string path = scratch("vtk_order.txt");
    write_file(path, order);
    RunResult r = run_visorder({"verify", mesh, "--view", "auto", "--size", "32x32", "--order",
                                path, "--no-images", "--json"});
    EXPECT_TRUE(r.code == 0 || r.code == 1) << r.err; // checked, with or without violations
    EXPECT_NE(r.err.find("25 ids of lower-dimensional cells"), std::string::npos) << r.err;
    EXPECT_EQ(number_at(parse_json(r), "order_skipped_ids"), 25);
}

namespace {

std::string tet_scaled(const std::string& name, double scale, double offset) {
    std::string path = scratch(name);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "# vtk DataFile Version 3.0\nbig\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                  "POINTS 4 double\n%.17g %.17g %.17g\n%.17g %.17g %.17g\n%.17g %.17g %.17g\n"
                  "%.17g %.17g %.17g\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n",
                  offset, offset, offset, scale + offset, offset, offset, offset, scale + offset,
                  offset, offset, offset, scale + offset);
    write_file(path, buf);
    return path;
}

} // namespace

// Issue 11.4: coordinates near 1e300 framed by --view auto gave "key 'eye': non-finite
// coordinate". The framing and the camera no longer overflow there; where the extent itself is
// beyond the double range, the message says so.
TEST(HugeCoordinates, FramedViewsWorkNear1e300AndSayWhatIsWrongBeyond) {
    std::string big = tet_scaled("e300.vtk", 1e300, 1e300);
    RunResult s = run_visorder({"sort", big, "--view", "auto", "--size", "16x16"});
    EXPECT_EXIT_CODE(s, 0);
    RunResult v = run_visorder({"verify", big, "--view", "auto", "--size", "16x16"});
    EXPECT_EXIT_CODE(v, 0);
    std::string huge = tet_scaled("e308.vtk", 1.7e308, -0.8e308);
    RunResult h = run_visorder({"sort", huge, "--view", "auto", "--size", "16x16"});
    EXPECT_EXIT_CODE(h, 3);
    EXPECT_NE(h.err.find("overflows a view framed around it"), std::string::npos) << h.err;
    EXPECT_EQ(h.err.find("non-finite coordinate"), std::string::npos) << h.err;
}

// Issue 11.4: text prints 3-4 significant digits ("max 0.15339547395706177" before); JSON keeps
// every digit.
TEST(Numbers, TextHasFourSignificantDigitsJsonAll) {
    RunResult t = run_visorder({"verify", overlapping_tets(), "--view", "auto", "--size", "64x64"});
    std::size_t at = t.out.find("image error");
    ASSERT_NE(at, std::string::npos) << t.out;
    std::string line = t.out.substr(at, t.out.find('\n', at) - at);
    std::size_t mx = line.find("max ");
    ASSERT_NE(mx, std::string::npos);
    std::string number = line.substr(mx + 4, line.find(',', mx) - mx - 4);
    int digits = 0;
    for (char c : number) digits += c >= '0' && c <= '9' ? 1 : 0;
    EXPECT_LE(digits, 5) << line; // "0.1534": four significant digits and the leading zero
    RunResult j =
        run_visorder({"verify", overlapping_tets(), "--view", "auto", "--size", "64x64", "--json"});
    double max_abs = number_at(parse_json(j), "image_error.max_abs");
    EXPECT_NE(max_abs, std::strtod(number.c_str(), nullptr)); // the JSON value is not rounded
    EXPECT_NEAR(max_abs, std::strtod(number.c_str(), nullptr), 1e-3 * max_abs);
}
