// The `spheres` family (paper Fig. 14).
#include "core/error.h"
#include "families/spheres.h"
#include "mesh_checks.h"
#include "predicates/predicates.h"

#include <gtest/gtest.h>

using namespace vo;
using namespace vo::families;

namespace {

std::map<CellType, int64_t> by_type(const Mesh& m) {
    std::map<CellType, int64_t> n;
    for (CellType t : m.cell_types) ++n[t];
    return n;
}

} // namespace

TEST(Spheres, PaperCountsByDefault) {
    SpheresParams p;
    Mesh m = make_spheres(p);
    auto n = by_type(m);
    EXPECT_EQ(n[CellType::tetra], 240);
    EXPECT_EQ(n[CellType::pyramid], 960);
    EXPECT_EQ(n[CellType::wedge], 1200);
    EXPECT_EQ(n[CellType::hexahedron], 4800);
    SpheresCounts c = spheres_counts(p);
    EXPECT_EQ(c.tets, 240);
    EXPECT_EQ(c.cells(), 7200);
    test::FaceReport f = test::analyse_faces(m);
    EXPECT_EQ(f.components, 6);
    EXPECT_EQ(f.exterior_faces, spheres_exterior_faces(p));
    EXPECT_EQ(f.exterior_faces, 6 * 200);
    EXPECT_EQ(f.open_edges, 0);
    EXPECT_EQ(f.overshared_faces, 0);
    EXPECT_EQ(f.same_side_faces, 0);
    EXPECT_EQ(test::count_orientations(m).positive, 7200);
    EXPECT_EQ(test::centroid_overlaps(m), 0);
}

// Every quad face is exactly planar (orient3d of its four corners is zero) and strictly convex
// (each corner turns the same way as the face's normal).
TEST(Spheres, QuadFacesAreExactlyPlanarAndConvex) {
    for (int lat : {2, 3, 10, 37}) {
        SpheresParams p;
        p.count = 2, p.longitudes = 7 + lat, p.latitudes = lat, p.layers = 3, p.seed = lat;
        Mesh m = make_spheres(p);
        ExactContext ctx;
        int64_t quads = 0;
        for (std::size_t c = 0; c < m.num_cells(); ++c) {
            const CellFaceTable& t = face_table(m.cell_types[c]);
            auto ids = m.cell(c);
            for (int f = 0; f < t.face_count; ++f) {
                if (t.face_size[f] != 4) continue;
                ++quads;
                Vec3 q[4];
                for (int k = 0; k < 4; ++k) q[k] = m.points[ids[t.face[f][k]]];
                ASSERT_EQ(orient3d(q[0], q[1], q[2], q[3], ctx), Sign::zero) << c << " " << f;
                for (int k = 0; k < 4; ++k)
                    ASSERT_EQ(
                        cross_dot(q[k], q[(k + 1) % 4], q[(k + 2) % 4], q[0], q[1], q[2], ctx),
                        Sign::positive)
                        << c << " " << f << " corner " << k;
            }
        }
        EXPECT_GT(quads, 0);
    }
}

TEST(Spheres, InvertedCellsAreTheDocumentedOnes) {
    SpheresParams p;
    p.count = 1, p.longitudes = 6, p.latitudes = 4, p.layers = 2;
    p.inverted = SpheresParams::Inverted::alternate;
    Mesh m = make_spheres(p);
    std::vector<int8_t> signs;
    test::OrientationCounts o = test::count_orientations(m, &signs);
    EXPECT_EQ(o.zero, 0);
    // Cells come layer by layer, band by band, longitude fastest.
    std::size_t c = 0;
    for (int k = 0; k <= p.layers; ++k)
        for (int i = 0; i < p.latitudes; ++i)
            for (int j = 0; j < p.longitudes; ++j, ++c)
                EXPECT_EQ(signs[c], (i + j + k) % 2 ? -1 : 1) << k << " " << i << " " << j;
    EXPECT_EQ(o.negative, static_cast<int64_t>(m.num_cells()) / 2);
    test::FaceReport f = test::analyse_faces(m, &signs);
    EXPECT_EQ(f.same_side_faces, 0);
    EXPECT_EQ(f.open_edges, 0);
    p.inverted = SpheresParams::Inverted::all;
    EXPECT_EQ(test::count_orientations(make_spheres(p)).negative,
              static_cast<int64_t>(m.num_cells()));
}

TEST(Spheres, ThinGridsAndNoShellLayers) {
    SpheresParams p;
    p.count = 3, p.longitudes = 3, p.latitudes = 2, p.layers = 0;
    Mesh m = make_spheres(p);
    auto n = by_type(m);
    EXPECT_EQ(n[CellType::tetra], 3 * 6);
    EXPECT_EQ(m.num_cells(), 18u);
    test::FaceReport f = test::analyse_faces(m);
    EXPECT_EQ(f.components, 3);
    EXPECT_EQ(f.open_edges, 0);
    EXPECT_EQ(test::count_orientations(m).positive, 18);
}

TEST(Spheres, SeedMovesTheSpheres) {
    SpheresParams a, b;
    a.count = b.count = 2;
    b.seed = 5;
    Mesh ma = make_spheres(a), mb = make_spheres(b);
    EXPECT_NE(ma.points, mb.points);
    EXPECT_NE(ma.point_scalars, mb.point_scalars);
    EXPECT_EQ(ma.connectivity, mb.connectivity);
}

TEST(Spheres, RejectsBadGrids) {
    SpheresParams p;
    p.longitudes = 2;
    EXPECT_THROW(make_spheres(p), UsageError);
    p.longitudes = 8, p.latitudes = 1;
    EXPECT_THROW(make_spheres(p), UsageError);
    p.latitudes = 4, p.count = 0;
    EXPECT_THROW(make_spheres(p), UsageError);
}
