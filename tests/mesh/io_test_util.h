#pragma once
// Helpers for the mesh reader tests: InputError assertions, a builder for big-endian binary VTK
// fixtures, paths of the shared data sets.
#include "core/error.h"
#include "mesh/io/mesh_io.h"

#include <bit>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace vo::testing {

// Runs f and checks that it throws an InputError whose where() is `where` and whose detail
// contains `what`.
template <class F>
void expect_input_error(F&& f, const std::string& where, const std::string& what) {
    try {
        f();
        ADD_FAILURE() << "no InputError (expected '" << where << ": " << what << "')";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where(), where) << e.what();
        EXPECT_NE(e.detail().find(what), std::string::npos) << e.what();
        EXPECT_EQ(e.code(), ExitCode::invalid_input);
    }
}

inline void expect_vtk_error(const std::string& bytes, const std::string& where,
                             const std::string& what, const ReadOptions& options = {}) {
    expect_input_error([&] { read_vtk(bytes, "t.vtk", options); }, where, what);
}

// Text with big-endian binary values appended, for BINARY VTK fixtures.
struct Bytes {
    std::string s;
    Bytes& text(const std::string& t) {
        s += t;
        return *this;
    }
    template <class T>
    Bytes& be(T v) {
        unsigned char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        if constexpr (std::endian::native == std::endian::little)
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
        s.append(reinterpret_cast<const char*>(b), sizeof(T));
        return *this;
    }
    template <class T>
    Bytes& be_all(std::initializer_list<T> vs) {
        for (T v : vs) be(v);
        return *this;
    }
};

// A fresh empty directory under the system temporary directory.
inline std::filesystem::path scratch_dir(const std::string& name) {
    namespace fs = std::filesystem;
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    fs::path dir = fs::temp_directory_path() / ("visorder_" + name + "_" + std::to_string(stamp));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

inline std::string shared_data(const std::string& name) {
    return std::string(VISORDER_SHARED_DATA) + "/" + name;
}
inline bool have_shared(const std::string& name) {
    return std::filesystem::exists(shared_data(name));
}

// A unit tetrahedron (positively oriented in VTK order) in ASCII, classic layout.
inline std::string one_tet_ascii(const std::string& version = "4.2") {
    return "# vtk DataFile Version " + version +
           "\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
           "POINTS 4 double\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
           "CELLS 1 5\n4 0 1 2 3\n"
           "CELL_TYPES 1\n10\n";
}

} // namespace vo::testing
