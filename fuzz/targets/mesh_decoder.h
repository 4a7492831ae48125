#pragma once
// Decodes fuzzer bytes into a small mesh, a view and sort options (fuzz_mesh_sort.cpp). Every
// byte string decodes to something: bytes past the end read as 0, so a short input is a small
// default case. Coordinates are quantized by default (small integers, sixteenths), so that
// coplanar faces, coincident points, zero-volume cells and eyes on face planes are common.
//
// Layout (bytes in order; "b" is the next byte):
//   flags      bit 0 orthographic, bit 1 MPVO (no A-buffer), bit 2 force_abuffer,
//              bit 3 grid mesh (else free mesh), bits 4-5 coordinate mode:
//              0 integers 0..3, 1 integers -8..7, 2 sixteenths in [0, 16), 3 raw 8-byte doubles
//              (non-finite ones become 0); bit 6 max_cycles = 1 (else 16)
//   view       width 1 + b % 16, height 1 + b % 16, eye (3 coordinates, then scaled by
//              1 + b % 4), target (3 coordinates), up (b % 8: +-x, +-y, +-z, (1,1,0), or 3
//              coordinates), fovy 5 + b % 170 degrees, ortho_height (1 + b) / 8, tile side
//              {1, 2, 3, 4, 8, 16, 64}[b % 7]
//   free mesh  points 4 + b % 13, each 3 coordinates; cells 1 + b % 8, each a type byte (b % 8:
//              0-4 tetra, 5 pyramid, 6 wedge, 7 hexahedron) and its vertex ids (b % points)
//   grid mesh  b: cubes nx = 1 + b % 2, ny = 1 + (b >> 1) % 2, nz = 1 + (b >> 2) % 2; points at
//              2 * (i, j, k) moved by a jitter byte each (0: none; else (j % 3 - 1, j / 3 % 3 - 1,
//              j / 9 % 3 - 1) / 2^(j / 27 % 4)); per cube a mask byte: bit 7 one hexahedron,
//              else bits 0-5 drop Kuhn tetrahedra 0-5 (6 per cube, along the diagonal 0-7)
//   baseline   b % 8: 1 mpvonc, 2 centroid, 3 centroid-vtk, 4 power also run; else none
#include "mesh/mesh.h"
#include "sort/sorter.h"
#include "view/view.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace vo::fuzz {

class ByteReader {
  public:
    ByteReader(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
    double raw_double() {
        uint8_t b[8];
        for (uint8_t& x : b) x = byte();
        double d;
        std::memcpy(&d, b, sizeof d);
        return std::isfinite(d) ? d : 0.0;
    }

  private:
    const uint8_t* data_;
    std::size_t size_, pos_ = 0;
};

struct DecodedCase {
    Mesh mesh;
    View view;
    SortOptions options;
    bool use_abuffer = true;
    std::string baseline; // a baseline sorter to run too (sort/sorter.h names), or ""
};

inline double decode_coordinate(ByteReader& in, int mode) {
    if (mode == 3) return in.raw_double();
    const uint8_t b = in.byte();
    if (mode == 0) return b % 4;
    if (mode == 1) return static_cast<double>(b % 16) - 8.0;
    return b / 16.0;
}

inline Vec3 decode_point(ByteReader& in, int mode) {
    Vec3 p;
    p.x = decode_coordinate(in, mode);
    p.y = decode_coordinate(in, mode);
    p.z = decode_coordinate(in, mode);
    return p;
}

inline Vec3 decode_up(ByteReader& in, int mode) {
    static constexpr Vec3 kUps[7] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0},
                                     {0, 0, 1}, {0, 0, -1}, {1, 1, 0}};
    const uint8_t b = in.byte() % 8;
    return b < 7 ? kUps[b] : decode_point(in, mode);
}

inline View decode_view(ByteReader& in, bool orthographic, int mode, int& tile) {
    View v;
    v.projection = orthographic ? Projection::orthographic : Projection::perspective;
    v.width = 1 + in.byte() % 16;
    v.height = 1 + in.byte() % 16;
    const Vec3 eye = decode_point(in, mode);
    v.eye = (1.0 + in.byte() % 4) * eye;
    v.target = decode_point(in, mode);
    v.up = decode_up(in, mode);
    v.fovy_deg = 5.0 + in.byte() % 170;
    v.ortho_height = (1.0 + in.byte()) / 8.0;
    static constexpr int kTiles[7] = {1, 2, 3, 4, 8, 16, 64};
    tile = kTiles[in.byte() % 7];
    return v;
}

