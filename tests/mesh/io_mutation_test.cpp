// Seeded mutation tests of the readers (a cheap stand-in for the libFuzzer campaigns): flipped,
// inserted, deleted and duplicated bytes, truncations and hostile numbers in valid files of
// every format. Each mutant must either read into a mesh that passes validate() or throw an
// InputError; anything else (another exception, a crash, a failed VO_CHECK) fails the test.
#include "io_test_util.h"

#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

namespace vo {
namespace {

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string mutate(std::string s, std::mt19937_64& rng) {
    static const char* tokens[] = {
        " -1 ",    " 99999999999999999999 ", " nan ",     " 2147483648 ", " 0 ", "\n",
        " 1e308 ", "LOOKUP_TABLE",           "METADATA\n"};
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
        const std::size_t at = s.empty() ? 0 : rng() % s.size();
        switch (rng() % 6) {
        case 0:
            if (!s.empty()) s[at] = static_cast<char>(rng());
            break;
        case 1:
            s.insert(at, 1, static_cast<char>(rng()));
            break;
        case 2:
            s.erase(at, 1 + rng() % 16);
            break;
        case 3:
            s.resize(at);
            break;
        case 4:
            s.insert(at, tokens[rng() % std::size(tokens)]);
            break;
        default:
            s.insert(at, s.substr(at, 1 + rng() % 32));
            break;
        }
    }
    return s;
}

// Runs `read` on mutants of `seed_bytes`.
void survive_mutants(const std::string& seed_bytes, int count, uint64_t seed,
                     const std::function<Mesh(const std::string&)>& read) {
    std::mt19937_64 rng(seed);
    int errors = 0;
    for (int i = 0; i < count; ++i) {
        const std::string bytes = mutate(seed_bytes, rng);
        try {
            read(bytes).validate();
        } catch (const InputError&) {
            ++errors;
        }
    }
    EXPECT_GT(errors, 0); // the mutations do break files
}

ReadOptions small_limits() {
    ReadOptions o;
    o.limits.max_bytes = 64 << 20;
    return o;
}

TEST(IoMutation, Vtk) {
    const std::string dir = std::string(VISORDER_SOURCE_DIR) + "/meshes/";
    const ReadOptions o = small_limits();
    auto read = [&](const std::string& b) { return read_vtk(b, "m.vtk", o); };
    for (const char* name : {"two_tets.vtk", "mixed_cells.vtk"}) {
        const std::string ascii = file_bytes(dir + name);
        survive_mutants(ascii, 3000, 1, read);
        survive_mutants(vtk_bytes(read_vtk(ascii, name)), 3000, 2, read);
    }
}

TEST(IoMutation, WrittenByVtk9) {
    const std::string dir = std::string(VISORDER_SOURCE_DIR) + "/tests/mesh/data/";
    const ReadOptions o = small_limits();
    uint64_t seed = 10;
    for (const char* name : {"vtk9_binary_51.vtk", "vtk9_binary_42.vtk", "vtk9_ascii_51.vtk"}) {
        survive_mutants(file_bytes(dir + name), 2000, seed++,
                        [&](const std::string& s) { return read_vtk(s, name, o); });
    }
}

TEST(IoMutation, VtkClassicBinary) {
    // A classic-layout (version 4.2) binary file with SCALARS and a FIELD array.
    testing::Bytes b;
    b.text("# vtk DataFile Version 4.2\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 float\n");
    for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 1.f, 1.f, 1.f})
        b.be(x);
    b.text("\nCELLS 3 13\n").be_all<int32_t>({4, 0, 1, 2, 3, 2, 0, 4, 4, 1, 2, 3, 4});
    b.text("\nCELL_TYPES 3\n").be_all<int32_t>({10, 3, 10});
    b.text("\nCELL_DATA 3\nSCALARS m int 1\nLOOKUP_TABLE default\n").be_all<int32_t>({1, 2, 3});
    b.text("\nPOINT_DATA 5\nFIELD f 1\np 1 5 double\n").be_all<double>({1, 2, 3, 4, 5});
    b.text("\n");
    const ReadOptions o = small_limits();
    survive_mutants(b.s, 5000, 3, [&](const std::string& s) { return read_vtk(s, "m.vtk", o); });
}

TEST(IoMutation, UcdAndTetgen) {
    const std::string dir = std::string(VISORDER_SOURCE_DIR) + "/meshes/";
    const ReadOptions o = small_limits();
    const std::string ucd = "# c\n6 3 2 1 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 1 1 1\n"
                            "6 1 1 0\n1 1 tet 1 2 3 4\n2 1 pyr 5 1 2 6 3\n3 1 tri 1 2 3\n"
                            "2 1 1\na, u\nb, v\n1 1 2\n2 1 2\n3 1 2\n4 1 2\n5 1 2\n6 1 2\n"
                            "1 1\nm,\n1 1\n2 2\n3 3\n";
    survive_mutants(ucd, 5000, 4, [&](const std::string& s) { return read_ucd(s, "m.inp", o); });
    const std::string node = file_bytes(dir + "cube_tets.node");
    const std::string ele = file_bytes(dir + "cube_tets.ele");
    survive_mutants(node, 3000, 5,
                    [&](const std::string& s) { return read_tetgen(s, ele, "m", o); });
    survive_mutants(ele, 3000, 6,
                    [&](const std::string& s) { return read_tetgen(node, s, "m", o); });
}

TEST(IoMutation, SharedData) {
    const ReadOptions o = small_limits();
    for (const char* name : {"bridge3d.vtk", "beam_w14.vtk", "cylinder.vtk"}) {
        if (!testing::have_shared(name)) continue;
        const std::string bytes = file_bytes(testing::shared_data(name));
        survive_mutants(bytes, 300, 7, [&](const std::string& s) { return read_vtk(s, name, o); });
    }
    if (testing::have_shared("spx.inp")) {
        const std::string bytes = file_bytes(testing::shared_data("spx.inp"));
        survive_mutants(bytes, 100, 8, [&](const std::string& s) { return read_ucd(s, "spx", o); });
    }
}

} // namespace
} // namespace vo
