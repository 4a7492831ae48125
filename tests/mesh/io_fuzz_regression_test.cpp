// Regression tests for what the libFuzzer targets found in the mesh readers (docs/fuzzing.md):
// each input is the minimized reproducer as a literal, with the outcome the reader must give.
// Undefined behaviour shows up in the ASan + UBSan build (scripts/test), wrong results in both.
#include "io_test_util.h"

#include <gtest/gtest.h>

namespace vo {
namespace {

using testing::expect_input_error;

// fuzz_ucd: node labels INT64_MAX and INT64_MIN. IdMap took them for consecutive labels
// (INT64_MIN - INT64_MAX overflowed to 1) and then could not find INT64_MIN.
TEST(IoFuzzRegression, UcdExtremeNodeLabelsAreNotConsecutive) {
    const std::string inp = "2 1 0 0 0\n"
                            "9223372036854775807 0 0 0\n"
                            "-9223372036854775808 1 0 0\n"
                            "1 0 line 9223372036854775807 -9223372036854775808\n";
    Mesh m = read_ucd(inp, "t.inp");
    EXPECT_EQ(m.num_points(), 2u);
    EXPECT_EQ(m.num_cells(), 0u);
    EXPECT_EQ(m.skipped_cells(), 1);
}

// fuzz_ucd (crash-83b612bc, minimized): the second label minus the first overflowed int64
// (signed overflow, UBSan) while checking whether the labels are consecutive.
TEST(IoFuzzRegression, UcdLabelDifferenceOverflows) {
    const std::string inp = "2 0 0 0 0\n1 0 0 0\n-9223372036854775808 0 1 0\n";
    Mesh m = read_ucd(inp, "t.inp");
    EXPECT_EQ(m.num_points(), 2u);
}

// fuzz_ucd: looking up a label far above consecutive labels starting below zero overflowed
// (id - first) instead of reporting the label as undefined.
TEST(IoFuzzRegression, UcdLookupOfAFarLabelOverflows) {
    const std::string inp = "1 1 0 0 0\n-1 0 0 0\n1 0 pt 9223372036854775807\n";
    expect_input_error([&] { read_ucd(inp, "t.inp"); }, "line 3",
                       "node id 9223372036854775807 is not defined");
}

// fuzz_vtk harness (Mesh::validate after reading; found by reading spread_cell_values, then
// confirmed with fuzz_vtk): two cells with the finite value 1.7e308 share points, and the
// average to points overflowed to infinity (sum before division), failing Mesh::validate's
// "point scalars are finite". Averages of finite values must stay finite and in their range.
TEST(IoFuzzRegression, CellScalarAverageDoesNotOverflow) {
    const std::string vtk = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                            "POINTS 5 double\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n9 9 9\n"
                            "CELLS 2 10\n4 0 1 2 3\n4 0 1 2 3\nCELL_TYPES 2\n10\n10\n"
                            "CELL_DATA 2\nSCALARS s double\n1.7e308 1.7e308\n";
    Mesh m = read_vtk(vtk, "t.vtk");
    m.validate();
    ASSERT_EQ(m.point_scalars.size(), 5u);
    for (double s : m.point_scalars) EXPECT_EQ(s, 1.7e308); // point 4: the mean of all cells
    const std::string inp = "4 2 0 1 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
                            "1 0 tet 1 2 3 4\n2 0 tet 1 2 3 4\n1 1\nm, x\n1 -1.7e308\n2 -1.7e308\n";
    Mesh u = read_ucd(inp, "t.inp");
    u.validate();
    for (double s : u.point_scalars) EXPECT_EQ(s, -1.7e308);
}

} // namespace
} // namespace vo
