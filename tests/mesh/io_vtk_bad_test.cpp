// VTK legacy reader on bad input: every case throws an InputError naming the line, byte or cell
// and what is wrong.
#include "io_test_util.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace vo {
namespace {

using testing::Bytes;
using testing::expect_vtk_error;

// Lines: 1 header, 2 title, 3 ASCII, 4 DATASET, 5 POINTS, 6-9 points, 10 CELLS, 11 the cell,
// 12 CELL_TYPES, 13 the type.
const std::string kTet = testing::one_tet_ascii();

std::string with(std::string s, const std::string& from, const std::string& to) {
    std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}
std::string upto(const std::string& s, const std::string& marker) {
    return s.substr(0, s.find(marker));
}

TEST(IoVtkBad, Header) {
    expect_vtk_error("hello\n", "line 1", "not a VTK legacy file");
    expect_vtk_error("", "line 1", "not a VTK legacy file");
    expect_vtk_error(with(kTet, "4.2", "6.0"), "line 1", "unsupported VTK legacy version '6.0'");
    expect_vtk_error(with(kTet, "4.2", "x.y"), "line 1", "malformed version 'x.y'");
    expect_vtk_error(with(kTet, "ASCII", "UTF8"), "line 3", "must be ASCII or BINARY");
    expect_vtk_error(with(kTet, "UNSTRUCTURED_GRID", "POLYDATA"), "line 4",
                     "dataset type 'POLYDATA' is not supported");
    expect_vtk_error(with(kTet, "DATASET", "DATA"), "line 4", "expected DATASET");
}

TEST(IoVtkBad, TruncatedFiles) {
    expect_vtk_error(upto(kTet, "0 1 0"), "line 5",
                     "12 point coordinates declared, but only 13 bytes remain");
    expect_vtk_error(upto(kTet, " 2 3\nCELL_TYPES"), "line 10", "5 CELLS values declared");
    expect_vtk_error(upto(kTet, " 3\nCELL_TYPES") + "      \n", "line 12",
                     "unexpected end of file: missing CELLS");
    expect_vtk_error(upto(kTet, "CELL_TYPES"), "line 12", "missing CELL_TYPES section");
    expect_vtk_error(upto(kTet, "CELLS"), "line 10", "missing CELLS section");
    expect_vtk_error(upto(kTet, "POINTS"), "line 5", "missing POINTS section");
    expect_vtk_error(upto(kTet, "10\n"), "line 13", "unexpected end of file: missing cell type");
}

TEST(IoVtkBad, Counts) {
    expect_vtk_error(with(kTet, "POINTS 4", "POINTS -4"), "line 5", "point count -4 is negative");
    expect_vtk_error(with(kTet, "POINTS 4", "POINTS 99999999999"), "line 5",
                     "above the limit of 268435456 (Limits::max_points)");
    expect_vtk_error(with(kTet, "POINTS 4", "POINTS 1000"), "line 5",
                     "3000 point coordinates declared, but only");
    expect_vtk_error(with(kTet, "CELLS 1 5", "CELLS 1 -5"), "line 10", "CELLS size -5 is negative");
    expect_vtk_error(with(kTet, "CELLS 1 5", "CELLS 1 99999999999999999999"), "line 10",
                     "malformed CELLS size");
    expect_vtk_error(with(kTet, "CELLS 1 5", "CELLS 2 5"), "line 11",
                     "CELLS size 5 holds only 1 of the 2 cells");
    expect_vtk_error(with(kTet, "CELLS 1 5\n4 0 1 2 3", "CELLS 1 7\n4 0 1 2 3 1 0"), "line 11",
                     "CELLS size 7 is larger than its 1 cells need");
    expect_vtk_error(with(kTet, "CELLS 1 5", "CELLS 3 2"), "line 10",
                     "CELLS size 2 is smaller than the cell count 3");
    expect_vtk_error(with(kTet, "4 0 1 2 3", "9 0 1 2 3"), "cell 0",
                     "point count 9 runs past the CELLS size 5");
    expect_vtk_error(with(kTet, "CELL_TYPES 1", "CELL_TYPES 2"), "line 12",
                     "CELL_TYPES count 2 differs from the 1 cells of CELLS");
    expect_vtk_error(kTet + "POINT_DATA 5\n", "line 14",
                     "POINT_DATA count 5 differs from the 4 points");
    expect_vtk_error(kTet + "CELL_DATA 0\n", "line 14",
                     "CELL_DATA count 0 differs from the 1 cells");
}

TEST(IoVtkBad, Limits) {
    ReadOptions o;
    o.limits.max_bytes = 50;
    expect_vtk_error(kTet, "line 5", "POINTS would need 96 bytes: above the limit of 50 bytes", o);
    o = {};
    o.limits.max_cells = 0;
    expect_vtk_error(kTet, "line 10", "cell count 1 is above the limit of 0 (Limits::max_cells)",
                     o);
    o = {};
    o.limits.max_points = 3;
    expect_vtk_error(kTet, "line 5", "point count 4 is above the limit of 3", o);
}

TEST(IoVtkBad, NonFiniteAndMalformedNumbers) {
    expect_vtk_error(with(kTet, "0 1 0", "0 nan 0"), "line 8", "point 2: non-finite coordinate");
    expect_vtk_error(with(kTet, "0 0 1\n", "0 0 -inf\n"), "line 9", "point 3: non-finite");
    expect_vtk_error(with(kTet, "1 0 0", "1 0 0x"), "line 7", "malformed point coordinate '0x'");
    expect_vtk_error(with(kTet, "1 0 0", "1 0 1e999"), "line 7", "malformed point coordinate");
    expect_vtk_error(with(kTet, "CELLS 1 5", "CELLS 1 five"), "line 10",
                     "malformed CELLS size 'five'");
    expect_vtk_error(with(kTet, "4 0 1 2 3", "4 0 1.5 2 3"), "line 11", "malformed CELLS '1.5'");
    expect_vtk_error(kTet + "POINT_DATA 4\nSCALARS s double\n1 2 nan 4\n", "line 16",
                     "point 2: non-finite value of 's'");
    // A non-finite value in an array that is not the field is fine.
    Mesh m = read_vtk(kTet + "POINT_DATA 4\nVECTORS v double\n0 0 0 nan 0 0 0 0 0 0 0 0\n", "t");
    EXPECT_TRUE(m.point_scalars.empty());
}

TEST(IoVtkBad, CellsAndTypes) {
    expect_vtk_error(with(kTet, "4 0 1 2 3", "4 0 1 2 9"), "cell 0",
                     "point id 9 out of range (4 points)");
    expect_vtk_error(with(kTet, "4 0 1 2 3", "4 0 1 -2 3"), "cell 0", "point id -2 out of range");
    expect_vtk_error(with(kTet, "\n10\n", "\n99\n"), "cell 0", "unknown cell type 99");
    expect_vtk_error(with(kTet, "\n10\n", "\n42\n"), "cell 0", "unknown cell type 42");
    expect_vtk_error(with(kTet, "\n10\n", "\n-3\n"), "cell 0", "unknown cell type -3");
    expect_vtk_error(with(kTet, "CELLS 1 5\n4 0 1 2 3", "CELLS 1 6\n5 0 1 2 3 0"), "cell 0",
                     "a tetra (VTK type 10) cell needs 4 point ids, found 5");
    expect_vtk_error(with(kTet, "\n10\n", "\n3\n"), "cell 0", "needs 2 point ids, found 4");
    expect_vtk_error(with(kTet, "CELLS 1 5\n4 0 1 2 3", "CELLS 1 1\n0"), "cell 0",
                     "needs 4 point ids, found 0");
}

TEST(IoVtkBad, Sections) {
    expect_vtk_error(kTet + "BOGUS 1\n", "line 14", "unknown keyword 'BOGUS'");
    expect_vtk_error(kTet + "POINTS 1 float\n0 0 0\n", "line 14", "second POINTS section");
    expect_vtk_error(kTet + "CELL_TYPES 1\n10\n", "line 14", "second CELL_TYPES section");
    expect_vtk_error(upto(kTet, "CELLS") + "CELL_DATA 1\n", "line 10", "CELL_DATA before CELLS");
    expect_vtk_error(with(kTet, "CELLS", "CELL_TYPES 1\n10\nCELLS"), "line 10",
                     "CELL_TYPES before CELLS");
    expect_vtk_error(with(kTet, "POINTS 4 double", "POINTS 4 quad"), "line 5",
                     "unknown data type 'quad'");
    expect_vtk_error(kTet + "POINT_DATA 4\nFIELD f 1\nnames 1 4 string\na\nb\nc\nd\n", "line 16",
                     "string arrays ('string') are not supported");
    expect_vtk_error(kTet + "POINT_DATA 4\nSCALARS s double 7\n", "line 15",
                     "malformed SCALARS component count '7'");
    expect_vtk_error(kTet + "POINT_DATA 4\nFIELD f 1\na 0 4 double\n", "line 16",
                     "has 0 components");
    expect_vtk_error(kTet + "POINT_DATA 4\nFIELD f 2\na 1 4 double\n1 2 3 4\n", "line 18",
                     "unexpected end of file: missing FIELD array name");
}

const std::string kV5 = "# vtk DataFile Version 5.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                        "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n"
                        "CELLS 3 8\nOFFSETS vtktypeint64\n0 4 8\n"
                        "CONNECTIVITY vtktypeint64\n0 1 2 3 3 2 1 0\nCELL_TYPES 2\n10 10\n";

TEST(IoVtkBad, Version5Layout) {
    EXPECT_EQ(read_vtk(kV5, "t").num_cells(), 2u);
    expect_vtk_error(with(kV5, "0 4 8", "0 4 3"), "cell 1",
                     "offset 3 is below the previous offset 4");
    expect_vtk_error(with(kV5, "0 4 8", "1 4 8"), "line 9", "the first offset must be 0, found 1");
    expect_vtk_error(with(kV5, "0 4 8", "0 4 9"), "cell 1",
                     "offset 9 is beyond the connectivity size 8");
    expect_vtk_error(with(kV5, "0 4 8", "0 4 7"), "line 9",
                     "the last offset 7 differs from the connectivity size 8");
    // Without OFFSETS the classic layout is read: "CELLS 3 8" then needs 3 cells in 8 values.
    expect_vtk_error(with(kV5, "OFFSETS", "OFFSET"), "line 8", "malformed CELLS 'OFFSET'");
    expect_vtk_error(with(kV5, "CONNECTIVITY", "CONN"), "line 10", "expected CONNECTIVITY");
    expect_vtk_error(with(kV5, "OFFSETS vtktypeint64", "OFFSETS float"), "line 8",
                     "offset must have an integer data type");
    expect_vtk_error(with(kV5, "CELLS 3 8", "CELLS 0 8"), "line 7", "CELLS offset count 0");
    expect_vtk_error(with(kV5, "3 2 1 0", "3 2 1 -1"), "cell 1", "point id -1 out of range");
    expect_vtk_error(with(kV5, "3 2 1 0", "3 2 1 3000000000"), "cell 1",
                     "point id 3000000000 out of range");
}

// A binary tetrahedron file, its parts kept to compute byte offsets.
struct BinaryTet {
    Bytes b;
    std::size_t points_at = 0, types_at = 0;
    explicit BinaryTet(double last_coordinate = 1.0, int32_t type = 10) {
        b.text("# vtk DataFile Version 4.2\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\n"
               "POINTS 4 double\n");
        points_at = b.s.size();
        for (double x : {0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0.}) b.be(x);
        b.be(last_coordinate);
        b.text("\nCELLS 1 5\n").be_all<int32_t>({4, 0, 1, 2, 3}).text("\nCELL_TYPES 1\n");
        types_at = b.s.size();
        b.be(type).text("\n");
    }
};

TEST(IoVtkBad, Binary) {
    BinaryTet ok;
    EXPECT_EQ(read_vtk(ok.b.s, "t").num_cells(), 1u);
    expect_vtk_error(ok.b.s.substr(0, ok.points_at + 80), "line 5",
                     "truncated: 12 point coordinates need 96 bytes, only 80 remain");
    const std::size_t count_at = ok.b.s.find("CELL_TYPES 1") + 11;
    expect_vtk_error(ok.b.s.substr(0, ok.types_at + 2), "byte " + std::to_string(count_at),
                     "truncated: 1 cell types need 4 bytes, only 2 remain");
    BinaryTet inf(std::numeric_limits<double>::infinity());
    expect_vtk_error(inf.b.s, "byte " + std::to_string(inf.points_at + 88),
                     "point 3: non-finite coordinate");
    expect_vtk_error(BinaryTet(1.0, -5).b.s, "cell 0", "unknown cell type -5");
    expect_vtk_error(with(ok.b.s, "POINTS 4 double\n", "POINTS 4 double junk\n"), "line 5",
                     "unexpected 'junk' after POINTS");
    std::string no_table = ok.b.s + "POINT_DATA 4\nSCALARS s float\n";
    Bytes values;
    values.be_all<float>({1, 2, 3, 4});
    expect_vtk_error(no_table + values.s, "byte " + std::to_string(no_table.size()),
                     "SCALARS 's' must be followed by LOOKUP_TABLE");
}

TEST(IoVtkBad, BinaryUnsignedOffsetOutOfRange) {
    Bytes b;
    b.text("# vtk DataFile Version 5.1\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 0 float\n\n"
           "CELLS 2 4\nOFFSETS vtktypeuint64\n");
    const std::size_t at = b.s.size();
    b.be<uint64_t>(0).be<uint64_t>(uint64_t{1} << 63).text("\n");
    expect_vtk_error(b.s, "byte " + std::to_string(at + 8), "value out of range");
}

} // namespace
} // namespace vo
