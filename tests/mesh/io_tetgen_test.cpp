// TetGen .node/.ele reader: 0- and 1-based indices, attributes and markers, comments, 10-node
// tetrahedra, and each kind of bad input.
#include "io_test_util.h"

#include <gtest/gtest.h>

namespace vo {
namespace {

using testing::expect_input_error;

// .node lines: 1 comment, 2 header, 3-7 nodes. .ele lines: 1 header, 2-3 tetrahedra.
const std::string kNode = "# nodes\n5 3 2 1\n"
                          "1 0 0 0 10 -1 0\n2 1 0 0 20 -2 1\n3 0 1 0 30 -3 0\n"
                          "4 0 0 1 40 -4 1\n5 1 1 1 50 -5 0  # trailing comment\n";
const std::string kEle = "2 4 1\n1 1 2 3 4 7\n2 2 3 4 5 8\n";

std::string with(std::string s, const std::string& from, const std::string& to) {
    std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

void expect_tetgen_error(const std::string& node, const std::string& ele, const std::string& where,
                         const std::string& what, const std::string& file,
                         const ReadOptions& o = {}) {
    try {
        read_tetgen(node, ele, "t", o);
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.source(), file) << e.what();
        EXPECT_EQ(e.where(), where) << e.what();
        EXPECT_NE(e.detail().find(what), std::string::npos) << e.what();
    }
}

TEST(IoTetgen, OneBasedWithAttributesAndMarkers) {
    Mesh m = read_tetgen(kNode, kEle, "t");
    m.validate();
    ASSERT_EQ(m.num_points(), 5u);
    EXPECT_EQ(m.points[4], (Vec3{1, 1, 1}));
    ASSERT_EQ(m.num_cells(), 2u);
    auto c = m.cell(1);
    EXPECT_EQ(std::vector<int32_t>(c.begin(), c.end()), (std::vector<int32_t>{1, 2, 3, 4}));
    EXPECT_EQ(m.scalar_name, "node_attr_0");
    EXPECT_EQ(m.point_scalars, (std::vector<double>{10, 20, 30, 40, 50}));
    EXPECT_EQ(m.source, "t");
    ReadOptions o;
    o.scalar = "node_attr_1";
    EXPECT_EQ(read_tetgen(kNode, kEle, "t", o).point_scalars,
              (std::vector<double>{-1, -2, -3, -4, -5}));
    o.scalar = "ele_attr_0";
    EXPECT_EQ(read_tetgen(kNode, kEle, "t", o).point_scalars,
              (std::vector<double>{7, 7.5, 7.5, 7.5, 8}));
}

TEST(IoTetgen, ZeroBasedWithoutAttributes) {
    Mesh m =
        read_tetgen("4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n", "1 4 0\n0 3 2 1 0\n", "t");
    auto c = m.cell(0);
    EXPECT_EQ(std::vector<int32_t>(c.begin(), c.end()), (std::vector<int32_t>{3, 2, 1, 0}));
    EXPECT_TRUE(m.point_scalars.empty());
    EXPECT_EQ(m.scalar_note, "no scalar in the file: constant field");
}

TEST(IoTetgen, TenNodeTetrahedraKeepCorners) {
    Mesh m = read_tetgen("5 3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 .5 0 0\n",
                         "1 10\n1 4 3 2 1 5 5 5 5 5 5\n", "t");
    auto c = m.cell(0);
    EXPECT_EQ(std::vector<int32_t>(c.begin(), c.end()), (std::vector<int32_t>{3, 2, 1, 0}));
    ASSERT_EQ(m.notices.size(), 1u);
    EXPECT_NE(m.notices[0].find("10-node"), std::string::npos);
}

TEST(IoTetgenBad, NodeFile) {
    expect_tetgen_error(with(kNode, "5 3 2 1", "5 2 2 1"), kEle, "line 2",
                        "the dimension must be 3", "t.node");
    expect_tetgen_error(with(kNode, "5 3 2 1", "-5 3 2 1"), kEle, "line 2",
                        "point count -5 is negative", "t.node");
    expect_tetgen_error(with(kNode, "5 3 2 1", "5000 3 2 1"), kEle, "line 2", "5000 nodes declared",
                        "t.node");
    expect_tetgen_error(with(kNode, "5 3 2 1", "5 3 2 2"), kEle, "line 2",
                        "boundary marker count 2 is above", "t.node");
    expect_tetgen_error(with(kNode, "5 3 2 1", "5"), kEle, "line 2", "the header must hold",
                        "t.node");
    expect_tetgen_error(with(kNode, "1 0 0 0 10", "2 0 0 0 10"), kEle, "line 3",
                        "the first node id must be 0 or 1", "t.node");
    expect_tetgen_error(with(kNode, "3 0 1 0", "4 0 1 0"), kEle, "line 5",
                        "node id 4 out of sequence (expected 3)", "t.node");
    expect_tetgen_error(with(kNode, "3 0 1 0 30", "3 0 1 0"), kEle, "line 5",
                        "node 2 must hold 7 fields, found 6", "t.node");
    expect_tetgen_error(with(kNode, "3 0 1 0 30", "3 0 nan 0 30"), kEle, "line 5",
                        "non-finite coordinate", "t.node");
    expect_tetgen_error(with(kNode, "3 0 1 0 30", "3 0 1 0 3O"), kEle, "line 5",
                        "malformed attribute '3O'", "t.node");
    expect_tetgen_error(kNode.substr(0, kNode.find("5 1 1 1")), kEle, "line 7",
                        "unexpected end of file: missing node 4", "t.node");
    expect_tetgen_error(kNode + "6 0 0 0 0 0 0\n", kEle, "line 8",
                        "unexpected content after the last node", "t.node");
}

TEST(IoTetgenBad, EleFile) {
    expect_tetgen_error(kNode, with(kEle, "2 4 1", "2 5 1"), "line 1",
                        "nodes per tetrahedron must be 4 or 10", "t.ele");
    expect_tetgen_error(kNode, with(kEle, "2 4 1", "2 4"), "line 2", "must hold 5 fields, found 6",
                        "t.ele");
    expect_tetgen_error(kNode, with(kEle, "1 1 2 3 4", "1 1 2 3 6"), "line 2",
                        "node index 6 out of range (5 nodes from 1)", "t.ele");
    expect_tetgen_error(kNode, with(kEle, "1 1 2 3 4", "1 0 2 3 4"), "line 2",
                        "node index 0 out of range", "t.ele");
    expect_tetgen_error(kNode, with(kEle, "1 1 2 3 4", "1 1 2 3 x"), "line 2",
                        "malformed node index 'x'", "t.ele");
    expect_tetgen_error(kNode, with(kEle, "2 4 1", "3 4 1"), "line 1",
                        "3 tetrahedra declared, but only 24 bytes remain", "t.ele");
    expect_tetgen_error(kNode, with(kEle, "2 4 1", "3 4 1") + "# a comment of some length\n",
                        "line 5", "unexpected end of file: missing tetrahedron 2", "t.ele");
    expect_tetgen_error(kNode, with(kEle, "2 4 1", "99999999999 4 1"), "line 1",
                        "tetrahedron count 99999999999 is above the limit", "t.ele");
    expect_tetgen_error(kNode, "", "line 1", "unexpected end of file: missing the header line",
                        "t.ele");
}

} // namespace
} // namespace vo
