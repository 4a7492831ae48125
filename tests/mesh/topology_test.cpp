#include "core/error.h"
#include "mesh/io/mesh_io.h"
#include "mesh/topology.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <set>

using namespace vo;

namespace {

Mesh mesh_of(std::vector<Vec3> pts) {
    Mesh m;
    m.points = std::move(pts);
    m.source = "fixture";
    return m;
}

// Independent exterior-face count: faces (sorted vertex ids) used by exactly one cell.
int64_t count_exterior_faces(const Mesh& m, const Topology& t) {
    std::map<std::vector<int32_t>, int> uses;
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
        if (t.status(c) == CellStatus::degenerate) continue;
        const CellFaceTable& tab = face_table(m.cell_types[c]);
        for (int f = 0; f < tab.face_count; ++f) {
            std::set<int32_t> ids;
            for (int k = 0; k < tab.face_size[f]; ++k)
                ids.insert(m.cell(c)[static_cast<std::size_t>(tab.face[f][k])]);
            if (ids.size() >= 3) ++uses[std::vector<int32_t>(ids.begin(), ids.end())];
        }
    }
    int64_t n = 0;
    for (const auto& [k, u] : uses) n += u == 1;
    return n;
}

const std::vector<Vec3> kCube = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

} // namespace

TEST(Topology, SingleTetIsConvex) {
    Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    m.add_cell(CellType::tetra, {0, 1, 2, 3});
    Topology t(m);
    t.validate();
    EXPECT_EQ(t.report().exterior_faces, 4);
    EXPECT_EQ(t.report().interior_faces, 0);
    EXPECT_EQ(t.num_components(), 1);
    EXPECT_TRUE(t.convex());
    EXPECT_EQ(t.status(0), CellStatus::ok);
}

TEST(Topology, InvertedTetIsReoriented) {
    Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    m.add_cell(CellType::tetra, {0, 2, 1, 3});
    Topology t(m);
    t.validate(); // triangles come out outward anyway
    EXPECT_EQ(t.status(0), CellStatus::reoriented);
    EXPECT_EQ(t.report().reoriented, 1);
    EXPECT_EQ(t.report().first_reoriented, std::vector<int64_t>{0});
}

TEST(Topology, TwoTetsSharingAFace) {
    // A bipyramid over triangle (0 1 2): convex, one interior face.
    Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 1}, {0.2, 0.2, -1}});
    m.add_cell(CellType::tetra, {0, 1, 2, 3});
    m.add_cell(CellType::tetra, {0, 2, 1, 4});
    Topology t(m);
    t.validate();
    EXPECT_EQ(t.report().interior_faces, 1);
    EXPECT_EQ(t.report().exterior_faces, 6);
    ASSERT_EQ(t.interior_tris().size(), 1u);
    EXPECT_EQ(t.link_count(0), 1u);
    EXPECT_EQ(t.links_begin(0)->neighbour, 1);
    EXPECT_NE(t.links_begin(0)->inner(), t.links_begin(1)->inner());
    EXPECT_TRUE(t.convex());
    // Move the apex below outside the prism over the triangle: the union becomes non-convex.
    m.points[4] = {3, 3, -0.1};
    Topology t2(m);
    t2.validate();
    EXPECT_FALSE(t2.convex());
    EXPECT_EQ(t2.num_components(), 1);
}

TEST(Topology, DegenerateCellsKeepNoFaces) {
    Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}});
    m.add_cell(CellType::tetra, {0, 1, 2, 3});
    m.add_cell(CellType::tetra, {1, 1, 2, 3}); // repeated vertex, as spx's cell 1
    m.add_cell(CellType::tetra, {0, 1, 2, 4}); // flat: all in z = 0
    Topology t(m);
    t.validate();
    EXPECT_EQ(t.status(1), CellStatus::degenerate);
    EXPECT_EQ(t.status(2), CellStatus::degenerate);
    EXPECT_EQ(t.report().degenerate, 2);
    EXPECT_EQ(t.component(1), -1);
    EXPECT_EQ(t.report().exterior_faces, 4); // the flat cell does not hide face (0 1 2)
    EXPECT_TRUE(t.convex());
}

