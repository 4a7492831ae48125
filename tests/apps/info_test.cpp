// visorder info: end-to-end on real, committed and generated meshes.
#include "tool.h"

using namespace vo;
using namespace vo::test;

TEST(Info, SpxFiguresAsJson) {
    std::string spx = shared_path("spx.inp");
    if (!file_exists(spx)) GTEST_SKIP() << spx << " is absent";
    RunResult r = run_visorder({"info", spx, "--json"});
    EXPECT_EXIT_CODE(r, 0);
    Json j = parse_json(r);
    EXPECT_EQ(number_at(j, "cells.volume"), 12936);
    EXPECT_EQ(number_at(j, "cells.by_type.tetra"), 12936);
    EXPECT_EQ(number_at(j, "points"), 2896);
    EXPECT_EQ(number_at(j, "degenerate.count"), 1);
    const Json* first = member_at(j, "degenerate.first_ids");
    ASSERT_TRUE(first && first->is_array() && first->as_array().size() == 1);
    EXPECT_EQ(first->as_array()[0].as_number(), 0); // the file's cell 1 in UCD numbering
    EXPECT_GT(number_at(j, "reoriented.count"), 0);
    EXPECT_EQ(number_at(j, "faces.exterior"), 2762);
    EXPECT_EQ(number_at(j, "components"), 1);
    EXPECT_FALSE(member_at(j, "convex")->as_bool());
    EXPECT_EQ(member_at(j, "scalar.name")->as_string(), "density");
    EXPECT_EQ(number_at(j, "scalar.min"), 0.2);
    EXPECT_EQ(number_at(j, "scalar.max"), 1.0);
    EXPECT_GE(number_at(j, "times_s.topology"), 0);
}

TEST(Info, SpxAsText) {
    std::string spx = shared_path("spx.inp");
    if (!file_exists(spx)) GTEST_SKIP() << spx << " is absent";
    RunResult r = run_visorder({"info", spx});
    EXPECT_EXIT_CODE(r, 0);
    EXPECT_NE(r.out.find("12,936: 12,936 tetra"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("degenerate cells          1 (ids 0)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("2,762 exterior"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("[0.2, 1]"), std::string::npos) << r.out;
}

TEST(Info, SkippedCellsAreCountedAndNoticed) {
    RunResult r = run_visorder({"info", source_path("meshes/mixed_cells.vtk"), "--json"});
    EXPECT_EXIT_CODE(r, 0);
    Json j = parse_json(r);
    EXPECT_EQ(number_at(j, "cells.volume"), 4);
    EXPECT_EQ(number_at(j, "cells.file_cells"), 5);
    EXPECT_EQ(number_at(j, "skipped.total"), 1);
    EXPECT_EQ(number_at(j, "skipped.by_vtk_type.5"), 1); // one triangle
    EXPECT_EQ(number_at(j, "components"), 1);
    EXPECT_NE(r.err.find("skipped 1 cells of type triangle"), std::string::npos) << r.err;
}

TEST(Info, CommittedMeshes) {
    for (const char* m :
         {"meshes/two_tets.vtk", "meshes/mixed_cells.vtk", "meshes/cube_tets.node"}) {
        RunResult r = run_visorder({"info", source_path(m), "--json"});
        EXPECT_EXIT_CODE(r, 0);
        Json j = parse_json(r);
        EXPECT_GT(number_at(j, "cells.volume"), 0) << m;
        EXPECT_EQ(number_at(j, "degenerate.count"), 0) << m;
    }
    RunResult cube = run_visorder({"info", source_path("meshes/cube_tets.ele"), "--json"});
    EXPECT_EXIT_CODE(cube, 0);
    Json j = parse_json(cube);
    EXPECT_EQ(number_at(j, "cells.volume"), 6);
    EXPECT_TRUE(member_at(j, "convex")->as_bool());
    EXPECT_EQ(number_at(j, "faces.exterior"), 12);
}

TEST(Info, ConstantFieldIsSaid) {
    std::string cyl = shared_path("cylinder.vtk");
    if (!file_exists(cyl)) GTEST_SKIP() << cyl << " is absent";
    // cylinder.vtk has a cell scalar only: it is spread to points, so pick a name that does
    // not exist to check the message, and the default to check the averaging note.
    RunResult r = run_visorder({"info", cyl, "--json"});
    EXPECT_EXIT_CODE(r, 0);
    Json j = parse_json(r);
    EXPECT_NE(member_at(j, "scalar.note")->as_string().find("averaged"), std::string::npos);
    write_file(scratch("plain.vtk"),
               "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
               "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n");
    RunResult p = run_visorder({"info", scratch("plain.vtk")});
    EXPECT_EXIT_CODE(p, 0);
    EXPECT_NE(p.out.find("constant field"), std::string::npos) << p.out;
}
