// VTK legacy reader on well-formed input: the four layouts (ASCII/BINARY x classic/5.1) of one
// mixed mesh, skipped cells and file ids, voxels, attributes and FIELD arrays, METADATA, the
// choice of the rendered field.
#include "io_test_util.h"

#include <gtest/gtest.h>
#include <sstream>
#include <vector>

namespace vo {
namespace {

using testing::Bytes;
using testing::expect_vtk_error;

// One mesh of every cell kind: tet, line, hex, triangle, wedge, pyramid, voxel, vertex, polygon.
struct Fixture {
    std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 2, 0, 0, 3, 0, 0,
                               3, 1, 0, 2, 1, 0, 2, 0, 1, 3, 0, 1, 3, 1, 1, 2, 1, 1};
    std::vector<int64_t> offsets = {0, 4, 6, 14, 17, 23, 28, 36, 37, 41};
    std::vector<int64_t> conn = {0, 1,  2, 3, 0, 1, 4, 5, 6, 7, 8, 9, 10, 11, 0,  1, 2, 4, 5, 6, 8,
                                 9, 10, 4, 5, 6, 7, 3, 4, 5, 7, 6, 8, 9,  11, 10, 3, 0, 1, 2, 3};
    std::vector<int32_t> types = {10, 3, 12, 5, 13, 14, 11, 1, 7};
    std::vector<double> scalar = {0.5, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
    std::size_t npoints() const { return xyz.size() / 3; }
    std::size_t ncells() const { return types.size(); }
};

std::string header(const std::string& version, bool binary) {
    return "# vtk DataFile Version " + version + "\nfixture\n" + (binary ? "BINARY" : "ASCII") +
           "\nDATASET UNSTRUCTURED_GRID\n";
}

template <class T>
std::string join(const std::vector<T>& v) {
    std::ostringstream s;
    s.precision(17);
    for (const T& x : v) s << x << ' ';
    return s.str() + "\n";
}

std::string ascii(const Fixture& f, bool v5) {
    std::string s = header(v5 ? "5.1" : "4.2", false);
    s += "POINTS " + std::to_string(f.npoints()) + " double\n" + join(f.xyz);
    if (v5) {
        s += "CELLS " + std::to_string(f.offsets.size()) + " " + std::to_string(f.conn.size()) +
             "\nOFFSETS vtktypeint64\n" + join(f.offsets) + "CONNECTIVITY vtktypeint64\n" +
             join(f.conn);
    } else {
        std::vector<int64_t> cells;
        for (std::size_t c = 0; c < f.ncells(); ++c) {
            cells.push_back(f.offsets[c + 1] - f.offsets[c]);
            for (int64_t i = f.offsets[c]; i < f.offsets[c + 1]; ++i) cells.push_back(f.conn[i]);
        }
        s += "CELLS " + std::to_string(f.ncells()) + " " + std::to_string(cells.size()) + "\n" +
             join(cells);
    }
    s += "CELL_TYPES " + std::to_string(f.ncells()) + "\n" + join(f.types);
    s += "POINT_DATA " + std::to_string(f.npoints()) + "\nSCALARS temp double 1\n" +
         "LOOKUP_TABLE default\n" + join(f.scalar);
    return s;
}

// BINARY; classic cells are int32; v5 offsets/connectivity as int64 or int32; points float or
// double (the fixture's coordinates are exact in float).
std::string binary(const Fixture& f, bool v5, bool wide, bool float_points) {
    Bytes b;
    b.text(header(v5 ? "5.1" : "3.0", true));
    b.text("POINTS " + std::to_string(f.npoints()) + (float_points ? " float\n" : " double\n"));
    for (double x : f.xyz) float_points ? b.be(static_cast<float>(x)) : b.be(x);
    b.text("\n");
    if (v5) {
        b.text("CELLS " + std::to_string(f.offsets.size()) + " " + std::to_string(f.conn.size()));
        const char* t = wide ? " vtktypeint64\n" : " vtktypeint32\n";
        b.text(std::string("\nOFFSETS") + t);
        for (int64_t o : f.offsets) wide ? b.be(o) : b.be(static_cast<int32_t>(o));
        b.text(std::string("\nCONNECTIVITY") + t);
        for (int64_t o : f.conn) wide ? b.be(o) : b.be(static_cast<int32_t>(o));
    } else {
        b.text("CELLS " + std::to_string(f.ncells()) + " " +
               std::to_string(f.conn.size() + f.ncells()) + "\n");
        for (std::size_t c = 0; c < f.ncells(); ++c) {
            b.be(static_cast<int32_t>(f.offsets[c + 1] - f.offsets[c]));
            for (int64_t i = f.offsets[c]; i < f.offsets[c + 1]; ++i)
                b.be(static_cast<int32_t>(f.conn[i]));
        }
    }
    b.text("\nCELL_TYPES " + std::to_string(f.ncells()) + "\n");
    for (int32_t t : f.types) b.be(t);
    b.text("\nPOINT_DATA " + std::to_string(f.npoints()) +
           "\nSCALARS temp float 1\nLOOKUP_TABLE default\n");
    for (double x : f.scalar) b.be(static_cast<float>(x));
    b.text("\n");
    return b.s;
}

void expect_fixture_mesh(const Mesh& m) {
    m.validate();
    ASSERT_EQ(m.num_points(), 12u);
    EXPECT_EQ(m.points[7], (Vec3{2, 1, 0}));
    ASSERT_EQ(m.num_cells(), 5u);
    EXPECT_EQ(m.cell_types,
              (std::vector<CellType>{CellType::tetra, CellType::hexahedron, CellType::wedge,
                                     CellType::pyramid, CellType::hexahedron}));
    EXPECT_EQ(m.file_cell_ids, (std::vector<int64_t>{0, 2, 4, 5, 6}));
    EXPECT_EQ(m.file_cell_count, 9);
    EXPECT_EQ(m.skipped_by_vtk_type, (std::map<int, int64_t>{{1, 1}, {3, 1}, {5, 1}, {7, 1}}));
    EXPECT_EQ(m.skipped_cells(), 4);
    auto pyr = m.cell(3);
    EXPECT_EQ(std::vector<int32_t>(pyr.begin(), pyr.end()), (std::vector<int32_t>{4, 5, 6, 7, 3}));
    auto voxel = m.cell(4); // voxel 4 5 7 6 8 9 11 10 -> hexahedron 4 5 6 7 8 9 10 11
    EXPECT_EQ(std::vector<int32_t>(voxel.begin(), voxel.end()),
              (std::vector<int32_t>{4, 5, 6, 7, 8, 9, 10, 11}));
    EXPECT_EQ(m.scalar_name, "temp");
    EXPECT_EQ(m.point_scalars, Fixture{}.scalar);
    EXPECT_EQ(m.notices.size(), 5u); // four skipped types, one voxel conversion
    EXPECT_EQ(m.source, "t.vtk");
}

TEST(IoVtk, AsciiClassicLayout) {
    expect_fixture_mesh(read_vtk(ascii(Fixture{}, false), "t.vtk"));
}
TEST(IoVtk, AsciiVersion5Layout) {
    expect_fixture_mesh(read_vtk(ascii(Fixture{}, true), "t.vtk"));
}
TEST(IoVtk, BinaryClassicLayoutFloatPoints) {
    expect_fixture_mesh(read_vtk(binary(Fixture{}, false, false, true), "t.vtk"));
}
TEST(IoVtk, BinaryVersion5Int64) {
    expect_fixture_mesh(read_vtk(binary(Fixture{}, true, true, false), "t.vtk"));
}
TEST(IoVtk, BinaryVersion5Int32) {
    expect_fixture_mesh(read_vtk(binary(Fixture{}, true, false, true), "t.vtk"));
}

TEST(IoVtk, NoSkippedCellsMeansIdentityFileIds) {
    Mesh m = read_vtk(testing::one_tet_ascii(), "t.vtk");
    m.validate();
    EXPECT_TRUE(m.file_cell_ids.empty());
    EXPECT_EQ(m.file_cell_count, 1);
    EXPECT_TRUE(m.point_scalars.empty());
    EXPECT_EQ(m.scalar_note, "no scalar in the file: constant field");
    EXPECT_TRUE(m.notices.empty());
}

TEST(IoVtk, Version2AndCrLfAndLowercaseKeywords) {
    std::string s = "# vtk DataFile Version 2.0\r\nt\r\nascii\r\ndataset unstructured_grid\r\n"
                    "points 4 float\r\n0 0 0 1 0 0\r\n0 1 0 0 0 1\r\ncells 1 5\r\n4 0 1 2 3\r\n"
                    "cell_types 1\r\n10\r\n";
    Mesh m = read_vtk(s, "t.vtk");
    EXPECT_EQ(m.num_cells(), 1u);
    EXPECT_EQ(m.points[3], (Vec3{0, 0, 1}));
}

const std::string kTetCells = "CELLS 2 10\n4 0 1 2 3\n4 0 1 2 3\nCELL_TYPES 2\n10 10\n";
std::string tet_header(const std::string& version = "4.2") {
    return "# vtk DataFile Version " + version +
           "\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n" +
           kTetCells;
}

TEST(IoVtk, FirstSingleComponentPointArrayIsTheField) {
    std::string s = tet_header() + "CELL_DATA 2\nSCALARS mat int 1\nLOOKUP_TABLE default\n1 2\n"
                                   "POINT_DATA 4\nVECTORS v float\n0 0 0 0 0 0 0 0 0 0 0 0\n"
                                   "FIELD FieldData 2\nvel 3 4 double\n0 0 0 0 0 0 0 0 0 0 0 0\n"
                                   "p 1 4 double\n1.5 2.5 3.5 4.5\n";
    Mesh m = read_vtk(s, "t.vtk");
    EXPECT_EQ(m.scalar_name, "p");
    EXPECT_EQ(m.point_scalars, (std::vector<double>{1.5, 2.5, 3.5, 4.5}));
    EXPECT_EQ(m.scalar_note, "point scalar 'p'");
}

TEST(IoVtk, CellArrayIsSpreadToPointsByAveraging) {
    // Tet A (points 0-3, value 1), a skipped line (value 100), tet B (points 1-4, value 4):
    // point 0 is in A only, points 1-3 in both, point 4 in B only (the line does not count).
    std::string s = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                    "POINTS 5 float\n0 0 0 1 0 0 0 1 0 0 0 1 1 1 1\n"
                    "CELLS 3 13\n4 0 1 2 3\n2 0 4\n4 1 2 3 4\nCELL_TYPES 3\n10 3 10\n"
                    "CELL_DATA 3\nSCALARS mat double\n1 100 4\n";
    Mesh m = read_vtk(s, "t.vtk");
    EXPECT_EQ(m.scalar_name, "mat");
    EXPECT_EQ(m.scalar_note, "cell scalar 'mat' averaged to points");
    EXPECT_EQ(m.point_scalars, (std::vector<double>{1, 2.5, 2.5, 2.5, 4}));
}

TEST(IoVtk, NamedScalarPicksCellOrPointArray) {
    std::string s = tet_header() +
                    "CELL_DATA 2\nFIELD FieldData 1\nmat 1 2 int\n3 5\n"
                    "POINT_DATA 4\nSCALARS a double 1\nLOOKUP_TABLE default\n1 2 3 4\n"
                    "SCALARS b double 1\nLOOKUP_TABLE default\n5 6 7 8\n";
    ReadOptions o;
    o.scalar = "b";
    EXPECT_EQ(read_vtk(s, "t.vtk", o).point_scalars, (std::vector<double>{5, 6, 7, 8}));
    o.scalar = "mat";
    EXPECT_EQ(read_vtk(s, "t.vtk", o).point_scalars, (std::vector<double>{4, 4, 4, 4}));
    EXPECT_EQ(read_vtk(s, "t.vtk").scalar_name, "a");
}

TEST(IoVtk, NamedMultiComponentArrayIsAnError) {
    std::string s = tet_header() + "POINT_DATA 4\nVECTORS v float\n0 0 0 0 0 0 0 0 0 0 0 0\n";
    ReadOptions o;
    o.scalar = "v";
    expect_vtk_error(s, "line 13", "array 'v' has 3 components", o);
}

TEST(IoVtk, NamedScalarMissingListsTheArrays) {
    std::string s = tet_header() + "POINT_DATA 4\nSCALARS a double\n1 2 3 4\n";
    ReadOptions o;
    o.scalar = "zz";
    expect_vtk_error(s, "", "no point or cell array named 'zz' (arrays: 'a')", o);
}

TEST(IoVtk, EncodedNamesAreDecoded) {
    std::string s = tet_header() + "POINT_DATA 4\nSCALARS my%20field double\n1 2 3 4\n";
    EXPECT_EQ(read_vtk(s, "t.vtk").scalar_name, "my field");
}

TEST(IoVtk, AttributesToSkipAscii) {
    std::string s = tet_header() +
                    "POINT_DATA 4\nNORMALS n float\n0 0 1 0 0 1 0 0 1 0 0 1\n"
                    "TEXTURE_COORDINATES tc 2 float\n0 0 1 0 0 1 1 1\n"
                    "TENSORS t float\n"
                    "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n"
                    "COLOR_SCALARS c 3\n0 0 0 1 1 1 0.5 0.5 0.5 1 0 0\n"
                    "LOOKUP_TABLE lut 2\n0 0 0 1 1 1 1 1\n"
                    "GLOBAL_IDS ids vtkIdType\n0 1 2 3\n"
                    "SCALARS s float 1\nLOOKUP_TABLE lut\n9 8 7 6\n"
                    "CELL_DATA 2\nSCALARS c2 double\n0 1\n";
    Mesh m = read_vtk(s, "t.vtk");
    EXPECT_EQ(m.scalar_name, "s");
    EXPECT_EQ(m.point_scalars, (std::vector<double>{9, 8, 7, 6}));
}

TEST(IoVtk, AttributesToSkipBinaryAndBitArrays) {
    Bytes b;
    b.text("# vtk DataFile Version 4.2\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\n"
           "FIELD FieldData 2\nTIME 1 1 double\n")
        .be(1.0)
        .text("\nflags 1 3 bit\n")
        .be<uint8_t>(0xa0)
        .text("\nPOINTS 4 double\n");
    for (double x : {0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1.}) b.be(x);
    b.text("\nCELLS 1 5\n")
        .be_all<int32_t>({4, 0, 1, 2, 3})
        .text("\nCELL_TYPES 1\n")
        .be<int32_t>(10);
    b.text("\nPOINT_DATA 4\nCOLOR_SCALARS c 4\n").text(std::string(16, '\x7f'));
    b.text("\nLOOKUP_TABLE lut 1\n").text(std::string(4, '\x01'));
    b.text("\nVECTORS v double\n");
    for (int i = 0; i < 12; ++i) b.be(0.0);
    b.text("\nFIELD FieldData 2\nbits 1 4 bit\n").be<uint8_t>(0x50);
    b.text("\nshorts 1 4 short\n").be_all<int16_t>({-1, 2, -3, 4}).text("\n");
    Mesh m = read_vtk(b.s, "t.vtk");
    EXPECT_EQ(m.scalar_name, "bits"); // the first single-component point array
    EXPECT_EQ(m.point_scalars, (std::vector<double>{0, 1, 0, 1}));
    ReadOptions o;
    o.scalar = "shorts";
    EXPECT_EQ(read_vtk(b.s, "t.vtk", o).point_scalars, (std::vector<double>{-1, 2, -3, 4}));
}

TEST(IoVtk, Version5MetadataBlocksAreSkipped) {
    std::string s = "# vtk DataFile Version 5.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                    "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n"
                    "METADATA\nINFORMATION 1\nNAME L2_NORM_RANGE LOCATION vtkDataArray\n"
                    "DATA 2 0 1.4\n\n"
                    "CELLS 2 4\nOFFSETS vtktypeint64\n0 4\nCONNECTIVITY vtktypeint64\n0 1 2 3\n"
                    "CELL_TYPES 1\n10\n"
                    "CELL_DATA 1\nFIELD FieldData 2\nmat 1 1 int\n7\nMETADATA\nINFORMATION 0\n\n"
                    "names 2 1 double\n1 2\nMETADATA\nCOMPONENT_NAMES\nx\ny\n\n";
    Mesh m = read_vtk(s, "t.vtk");
    EXPECT_EQ(m.num_cells(), 1u);
    EXPECT_EQ(m.scalar_name, "mat");
    EXPECT_EQ(m.point_scalars, (std::vector<double>{7, 7, 7, 7}));
}

TEST(IoVtk, BinaryVersion5MetadataAfterPoints) {
    Bytes b;
    b.text("# vtk DataFile Version 5.1\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n");
    for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) b.be(x);
    b.text("\nMETADATA\nINFORMATION 0\n\nCELLS 2 4\nOFFSETS vtktypeint64\n")
        .be_all<int64_t>({0, 4})
        .text("\nCONNECTIVITY vtktypeint64\n")
        .be_all<int64_t>({3, 2, 1, 0})
        .text("\nCELL_TYPES 1\n")
        .be<int32_t>(10)
        .text("\n");
    Mesh m = read_vtk(b.s, "t.vtk");
    auto c = m.cell(0);
    EXPECT_EQ(std::vector<int32_t>(c.begin(), c.end()), (std::vector<int32_t>{3, 2, 1, 0}));
}

TEST(IoVtk, LayoutIsDetectedNotTakenFromTheVersion) {
    // A version 5.1 header over classic cells, and a 4.2 header over OFFSETS/CONNECTIVITY.
    EXPECT_EQ(read_vtk(testing::one_tet_ascii("5.1"), "t.vtk").num_cells(), 1u);
    std::string s =
        "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
        "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 2 4\nOFFSETS vtktypeint32\n0 4\n"
        "CONNECTIVITY vtktypeint32\n0 1 2 3\nCELL_TYPES 1\n10\n";
    EXPECT_EQ(read_vtk(s, "t.vtk").num_cells(), 1u);
}

TEST(IoVtk, EmptyMeshIsRead) {
    std::string s = "# vtk DataFile Version 5.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                    "POINTS 0 double\nCELLS 1 0\nOFFSETS vtktypeint64\n0\n"
                    "CONNECTIVITY vtktypeint64\nCELL_TYPES 0\n";
    Mesh m = read_vtk(s, "t.vtk");
    m.validate();
    EXPECT_EQ(m.num_cells(), 0u);
    EXPECT_EQ(m.num_points(), 0u);
}

} // namespace
} // namespace vo