TEST(Topology, DisjointTetsAreTwoComponents) {
    Mesh m = mesh_of(
        {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 1}});
    m.add_cell(CellType::tetra, {0, 1, 2, 3});
    m.add_cell(CellType::tetra, {4, 5, 6, 7});
    Topology t(m);
    t.validate();
    EXPECT_EQ(t.num_components(), 2);
    EXPECT_FALSE(t.convex());
    EXPECT_NE(t.component(0), t.component(1));
}

TEST(Topology, CubeOfFiveTetsAndOneHex) {
    // Five tets of a cube, the first listed in VTK's positive order; two are written inverted.
    Mesh five = mesh_of(kCube);
    five.add_cell(CellType::tetra, {0, 1, 3, 4});
    five.add_cell(CellType::tetra, {1, 2, 6, 3}); // inverted
    five.add_cell(CellType::tetra, {1, 4, 6, 5}); // inverted
    five.add_cell(CellType::tetra, {3, 4, 6, 7});
    five.add_cell(CellType::tetra, {1, 3, 4, 6});
    Topology t5(five);
    t5.validate();
    EXPECT_TRUE(t5.convex());
    EXPECT_EQ(t5.report().exterior_faces, 12);
    EXPECT_EQ(t5.report().interior_faces, 4);
    EXPECT_EQ(t5.report().reoriented, 2); // the two cells inverted above

    Mesh hex = mesh_of(kCube);
    hex.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
    Topology th(hex);
    th.validate();
    EXPECT_EQ(th.report().exterior_faces, 6);
    EXPECT_EQ(th.report().exterior_tris, 12);
    EXPECT_TRUE(th.convex());
    EXPECT_EQ(th.report().nonconvex_cells, 0);
}

TEST(Topology, HexGridLShapeIsNonConvex) {
    // Three unit hexes in an L.
    std::vector<Vec3> pts;
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 3; ++x) pts.push_back({double(x), double(y), double(z)});
    auto id = [](int x, int y, int z) { return int32_t(x + 3 * y + 9 * z); };
    Mesh m = mesh_of(pts);
    auto add = [&](int x, int y) {
        m.add_cell(CellType::hexahedron,
                   {id(x, y, 0), id(x + 1, y, 0), id(x + 1, y + 1, 0), id(x, y + 1, 0), id(x, y, 1),
                    id(x + 1, y, 1), id(x + 1, y + 1, 1), id(x, y + 1, 1)});
    };
    add(0, 0), add(1, 0), add(0, 1);
    Topology t(m);
    t.validate();
    EXPECT_EQ(t.report().interior_faces, 2);
    EXPECT_EQ(t.report().exterior_faces, count_exterior_faces(m, t));
    EXPECT_EQ(t.report().exterior_faces, 14);
    EXPECT_FALSE(t.convex());
    add(1, 1); // completing the square makes it convex
    Topology t4(m);
    t4.validate();
    EXPECT_TRUE(t4.convex());
}

TEST(Topology, ZooCellsShareTriangleAndQuadFaces) {
    // A hex with a pyramid on top (sharing the quad) and a tet on a pyramid side.
    std::vector<Vec3> pts = kCube;
    pts.push_back({0.5, 0.5, 1.8}); // 8: pyramid apex
    pts.push_back({1.5, 0.5, 1.9}); // 9: tet apex beyond face (5 6 8)
    Mesh m = mesh_of(pts);
    m.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
    m.add_cell(CellType::pyramid, {4, 5, 6, 7, 8});
    m.add_cell(CellType::tetra, {5, 6, 8, 9});
    Topology t(m);
    t.validate();
    EXPECT_EQ(t.report().interior_faces, 2);
    EXPECT_EQ(t.report().interior_tris, 3); // quad face split in two + one triangle
    EXPECT_EQ(t.report().exterior_faces, count_exterior_faces(m, t));
    EXPECT_EQ(t.num_components(), 1);
}

