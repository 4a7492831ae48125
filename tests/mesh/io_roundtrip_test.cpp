// The BINARY writer and the readers agree bit for bit: seeded random meshes (random finite bit
// patterns as coordinates and scalars, every cell type) survive vtk_bytes -> read_vtk; extra
// arrays, encoded names, the atomic file write.
#include "io_test_util.h"

#include <bit>
#include <filesystem>
#include <gtest/gtest.h>
#include <random>

namespace vo {
namespace {

double random_finite(std::mt19937_64& rng) {
    for (;;) {
        double d = std::bit_cast<double>(rng());
        if (std::isfinite(d)) return d;
    }
}

Mesh random_mesh(uint64_t seed, std::size_t npoints, std::size_t ncells) {
    std::mt19937_64 rng(seed);
    Mesh m;
    for (std::size_t i = 0; i < npoints; ++i)
        m.points.push_back({random_finite(rng), random_finite(rng), random_finite(rng)});
    const CellType types[] = {CellType::tetra, CellType::hexahedron, CellType::wedge,
                              CellType::pyramid};
    for (std::size_t c = 0; c < ncells; ++c) {
        CellType t = types[rng() % 4];
        std::vector<int32_t> ids(static_cast<std::size_t>(vertex_count(t)));
        for (int32_t& id : ids) id = static_cast<int32_t>(rng() % npoints);
        m.add_cell(t, ids);
    }
    for (std::size_t i = 0; i < npoints; ++i) m.point_scalars.push_back(random_finite(rng));
    m.scalar_name = "field";
    return m;
}

void expect_bitwise_equal(const Mesh& a, const Mesh& b) {
    ASSERT_EQ(a.num_points(), b.num_points());
    for (std::size_t i = 0; i < a.num_points(); ++i)
        for (int k = 0; k < 3; ++k)
            ASSERT_EQ(std::bit_cast<uint64_t>(a.points[i][k]),
                      std::bit_cast<uint64_t>(b.points[i][k]));
    EXPECT_EQ(a.cell_types, b.cell_types);
    EXPECT_EQ(a.offsets, b.offsets);
    EXPECT_EQ(a.connectivity, b.connectivity);
    ASSERT_EQ(a.point_scalars.size(), b.point_scalars.size());
    for (std::size_t i = 0; i < a.point_scalars.size(); ++i)
        ASSERT_EQ(std::bit_cast<uint64_t>(a.point_scalars[i]),
                  std::bit_cast<uint64_t>(b.point_scalars[i]));
    EXPECT_EQ(a.scalar_name, b.scalar_name);
}

TEST(IoRoundTrip, RandomMeshesBitForBit) {
    for (uint64_t seed = 1; seed <= 20; ++seed) {
        Mesh m = random_mesh(seed, 1 + seed * 7, seed * 11);
        m.validate();
        Mesh back = read_vtk(vtk_bytes(m), "rt.vtk");
        back.validate();
        expect_bitwise_equal(m, back);
        EXPECT_TRUE(back.file_cell_ids.empty());
        EXPECT_EQ(back.file_cell_count, static_cast<int64_t>(m.num_cells()));
    }
}

TEST(IoRoundTrip, NegativeZeroAndExtremes) {
    Mesh m;
    m.points = {{-0.0, 0.0, std::numeric_limits<double>::denorm_min()},
                {std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 1e-300},
                {0.1, 1.0 / 3.0, -2.5},
                {1, 2, 3}};
    m.add_cell(CellType::tetra, {0, 1, 2, 3});
    m.point_scalars = {-0.0, 1e308, -1e-308, 0.7};
    Mesh back = read_vtk(vtk_bytes(m), "rt.vtk");
    EXPECT_EQ(back.scalar_name, "scalar"); // the name written for an unnamed field
    back.scalar_name.clear();
    expect_bitwise_equal(m, back);
}

TEST(IoRoundTrip, ExtraArraysAndNames) {
    Mesh m = random_mesh(99, 4, 0);
    m.add_cell(CellType::tetra, {0, 1, 2, 3});
    m.scalar_name = "my field %1";
    VtkWriteOptions o;
    o.title = "a title\nwith a newline";
    o.cell_data = {{"cycle count", {3.0}}};
    o.point_data = {{"extra", {0.25, -1, 2, 8}}};
    const std::string bytes = vtk_bytes(m, o);
    Mesh back = read_vtk(bytes, "rt.vtk");
    expect_bitwise_equal(m, back);
    ReadOptions r;
    r.scalar = "extra";
    EXPECT_EQ(read_vtk(bytes, "rt.vtk", r).point_scalars, o.point_data[0].values);
    r.scalar = "cycle count";
    EXPECT_EQ(read_vtk(bytes, "rt.vtk", r).point_scalars, (std::vector<double>{3, 3, 3, 3}));
    EXPECT_EQ(bytes.substr(0, 44), "# vtk DataFile Version 5.1\na title with a ne");
}

TEST(IoRoundTrip, NoScalarWritesNoPointData) {
    Mesh m = random_mesh(5, 6, 3);
    m.point_scalars.clear();
    m.scalar_name.clear();
    const std::string bytes = vtk_bytes(m);
    EXPECT_EQ(bytes.find("POINT_DATA"), std::string::npos);
    Mesh back = read_vtk(bytes, "rt.vtk");
    expect_bitwise_equal(m, back);
    EXPECT_TRUE(back.point_scalars.empty());
}

TEST(IoRoundTrip, WrongArrayLengthsAreRejected) {
    Mesh m = random_mesh(5, 6, 3);
    m.source = "m.vtk";
    VtkWriteOptions o;
    o.cell_data = {{"c", {1, 2}}};
    testing::expect_input_error([&] { vtk_bytes(m, o); }, "cell array 'c'",
                                "has 2 values, expected 3");
    o.cell_data.clear();
    o.point_data = {{"", std::vector<double>(6, 0.0)}};
    testing::expect_input_error([&] { vtk_bytes(m, o); }, "point array", "has no name");
}

TEST(IoRoundTrip, WriteVtkIsAtomicAndReadable) {
    namespace fs = std::filesystem;
    const fs::path dir = testing::scratch_dir("io_roundtrip");
    Mesh m = random_mesh(7, 30, 20);
    const std::string path = (dir / "out.vtk").string();
    write_vtk(m, path);
    write_vtk(m, path); // overwriting works too
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, (std::vector<std::string>{"out.vtk"}));
    Mesh back = read_mesh(path);
    expect_bitwise_equal(m, back);
    EXPECT_EQ(back.source, path);
    EXPECT_THROW(write_vtk(m, (dir / "missing" / "out.vtk").string()), ResourceError);
    EXPECT_FALSE(fs::exists(dir / "missing"));
    fs::remove_all(dir);
}

} // namespace
} // namespace vo
