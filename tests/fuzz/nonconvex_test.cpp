// The `nonconvex` family (TetGen + OpenMesh builds only): surfaces, inside tests, meshers.
#include <gtest/gtest.h>

#if defined(VISORDER_HAVE_TETGEN) && defined(VISORDER_HAVE_OPENMESH)

#include "core/error.h"
#include "families/nonconvex/nonconvex.h"
#include "families/registry.h"
#include "family_cases.h"

using namespace vo;
using namespace vo::families;

TEST(Nonconvex, SurfacesAreClosedAndOutward) {
    for (SurfaceShape shape :
         {SurfaceShape::torus, SurfaceShape::tube, SurfaceShape::blob, SurfaceShape::shells}) {
        SurfaceSet set = make_surfaces(shape, 6, 3);
        ASSERT_EQ(set.surfaces.size(), shape == SurfaceShape::shells ? 3u : 1u);
        EXPECT_EQ(set.holes.size(), shape == SurfaceShape::shells ? 1u : 0u);
        for (const Surface& s : set.surfaces) {
            double v = 0;
            for (const auto& t : s.tris)
                v += dot(s.points[t[0]], cross(s.points[t[1]], s.points[t[2]]));
            EXPECT_GT(v, 0);
            // Euler characteristic: 0 for a torus, 2 for a sphere (E = 3F/2 when closed).
            int64_t chi = static_cast<int64_t>(s.points.size()) -
                          static_cast<int64_t>(3 * s.tris.size() / 2) +
                          static_cast<int64_t>(s.tris.size());
            EXPECT_EQ(chi, shape == SurfaceShape::torus ? 0 : 2);
        }
    }
}

TEST(Nonconvex, InsideTestKnowsTheHoles) {
    SurfaceSet torus = make_surfaces(SurfaceShape::torus, 8, 1);
    EXPECT_EQ(inside_surfaces(torus, {0, 0.001, 0.002}), -1); // the hole of the torus
    EXPECT_EQ(inside_surfaces(torus, {0, 0, 50}), -1);
    SurfaceSet shells = make_surfaces(SurfaceShape::shells, 8, 1);
    EXPECT_EQ(inside_surfaces(shells, {0.001, 0.002, 0.003}), 1); // the core
    // The cavity (off the z axis: rays in the plane y = 0 run along grid edges, undecided).
    EXPECT_EQ(inside_surfaces(shells, shells.holes[0]), 0);
    EXPECT_EQ(inside_surfaces(shells, shells.holes[0] + Vec3{0.0013, 0.0007, 0}), -1);
    SurfaceSet blob = make_surfaces(SurfaceShape::blob, 8, 1);
    EXPECT_EQ(inside_surfaces(blob, {0.001, 0.002, 0.003}), 1);
    // A ray through a vertex is undecided, never guessed.
    const Vec3 v = blob.surfaces[0].points[5];
    EXPECT_EQ(inside_surfaces(blob, v - Vec3{5, 0, 0}), 0);
}

TEST(Nonconvex, EveryShapeAndMesherIsValid) {
    for (const char* shape : {"torus", "tube", "blob", "shells"})
        for (const char* mesher : {"delaunay", "plc", "quality"}) {
            SCOPED_TRACE(std::string(shape) + " " + mesher);
            Mesh m = generate(
                "nonconvex",
                {{"shape", shape}, {"mesher", mesher}, {"resolution", "4"}, {"points", "30"}}, 2);
            TopologyReport r = test::check_family_topology(m);
            EXPECT_GE(r.components, std::string(shape) == "shells" ? 2 : 1);
            EXPECT_FALSE(r.convex);
        }
}

TEST(Nonconvex, QualityMeshesAreFiner) {
    std::map<std::string, std::string> p = {{"shape", "blob"}, {"resolution", "5"}};
    Mesh plc =
        generate("nonconvex", {{"shape", "blob"}, {"resolution", "5"}, {"mesher", "plc"}}, 1);
    Mesh q = generate(
        "nonconvex",
        {{"shape", "blob"}, {"resolution", "5"}, {"mesher", "quality"}, {"ratio", "1.4"}}, 1);
    EXPECT_GT(q.num_cells(), plc.num_cells());
}

// Parameters far over the limits are refused before the expensive part: a PLC's surface
// triangles bound its tetrahedra from below (a quarter of them), so TetGen does not run; the
// delaunay mesher stops drawing inner points once the size check fails. Both stay the
// ResourceError the full run would give (the campaign halves parameters on it).
TEST(Nonconvex, OversizedParametersAreRefusedBeforeMeshing) {
    Limits small;
    small.max_cells = 50;
    for (const char* mesher : {"plc", "quality"}) {
        SCOPED_TRACE(mesher);
        try {
            generate("nonconvex", {{"shape", "shells"}, {"mesher", mesher}, {"resolution", "64"}},
                     3, small);
            ADD_FAILURE() << "no ResourceError";
        } catch (const ResourceError& e) {
            // The count refused is the bound itself, a quarter of the surface triangles (TetGen
            // would have made several times more).
            std::size_t tris = 0;
            for (const Surface& f : make_surfaces(SurfaceShape::shells, 64, 3).surfaces)
                tris += f.tris.size();
            EXPECT_NE(std::string(e.what()).find(std::to_string((tris + 3) / 4) +
                                                 " cells, more than the limit 50"),
                      std::string::npos)
                << e.what();
        }
    }
    try {
        generate(
            "nonconvex",
            {{"shape", "blob"}, {"mesher", "delaunay"}, {"resolution", "4"}, {"points", "100000"}},
            3, small);
        ADD_FAILURE() << "no ResourceError";
    } catch (const ResourceError& e) {
        EXPECT_NE(std::string(e.what()).find("before all 100000 inner points were drawn"),
                  std::string::npos)
            << e.what();
    }
    // Within the limits the same parameters still mesh.
    Limits roomy;
    roomy.max_cells = 1 << 20;
    EXPECT_GT(
        generate("nonconvex", {{"shape", "blob"}, {"mesher", "plc"}, {"resolution", "8"}}, 3, roomy)
            .num_cells(),
        0u);
}

#endif
