#pragma once
// Shared by the reader fuzz targets (docs/fuzzing.md). A reader's outcome on any input is
// either a Mesh that passes Mesh::validate() and survives a VTK write + read round trip bit for
// bit, or an InputError whose message is one line. Anything else (a crash, a sanitizer report,
// another exception, a failed check here) is a finding: the checks below print what they found
// and abort, so that libFuzzer saves the reproducer.
#include "core/error.h"
#include "mesh/io/mesh_io.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

namespace vo::fuzz {

// Small limits, so that a declared count that is legal but huge ends in an InputError instead
// of the fuzzer's RSS limit (libFuzzer's -rss_limit_mb=2048, -malloc_limit_mb likewise).
inline ReadOptions fuzz_read_options() {
    ReadOptions o;
    o.limits.max_points = 100000;
    o.limits.max_cells = 100000;
    o.limits.max_bytes = 64ull << 20;
    return o;
}

[[noreturn]] inline void finding(const char* what, const std::string& detail = {}) {
    std::fprintf(stderr, "visorder fuzz finding: %s%s%s\n", what, detail.empty() ? "" : ": ",
                 detail.c_str());
    std::fflush(stderr);
    std::abort();
}

inline void check(bool ok, const char* what, const std::string& detail = {}) {
    if (!ok) finding(what, detail);
}

// An InputError is a valid outcome when it is well formed: exit code 3, a location, and a
// message on one line (house rule: "file: where: what").
inline void check_input_error(const InputError& e) {
    const std::string msg = e.what();
    check(e.code() == ExitCode::invalid_input, "InputError without exit code 3", msg);
    check(!e.where().empty(), "InputError without a location", msg);
    check(msg.find_first_of("\r\n") == std::string::npos, "InputError message spans lines", msg);
}

// Runs a reader; nullopt when it rejected the input with a well-formed InputError.
template <class Read>
std::optional<Mesh> read_or_reject(Read&& read) {
    try {
        return read();
    } catch (const InputError& e) {
        check_input_error(e);
        return std::nullopt;
    }
}

inline bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Writes the mesh as VTK BINARY and reads it back: points, cells, types and the point scalar
// must come back bit for bit (vtk_bytes' contract in mesh/io/mesh_io.h).
inline void check_vtk_round_trip(const Mesh& m) {
    std::optional<Mesh> back;
    try {
        back = read_vtk(vtk_bytes(m), "roundtrip.vtk");
    } catch (const InputError& e) {
        finding("a mesh the reader accepted does not read back from vtk_bytes", e.what());
    }
    back->validate();
    check(back->points.size() == m.points.size(), "round trip: point count");
    for (std::size_t i = 0; i < m.points.size(); ++i) {
        const Vec3 &p = m.points[i], &q = back->points[i];
        check(same_bits(p.x, q.x) && same_bits(p.y, q.y) && same_bits(p.z, q.z),
              "round trip: point differs", std::to_string(i));
    }
    check(back->cell_types == m.cell_types, "round trip: cell types");
    check(back->offsets == m.offsets, "round trip: offsets");
    check(back->connectivity == m.connectivity, "round trip: connectivity");
    check(back->point_scalars.size() == m.point_scalars.size(), "round trip: scalar count");
    for (std::size_t i = 0; i < m.point_scalars.size(); ++i)
        check(same_bits(m.point_scalars[i], back->point_scalars[i]), "round trip: scalar differs",
              std::to_string(i));
    if (!m.point_scalars.empty() && !m.scalar_name.empty())
        check(back->scalar_name == m.scalar_name, "round trip: scalar name",
              m.scalar_name + " -> " + back->scalar_name);
}

// The invariants of an accepted mesh.
inline void check_mesh(const Mesh& m) {
    m.validate();
    check(m.file_cell_count == static_cast<int64_t>(m.num_cells()) + m.skipped_cells(),
          "file_cell_count differs from stored + skipped cells");
    check_vtk_round_trip(m);
}

} // namespace vo::fuzz
