#include "family_cases.h"

#include "mesh_checks.h"

#include <gtest/gtest.h>

namespace vo::test {

std::string FamilyCase::label() const {
    std::string s = family;
    for (const auto& [k, v] : params) s += " " + k + "=" + v;
    return s;
}

void PrintTo(const FamilyCase& c, std::ostream* os) {
    *os << c.label();
}

std::vector<FamilyCase> small_family_cases() {
    std::vector<FamilyCase> c = {
        {"carved", {{"nx", "4"}, {"ny", "3"}, {"nz", "3"}}},
        {"carved",
         {{"nx", "4"},
          {"ny", "4"},
          {"nz", "3"},
          {"pattern", "tunnels"},
          {"cell", "hex"},
          {"stretch", "8"}}},
        {"carved",
         {{"nx", "4"}, {"ny", "4"}, {"nz", "4"}, {"pattern", "cavities"}, {"carve", "0.5"}}},
        {"disconnected", {{"slots", "2"}, {"spheres", "1"}}},
        {"disconnected", {{"slots", "3"}, {"spheres", "0"}, {"empty", "0"}}},
        {"pixelgaps", {{"nx", "3"}, {"ny", "2"}, {"slabs", "3"}}},
        {"pixelgaps", {{"nx", "2"}, {"ny", "2"}, {"gap", "0"}, {"cell-type", "hex"}}},
        {"cyclic", {}},
        {"cyclic", {{"count", "7"}, {"cell", "hex"}, {"thickness", "0.05"}}},
        {"stiff", {{"shape", "grid"}, {"n", "3"}}},
        {"stiff", {{"shape", "sliver"}, {"angle", "1e-4"}}},
        {"stiff", {{"shape", "sliver"}, {"scale", "1e8"}, {"ox", "1e6"}, {"oz", "-1e6"}}},
        {"stiff", {{"shape", "coplanar"}, {"count", "2"}}},
        {"stiff", {{"shape", "coplanar"}, {"count", "2"}, {"ulps", "0"}}},
        {"stiff", {{"shape", "tiny"}, {"count", "9"}, {"scale", "1e-8"}}},
    };
#ifdef VISORDER_HAVE_TETGEN
    c.push_back({"cyclic", {{"variant", "embedded"}}});
#endif
#if defined(VISORDER_HAVE_TETGEN) && defined(VISORDER_HAVE_OPENMESH)
    for (const char* shape : {"torus", "tube", "blob", "shells"})
        c.push_back({"nonconvex", {{"shape", shape}, {"resolution", "5"}, {"points", "40"}}});
    c.push_back({"nonconvex", {{"shape", "tube"}, {"resolution", "5"}, {"mesher", "plc"}}});
    c.push_back({"nonconvex", {{"shape", "shells"}, {"resolution", "4"}, {"mesher", "quality"}}});
#endif
    return c;
}

uint64_t mesh_fingerprint(const Mesh& m) {
    uint64_t h = 0xcbf29ce484222325ull;
    auto mix = [&](const void* data, std::size_t n) {
        const unsigned char* b = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
    };
    mix(m.points.data(), m.points.size() * sizeof(Vec3));
    mix(m.point_scalars.data(), m.point_scalars.size() * sizeof(double));
    mix(m.connectivity.data(), m.connectivity.size() * sizeof(int32_t));
    return h;
}

bool same_arrays(const Mesh& a, const Mesh& b) {
    return a.points == b.points && a.cell_types == b.cell_types && a.offsets == b.offsets &&
           a.connectivity == b.connectivity && a.point_scalars == b.point_scalars;
}

TopologyReport check_family_topology(const Mesh& m) {
    Topology t(m);
    t.validate();
    const TopologyReport& r = t.report();
    std::vector<int8_t> signs;
    OrientationCounts o = count_orientations(m, &signs);
    EXPECT_EQ(o.positive, static_cast<int64_t>(m.num_cells()));
    FaceReport f = analyse_faces(m, &signs);
    EXPECT_EQ(r.cells, static_cast<int64_t>(m.num_cells()));
    EXPECT_EQ(r.degenerate, 0);
    EXPECT_EQ(r.reoriented, 0);
    EXPECT_EQ(r.nonconvex_cells, 0);
    EXPECT_EQ(r.zero_area_tris, 0);
    EXPECT_EQ(r.faces, f.faces);
    EXPECT_EQ(r.exterior_faces, f.exterior_faces);
    EXPECT_EQ(r.interior_faces, f.interior_faces);
    EXPECT_EQ(r.components, f.components);
    EXPECT_EQ(f.overshared_faces, 0);
    EXPECT_EQ(f.same_side_faces, 0);
    EXPECT_EQ(f.open_edges, 0);
    return r;
}

} // namespace vo::test