inline CellType decode_cell_type(uint8_t b) {
    switch (b % 8) {
    case 5:
        return CellType::pyramid;
    case 6:
        return CellType::wedge;
    case 7:
        return CellType::hexahedron;
    default:
        return CellType::tetra;
    }
}

inline void decode_free_mesh(ByteReader& in, int mode, Mesh& m) {
    const int np = 4 + in.byte() % 13;
    for (int i = 0; i < np; ++i) m.points.push_back(decode_point(in, mode));
    const int nc = 1 + in.byte() % 8;
    for (int c = 0; c < nc; ++c) {
        const CellType t = decode_cell_type(in.byte());
        std::array<int32_t, 8> ids{};
        for (int k = 0; k < vertex_count(t); ++k) ids[static_cast<std::size_t>(k)] = in.byte() % np;
        m.add_cell(t,
                   std::span<const int32_t>(ids.data(), static_cast<std::size_t>(vertex_count(t))));
    }
}

inline Vec3 jitter(uint8_t j) {
    if (j == 0) return {};
    const double scale = std::ldexp(1.0, -(j / 27 % 4));
    return scale * Vec3{j % 3 - 1.0, j / 3 % 3 - 1.0, j / 9 % 3 - 1.0};
}

// One cube of the grid (corner c = x + 2y + 4z of cube (i, j, k)), as a hexahedron or as the
// Kuhn tetrahedra [0, a, a | b, 7] for the 6 orders (a, b, c) of the axes {1, 2, 4}.
inline void add_cube(Mesh& m, const std::array<int32_t, 8>& corner, uint8_t mask) {
    if (mask & 0x80) {
        m.add_cell(CellType::hexahedron, {corner[0], corner[1], corner[3], corner[2], corner[4],
                                          corner[5], corner[7], corner[6]});
        return;
    }
    static constexpr int kAxisOrders[6][2] = {{1, 2}, {1, 4}, {2, 1}, {2, 4}, {4, 1}, {4, 2}};
    for (int t = 0; t < 6; ++t) {
        if (mask & (1 << t)) continue;
        const int a = kAxisOrders[t][0], b = kAxisOrders[t][1];
        m.add_cell(CellType::tetra, {corner[0], corner[static_cast<std::size_t>(a)],
                                     corner[static_cast<std::size_t>(a | b)], corner[7]});
    }
}

inline void decode_grid_mesh(ByteReader& in, Mesh& m) {
    const uint8_t dims = in.byte();
    const int nx = 1 + dims % 2, ny = 1 + (dims >> 1) % 2, nz = 1 + (dims >> 2) % 2;
    auto index = [&](int i, int j, int k) {
        return static_cast<int32_t>(i + (nx + 1) * (j + (ny + 1) * k));
    };
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i)
                m.points.push_back(Vec3{2.0 * i, 2.0 * j, 2.0 * k} + jitter(in.byte()));
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                std::array<int32_t, 8> corner{};
                for (int c = 0; c < 8; ++c)
                    corner[static_cast<std::size_t>(c)] =
                        index(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1));
                add_cube(m, corner, in.byte());
            }
}

inline DecodedCase decode_case(ByteReader& in) {
    DecodedCase dc;
    const uint8_t flags = in.byte();
    const int mode = flags >> 4 & 3;
    dc.use_abuffer = !(flags & 2);
    dc.options.force_abuffer = (flags & 4) != 0;
    dc.options.max_cycles = (flags & 0x40) ? 1 : 16;
    dc.view = decode_view(in, (flags & 1) != 0, mode, dc.options.tile);
    dc.mesh.source = "fuzz mesh";
    if (flags & 8)
        decode_grid_mesh(in, dc.mesh);
    else
        decode_free_mesh(in, mode, dc.mesh);
    static constexpr const char* kBaselines[8] = {"",      "mpvonc", "centroid", "centroid-vtk",
                                                  "power", "",       "",         ""};
    dc.baseline = kBaselines[in.byte() % 8];
    return dc;
}

} // namespace vo::fuzz
