// VTK legacy 5.1 BINARY writer: big-endian POINTS double, CELLS/OFFSETS/CONNECTIVITY
// vtktypeint64, CELL_TYPES int, CELL_DATA and POINT_DATA (SCALARS + FIELD arrays of doubles).
#include "core/error.h"
#include "core/file_io.h"
#include "mesh/io/binary.h"
#include "mesh/io/mesh_io.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <system_error>
#include <thread>

namespace vo {

namespace {

using io::append_be;

void check_arrays(const Mesh& mesh, const std::vector<NamedArray>& arrays, std::size_t n,
                  const char* kind) {
    const std::string source = mesh.source.empty() ? std::string("mesh") : mesh.source;
    for (const NamedArray& a : arrays) {
        if (a.name.empty()) throw InputError(source, std::string(kind) + " array", "has no name");
        if (a.values.size() != n) {
            throw InputError(source, std::string(kind) + " array '" + a.name + "'",
                             "has " + std::to_string(a.values.size()) + " values, expected " +
                                 std::to_string(n));
        }
    }
}

std::string title_line(const std::string& title) {
    std::string t = title.empty() ? std::string("visorder mesh") : title.substr(0, 255);
    for (char& c : t)
        if (c == '\n' || c == '\r') c = ' ';
    return t + "\n";
}

void append_doubles(std::string& out, const std::vector<double>& v) {
    for (double x : v) append_be(out, x);
    out += '\n';
}

void append_field(std::string& out, const std::vector<NamedArray>& arrays, std::size_t n) {
    if (arrays.empty()) return;
    out += "FIELD FieldData " + std::to_string(arrays.size()) + "\n";
    for (const NamedArray& a : arrays) {
        out += io::encode_vtk_name(a.name) + " 1 " + std::to_string(n) + " double\n";
        append_doubles(out, a.values);
    }
}

void append_cells(std::string& out, const Mesh& mesh) {
    const std::size_t n = mesh.num_cells();
    out += "CELLS " + std::to_string(n + 1) + " " + std::to_string(mesh.connectivity.size()) +
           "\nOFFSETS vtktypeint64\n";
    for (int64_t o : mesh.offsets) append_be(out, o);
    out += "\nCONNECTIVITY vtktypeint64\n";
    for (int32_t id : mesh.connectivity) append_be(out, static_cast<int64_t>(id));
    out += "\nCELL_TYPES " + std::to_string(n) + "\n";
    for (CellType t : mesh.cell_types) append_be(out, static_cast<int32_t>(t));
    out += '\n';
}

} // namespace

std::string vtk_bytes(const Mesh& mesh, const VtkWriteOptions& options) {
    const std::size_t np = mesh.num_points(), nc = mesh.num_cells();
    check_arrays(mesh, options.cell_data, nc, "cell");
    check_arrays(mesh, options.point_data, np, "point");
    std::string out;
    out.reserve(200 + np * 24 + mesh.connectivity.size() * 8 + nc * 12 +
                (options.cell_data.size() * nc + (options.point_data.size() + 1) * np) * 8);
    out += "# vtk DataFile Version 5.1\n" + title_line(options.title) +
           "BINARY\nDATASET UNSTRUCTURED_GRID\n";
    out += "POINTS " + std::to_string(np) + " double\n";
    for (const Vec3& p : mesh.points) append_be(out, p.x), append_be(out, p.y), append_be(out, p.z);
    out += '\n';
    append_cells(out, mesh);
    if (!options.cell_data.empty()) {
        out += "CELL_DATA " + std::to_string(nc) + "\n";
        append_field(out, options.cell_data, nc);
    }
    if (!mesh.point_scalars.empty() || !options.point_data.empty()) {
        out += "POINT_DATA " + std::to_string(np) + "\n";
        if (!mesh.point_scalars.empty()) {
            const std::string name = mesh.scalar_name.empty() ? "scalar" : mesh.scalar_name;
            out += "SCALARS " + io::encode_vtk_name(name) + " double 1\nLOOKUP_TABLE default\n";
            append_doubles(out, mesh.point_scalars);
        }
        append_field(out, options.point_data, np);
    }
    return out;
}

void write_vtk(const Mesh& mesh, const std::string& path, const VtkWriteOptions& options) {
    write_file_atomically(path, vtk_bytes(mesh, options));
}

} // namespace vo