TEST(Topology, WedgeOrientationFollowsVtk) {
    Mesh m = mesh_of({{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 1}, {1, 0, 1}});
    m.add_cell(CellType::wedge, {0, 1, 2, 3, 4, 5});
    Topology t(m);
    t.validate();
    EXPECT_EQ(t.status(0), CellStatus::ok);
    EXPECT_TRUE(t.convex());
    m.connectivity = {0, 2, 1, 3, 5, 4}; // mirrored
    Topology t2(m);
    t2.validate();
    EXPECT_EQ(t2.status(0), CellStatus::reoriented);
}

TEST(Topology, InvalidInputIsRejected) {
    auto expect_error = [](const Mesh& m, const std::string& fragment) {
        try {
            Topology t(m);
            ADD_FAILURE() << "no error for " << fragment;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
            EXPECT_EQ(e.code(), ExitCode::invalid_input);
        }
    };
    { // three cells on one face
        Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}, {0.1, 0.1, 2}});
        m.add_cell(CellType::tetra, {0, 1, 2, 3});
        m.add_cell(CellType::tetra, {0, 1, 2, 4});
        m.add_cell(CellType::tetra, {0, 1, 2, 5});
        expect_error(m, "shared by 3 cells");
    }
    { // two cells on the same side of their shared face: overlap
        Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.1, 0.1, 2}});
        m.add_cell(CellType::tetra, {0, 1, 2, 3});
        m.add_cell(CellType::tetra, {0, 1, 2, 4});
        expect_error(m, "same side");
    }
    { // point id out of range
        Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
        m.add_cell(CellType::tetra, {0, 1, 2, 7});
        expect_error(m, "refers to point 7");
    }
    { // a bow-tie quad face
        std::vector<Vec3> pts = kCube;
        std::swap(pts[4], pts[5]); // top face 4 5 6 7 becomes a bow tie
        Mesh m = mesh_of(pts);
        m.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
        expect_error(m, "not convex");
    }
}

TEST(Topology, WarpedHexesAreCountedNonConvex) {
    // Two hexes sharing a warped quad: one of them is bent inward.
    std::vector<Vec3> pts;
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 3; ++x) pts.push_back({double(x), double(y), double(z)});
    auto id = [](int x, int y, int z) { return int32_t(x + 3 * y + 6 * z); };
    pts[static_cast<std::size_t>(id(1, 1, 1))].x += 0.2; // warp the shared face x = 1
    Mesh m = mesh_of(pts);
    for (int x = 0; x < 2; ++x)
        m.add_cell(CellType::hexahedron,
                   {id(x, 0, 0), id(x + 1, 0, 0), id(x + 1, 1, 0), id(x, 1, 0), id(x, 0, 1),
                    id(x + 1, 0, 1), id(x + 1, 1, 1), id(x, 1, 1)});
    Topology t(m);
    t.validate();
    EXPECT_EQ(t.report().interior_faces, 1);
    EXPECT_EQ(t.report().nonconvex_cells, 1);
}

// spx: the exterior-face count of Topology equals an independent count (sorted vertex ids used
// by exactly one non-degenerate cell), and the degenerate tet of the file is found.
TEST(Topology, SpxExteriorFacesMatchAnIndependentCount) {
    std::string path = std::string(VISORDER_SHARED_DATA) + "/spx.inp";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
    Mesh m = read_mesh(path);
    Topology t(m);
    t.validate();
    EXPECT_EQ(t.report().cells, 12936);
    EXPECT_EQ(t.report().degenerate, 1);
    EXPECT_EQ(t.report().first_degenerate, std::vector<int64_t>{0});
    EXPECT_GT(t.report().reoriented, 0);
    EXPECT_EQ(t.report().exterior_faces, count_exterior_faces(m, t));
    EXPECT_EQ(t.report().exterior_faces + 2 * t.report().interior_faces, 4 * (12936 - 1));
}
