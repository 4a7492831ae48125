// read_mesh on files: dispatch by extension, the size limit, missing files; the shared real data
// sets (skipped when ../shared/data is absent) and the committed meshes in meshes/.
#include "io_test_util.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace vo {
namespace {

namespace fs = std::filesystem;
using testing::expect_input_error;
using testing::have_shared;
using testing::shared_data;

void write_file(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

std::pair<double, double> range(const std::vector<double>& v) {
    auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return {*lo, *hi};
}

// Reading a mesh, writing it BINARY and reading that back gives the same mesh bit for bit.
void expect_binary_round_trip(const Mesh& m) {
    Mesh back = read_vtk(vtk_bytes(m), "rt.vtk");
    EXPECT_EQ(back.points, m.points);
    EXPECT_EQ(back.connectivity, m.connectivity);
    EXPECT_EQ(back.cell_types, m.cell_types);
    EXPECT_EQ(back.point_scalars, m.point_scalars);
}

TEST(IoFiles, DispatchOnExtension) {
    const fs::path dir = testing::scratch_dir("io_files");
    write_file(dir / "a.VTK", testing::one_tet_ascii());
    write_file(dir / "b.inp", "4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 0 tet 1 2 3 4\n");
    write_file(dir / "c.node", "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n");
    write_file(dir / "c.ele", "1 4 0\n1 1 2 3 4\n");
    for (const char* name : {"a.VTK", "b.inp", "c.node", "c.ele"}) {
        Mesh m = read_mesh((dir / name).string());
        EXPECT_EQ(m.num_cells(), 1u) << name;
        EXPECT_EQ(m.source, (dir / name).string());
    }
    write_file(dir / "d.obj", "");
    expect_input_error([&] { read_mesh((dir / "d.obj").string()); }, "",
                       "unknown mesh file extension '.obj'");
    expect_input_error([&] { read_mesh((dir / "none.vtk").string()); }, "", "cannot open");
    expect_input_error([&] { read_mesh((dir / "x.node").string()); }, "", "cannot open");
    fs::create_directories(dir / "e.vtk");
    expect_input_error([&] { read_mesh((dir / "e.vtk").string()); }, "", "not a regular file");
    ReadOptions o;
    o.limits.max_bytes = 20;
    expect_input_error([&] { read_mesh((dir / "a.VTK").string(), o); }, "",
                       "bytes is above the limit of 20 bytes (Limits::max_bytes)");
    // The message names the file that is wrong.
    write_file(dir / "c.ele", "1 4 0\n1 1 2 3 5\n");
    try {
        read_mesh((dir / "c.node").string());
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_EQ(e.source(), (dir / "c").string() + ".ele");
        EXPECT_EQ(e.where(), "line 2");
    }
    fs::remove_all(dir);
}

TEST(IoFiles, Spx) {
    if (!have_shared("spx.inp")) GTEST_SKIP() << "no ../shared/data/spx.inp";
    Mesh m = read_mesh(shared_data("spx.inp"));
    m.validate();
    EXPECT_EQ(m.num_points(), 2896u);
    EXPECT_EQ(m.num_cells(), 12936u);
    EXPECT_TRUE(std::all_of(m.cell_types.begin(), m.cell_types.end(),
                            [](CellType t) { return t == CellType::tetra; }));
    EXPECT_EQ(m.scalar_name, "density");
    EXPECT_EQ(range(m.point_scalars), (std::pair<double, double>{0.2, 1.0}));
    auto c = m.cell(0); // file cell 1: nodes 1 1 2 21 (degenerate)
    EXPECT_EQ(std::vector<int32_t>(c.begin(), c.end()), (std::vector<int32_t>{0, 0, 1, 20}));
    EXPECT_EQ(m.points[0], (Vec3{6.088290, 1.795840, -7.239560}));
    EXPECT_TRUE(m.file_cell_ids.empty());
    EXPECT_TRUE(m.notices.empty());
    expect_binary_round_trip(m);
}

TEST(IoFiles, Bridge3d) {
    if (!have_shared("bridge3d.vtk")) GTEST_SKIP() << "no ../shared/data/bridge3d.vtk";
    Mesh m = read_mesh(shared_data("bridge3d.vtk"));
    m.validate();
    EXPECT_EQ(m.num_points(), 881u);
    EXPECT_EQ(m.num_cells(), 576u);
    EXPECT_EQ(m.file_cell_count, 601);
    EXPECT_EQ(m.skipped_by_vtk_type, (std::map<int, int64_t>{{3, 25}}));
    EXPECT_EQ(m.file_cell_ids.size(), 576u);
    EXPECT_TRUE(std::all_of(m.cell_types.begin(), m.cell_types.end(),
                            [](CellType t) { return t == CellType::hexahedron; }));
    ASSERT_EQ(m.notices.size(), 1u);
    EXPECT_EQ(m.scalar_name, "node_groups"); // the first point FIELD array
    ReadOptions o;
    o.scalar = "mat_id";
    Mesh by_mat = read_mesh(shared_data("bridge3d.vtk"), o);
    EXPECT_EQ(by_mat.scalar_note, "cell scalar 'mat_id' averaged to points");
    // Every hexahedron has mat_id 1 (the skipped lines have 2); 6 points lie on lines only and
    // get the mean over the hexahedra.
    EXPECT_EQ(range(by_mat.point_scalars), (std::pair<double, double>{1.0, 1.0}));
    expect_binary_round_trip(m);
}

TEST(IoFiles, BeamW14) {
    if (!have_shared("beam_w14.vtk")) GTEST_SKIP() << "no ../shared/data/beam_w14.vtk";
    Mesh m = read_mesh(shared_data("beam_w14.vtk"));
    m.validate();
    EXPECT_EQ(m.num_points(), 32u);
    EXPECT_EQ(m.num_cells(), 14u);
    EXPECT_TRUE(std::all_of(m.cell_types.begin(), m.cell_types.end(),
                            [](CellType t) { return t == CellType::wedge; }));
    EXPECT_EQ(m.scalar_name, "mat_id");
    EXPECT_EQ(m.scalar_note, "cell scalar 'mat_id' averaged to points");
    EXPECT_EQ(m.point_scalars, std::vector<double>(32, 1.0));
    expect_binary_round_trip(m);
}

TEST(IoFiles, Cylinder) {
    if (!have_shared("cylinder.vtk")) GTEST_SKIP() << "no ../shared/data/cylinder.vtk";
    Mesh m = read_mesh(shared_data("cylinder.vtk"));
    m.validate();
    EXPECT_EQ(m.num_points(), 354u);
    EXPECT_EQ(m.num_cells(), 1348u);
    EXPECT_EQ(m.scalar_name, "mat_id");
    EXPECT_EQ(m.point_scalars.size(), 354u);
    expect_binary_round_trip(m);
}

// Files written by VTK 9.7's own legacy writer (tests/mesh/data/README.md).
TEST(IoFiles, WrittenByVtk9) {
    const std::string dir = std::string(VISORDER_SOURCE_DIR) + "/tests/mesh/data/";
    Mesh m = read_mesh(dir + "vtk9_binary_51.vtk");
    m.validate();
    for (const char* other : {"vtk9_binary_42.vtk", "vtk9_ascii_51.vtk"}) {
        Mesh o = read_mesh(dir + other);
        EXPECT_EQ(o.points, m.points) << other;
        EXPECT_EQ(o.connectivity, m.connectivity) << other;
        EXPECT_EQ(o.cell_types, m.cell_types) << other;
        EXPECT_EQ(o.file_cell_ids, m.file_cell_ids) << other;
        EXPECT_EQ(o.point_scalars, m.point_scalars) << other;
    }
    ASSERT_EQ(m.num_points(), 30u);
    EXPECT_EQ(m.points[5], (Vec3{0.125, 0.25, 0}));
    EXPECT_EQ(m.file_cell_ids, (std::vector<int64_t>{0, 2, 4, 5, 6, 9}));
    EXPECT_EQ(m.file_cell_count, 10);
    EXPECT_EQ(m.skipped_by_vtk_type, (std::map<int, int64_t>{{1, 1}, {3, 1}, {5, 1}, {7, 1}}));
    auto voxel = m.cell(4); // voxel 22..29 -> hexahedron
    EXPECT_EQ(std::vector<int32_t>(voxel.begin(), voxel.end()),
              (std::vector<int32_t>{22, 23, 25, 24, 26, 27, 29, 28}));
    EXPECT_EQ(m.scalar_name, "my temp");
    for (std::size_t i = 0; i < 30; ++i) EXPECT_EQ(m.point_scalars[i], 0.25 * i);
    ReadOptions o;
    o.scalar = "i16";
    EXPECT_EQ(read_mesh(dir + "vtk9_binary_51.vtk", o).point_scalars[0], -5.0);
    o.scalar = "cf";
    EXPECT_EQ(read_mesh(dir + "vtk9_binary_42.vtk", o).point_scalars[0], 0.0); // cell 0 only
    o.scalar = "vel";
    expect_input_error([&] { read_mesh(dir + "vtk9_ascii_51.vtk", o); }, "line 59",
                       "array 'vel' has 3 components");
    o.scalar = "TIME"; // dataset field data is not a point or cell array
    expect_input_error([&] { read_mesh(dir + "vtk9_binary_51.vtk", o); }, "",
                       "no point or cell array named 'TIME'");
}

TEST(IoFiles, CommittedMeshes) {
    const std::string dir = std::string(VISORDER_SOURCE_DIR) + "/meshes/";
    Mesh two = read_mesh(dir + "two_tets.vtk");
    two.validate();
    EXPECT_EQ(two.num_points(), 5u);
    EXPECT_EQ(two.num_cells(), 2u);
    EXPECT_EQ(two.scalar_name, "s");
    Mesh mixed = read_mesh(dir + "mixed_cells.vtk");
    mixed.validate();
    EXPECT_EQ(mixed.num_cells(), 4u);
    EXPECT_EQ(mixed.skipped_cells(), 1);
    Mesh tet = read_mesh(dir + "cube_tets.node");
    tet.validate();
    EXPECT_EQ(tet.num_cells(), 6u);
}

} // namespace
} // namespace vo
