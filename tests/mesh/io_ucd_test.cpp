// AVS UCD reader: node labels, every cell type (pyramid apex moved last), data sections, the
// field choice, and each kind of bad input.
#include "io_test_util.h"

#include <gtest/gtest.h>

namespace vo {
namespace {

using testing::expect_input_error;

// Lines 1-2 comments, 3 header, 4-12 nodes, 13-17 cells, 18 component line, 19-20 labels,
// 21-29 node data, 30 cell component line, 31 label, 32-36 cell data.
const std::string kUcd =
    "# a UCD file\n# with comments\n"
    "9 5 4 1 0\n"
    "10 0 0 0\n20 1 0 0\n30 0 1 0\n40 0 0 1\n50 1 1 0\n60 1 1 1\n70 0 1 1\n80 1 0 1\n90 2 2 2\n"
    "1 1 tet 10 20 30 40\n"
    "2 1 pyr 40 10 20 50 30\n"
    "3 2 tri 10 20 30\n"
    "4 1 prism 10 20 30 40 80 70\n"
    "5 1 hex 10 20 50 30 40 80 60 70\n"
    "2 3 1\nvelocity, m/s\ntemp, K\n"
    "10 0 0 0 1.5\n20 0 0 0 2.5\n30 0 0 0 3.5\n40 0 0 0 4.5\n50 0 0 0 5.5\n"
    "60 0 0 0 6.5\n70 0 0 0 7.5\n80 0 0 0 8.5\n90 0 0 0 9.5\n"
    "1 1\nmat,\n1 2\n2 2\n3 100\n4 2\n5 2\n";

void expect_ucd_error(const std::string& s, const std::string& where, const std::string& what,
                      const ReadOptions& o = {}) {
    expect_input_error([&] { read_ucd(s, "t.inp", o); }, where, what);
}

std::string with(std::string s, const std::string& from, const std::string& to) {
    std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

TEST(IoUcd, ReadsEveryCellTypeWithLabels) {
    Mesh m = read_ucd(kUcd, "t.inp");
    m.validate();
    ASSERT_EQ(m.num_points(), 9u);
    EXPECT_EQ(m.points[8], (Vec3{2, 2, 2}));
    EXPECT_EQ(m.cell_types, (std::vector<CellType>{CellType::tetra, CellType::pyramid,
                                                   CellType::wedge, CellType::hexahedron}));
    EXPECT_EQ(m.file_cell_ids, (std::vector<int64_t>{0, 1, 3, 4}));
    EXPECT_EQ(m.file_cell_count, 5);
    EXPECT_EQ(m.skipped_by_vtk_type, (std::map<int, int64_t>{{5, 1}}));
    auto pyr = m.cell(1); // UCD apex 40 first -> VTK base 10 20 50 30, apex 40 last
    EXPECT_EQ(std::vector<int32_t>(pyr.begin(), pyr.end()), (std::vector<int32_t>{0, 1, 4, 2, 3}));
    auto hex = m.cell(3);
    EXPECT_EQ(std::vector<int32_t>(hex.begin(), hex.end()),
              (std::vector<int32_t>{0, 1, 4, 2, 3, 7, 5, 6}));
    EXPECT_EQ(m.scalar_name, "temp"); // velocity has 3 components
    EXPECT_EQ(m.point_scalars[0], 1.5);
    EXPECT_EQ(m.point_scalars[8], 9.5);
}

TEST(IoUcd, NamedCellScalarIsSpread) {
    ReadOptions o;
    o.scalar = "mat";
    Mesh m = read_ucd(kUcd, "t.inp", o);
    EXPECT_EQ(m.scalar_note, "cell scalar 'mat' averaged to points");
    EXPECT_EQ(m.point_scalars[0], 2.0); // the skipped triangle's 100 does not count
    EXPECT_EQ(m.point_scalars[8], 2.0); // used by no volume cell: the mean over the cells
    o.scalar = "velocity";
    expect_ucd_error(kUcd, "line 19", "array 'velocity' has 3 components", o);
}

TEST(IoUcd, NoDataMeansConstantField) {
    std::string s = "4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 0 tet 1 2 3 4\n";
    Mesh m = read_ucd(s, "t.inp");
    EXPECT_TRUE(m.point_scalars.empty());
    EXPECT_EQ(m.num_cells(), 1u);
}

TEST(IoUcd, ArbitraryNodeLabels) {
    std::string s = "4 1 0 0 0\n7 0 0 0\n-3 1 0 0\n1000000000000 0 1 0\n5 0 0 1\n"
                    "1 0 tet 5 1000000000000 -3 7\n";
    Mesh m = read_ucd(s, "t.inp");
    auto c = m.cell(0);
    EXPECT_EQ(std::vector<int32_t>(c.begin(), c.end()), (std::vector<int32_t>{3, 2, 1, 0}));
}

TEST(IoUcdBad, Header) {
    expect_ucd_error("# only a comment\n", "line 2", "unexpected end of file: missing the header");
    expect_ucd_error(with(kUcd, "9 5 4 1 0", "9 5 4 1"), "line 3",
                     "the header must hold 5 numbers");
    expect_ucd_error(with(kUcd, "9 5 4 1 0", "9 -5 4 1 0"), "line 3", "cell count -5 is negative");
    expect_ucd_error(with(kUcd, "9 5 4 1 0", "9 5 x 1 0"), "line 3",
                     "malformed point data size 'x'");
    expect_ucd_error(with(kUcd, "9 5 4 1 0", "9000 5 4 1 0"), "line 3", "9000 nodes declared");
    expect_ucd_error(with(kUcd, "9 5 4 1 0", "99999999999 5 4 1 0"), "line 3",
                     "point count 99999999999 is above the limit");
    ReadOptions o;
    o.limits.max_bytes = 100;
    expect_ucd_error(kUcd, "line 3", "nodes would need 288 bytes: above the limit of 100", o);
}

TEST(IoUcdBad, Nodes) {
    expect_ucd_error(with(kUcd, "20 1 0 0", "20 1 0"), "line 5", "a node line holds 'id x y z'");
    expect_ucd_error(with(kUcd, "20 1 0 0", "20 1 nan 0"), "line 5", "non-finite coordinate 'nan'");
    expect_ucd_error(with(kUcd, "20 1 0 0", "20 1 0 0.0.0"), "line 5", "malformed coordinate");
    expect_ucd_error(with(kUcd, "20 1 0 0", "10 1 0 0"), "node 1", "duplicate node id 10");
}

TEST(IoUcdBad, Cells) {
    expect_ucd_error(with(kUcd, "1 1 tet", "1 1 tetra"), "line 13",
                     "unknown UCD cell type 'tetra'");
    expect_ucd_error(with(kUcd, "tet 10 20 30 40", "tet 10 20 30 99"), "line 13",
                     "node id 99 is not defined (cell 0)");
    expect_ucd_error(with(kUcd, "tet 10 20 30 40", "tet 10 20 30"), "line 13",
                     "a tet cell needs 4 node ids, found 3");
    expect_ucd_error(with(kUcd, "3 2 tri 10 20 30", "3 2"), "line 15", "a cell line holds");
    expect_ucd_error(kUcd.substr(0, kUcd.find("5 1 hex")), "line 17",
                     "unexpected end of file: missing cell 4 of 5");
}

TEST(IoUcdBad, DataSections) {
    expect_ucd_error(with(kUcd, "2 3 1\n", "2 3 2\n"), "line 18", "component sizes add up to 5");
    expect_ucd_error(with(kUcd, "2 3 1\n", "3 3 1\n"), "line 18", "the component line must hold");
    expect_ucd_error(with(kUcd, "20 0 0 0 2.5", "21 0 0 0 2.5"), "line 22", "id 21 is not defined");
    expect_ucd_error(with(kUcd, "20 0 0 0 2.5", "10 0 0 0 2.5"), "line 22",
                     "second data line for id 10");
    expect_ucd_error(with(kUcd, "20 0 0 0 2.5", "20 0 0 0 inf"), "line 22",
                     "non-finite value of 'temp'");
    expect_ucd_error(with(kUcd, "20 0 0 0 2.5", "20 0 0 0"), "line 22",
                     "a data line holds an id and 4 values");
    expect_ucd_error(with(kUcd, "20 0 0 0 2.5", "20 0 0 0 2,5"), "line 22",
                     "malformed value '2,5'");
    expect_ucd_error(kUcd + "6 2\n", "line 37", "unexpected content after the last section");
}

} // namespace
} // namespace vo
