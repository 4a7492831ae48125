// Shrinking failures to reproducers, and the reproducer folder: cells kept as they were (quad
// splits included), a failing mpvo case shrunk to a few cells that still fail the same way, the
// folder read back, the literal-data test text.
#ifdef VISORDER_WITH_CAMPAIGN
#include "campaign/files.h"
#include "campaign/repro.h"
#include "campaign/run_case.h"
#include "campaign/shrink.h"
#include "campaign/sub_mesh.h"
#include "campaign_test_util.h"
#include "core/error.h"
#include "families/registry.h"
#include "mesh/topology.h"

#include <gtest/gtest.h>
#include <numeric>

using namespace vo;
using namespace vo::campaign;

namespace {

// Slabs cut across z, seen along the slab axis: MPVO alone misses the relations across the
// gaps, so one of the two directions fails.
struct MpvoFailure {
    Mesh mesh;
    View view;
    CaseCheck check;
};

MpvoFailure mpvo_failure(OrderSource& mpvo) {
    MpvoFailure f;
    f.mesh = families::generate("slabs", {{"nx", "3"}, {"ny", "2"}, {"nz", "6"}, {"gaps", "2"}}, 3);
    for (double dz : {1.0, -1.0}) {
        f.view = framed_view(f.mesh.bounds(), {0.1, 0.2, dz}, 24, 24, Projection::perspective);
        f.check = run_check(f.mesh, f.view, {}, mpvo);
        if (f.check.failed()) break;
    }
    return f;
}

std::vector<std::array<Vec3, 3>> cell_geometry(const Mesh& m, std::size_t c) {
    Topology topo(m);
    std::vector<std::array<int32_t, 3>> tris;
    topo.cell_triangles(c, tris);
    std::vector<std::array<Vec3, 3>> out;
    auto less = [](const Vec3& a, const Vec3& b) {
        return std::lexicographical_compare(&a.x, &a.x + 3, &b.x, &b.x + 3);
    };
    for (const auto& t :
         tris) { // as point sets: an interior triangle is oriented for its inner cell
        std::array<Vec3, 3> p = {m.points[static_cast<std::size_t>(t[0])],
                                 m.points[static_cast<std::size_t>(t[1])],
                                 m.points[static_cast<std::size_t>(t[2])]};
        std::sort(p.begin(), p.end(), less);
        out.push_back(p);
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
        return std::lexicographical_compare(&a[0].x, &a[0].x + 9, &b[0].x, &b[0].x + 9);
    });
    return out;
}

} // namespace

TEST(CampaignSubMesh, KeepsCellsAndTheirQuadSplits) {
    Mesh m = families::generate(
        "spheres", {{"count", "1"}, {"longitudes", "4"}, {"latitudes", "3"}, {"layers", "1"}}, 5);
    std::vector<int32_t> keep = {3, 7, 8, 15};
    Mesh s = sub_mesh(m, keep);
    s.validate();
    ASSERT_EQ(s.num_cells(), keep.size());
    for (std::size_t k = 0; k < keep.size(); ++k) {
        EXPECT_EQ(s.cell_types[k], m.cell_types[static_cast<std::size_t>(keep[k])]);
        auto a = s.cell(k), b = m.cell(static_cast<std::size_t>(keep[k]));
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t v = 0; v < a.size(); ++v) {
            EXPECT_EQ(s.points[static_cast<std::size_t>(a[v])],
                      m.points[static_cast<std::size_t>(b[v])]);
            EXPECT_EQ(s.point_scalars[static_cast<std::size_t>(a[v])],
                      m.point_scalars[static_cast<std::size_t>(b[v])]);
            for (std::size_t w = 0; w < a.size(); ++w)
                EXPECT_EQ(a[v] < a[w], b[v] < b[w]); // id order kept
        }
        Mesh one = sub_mesh(m, {keep[k]});
        EXPECT_EQ(cell_geometry(s, k), cell_geometry(one, 0)); // the same triangulated solid
    }
}

TEST(CampaignShrink, AnMpvoFailureShrinksToAFewCellsThatStillFail) {
    auto mpvo = make_sorter_source("mpvo");
    MpvoFailure f = mpvo_failure(*mpvo);
    ASSERT_TRUE(f.check.failed());
    ASSERT_EQ(f.check.kind, FailureKind::violations);
    ShrinkResult s = shrink_case(f.mesh, f.view, {}, f.check, {}, *mpvo);
    EXPECT_GT(s.tests, 0);
    EXPECT_EQ(s.check.kind, FailureKind::violations);
    EXPECT_LE(s.mesh.num_cells(), 6u) << "from " << f.mesh.num_cells();
    EXPECT_LE(s.view.width * s.view.height, f.view.width * f.view.height);
    CaseCheck again = run_check(s.mesh, s.view, {}, *mpvo);
    EXPECT_EQ(again.kind, FailureKind::violations);
    // sxmpvo gets the reproducer right.
    EXPECT_FALSE(run_check(s.mesh, s.view, {}, *make_sorter_source("sxmpvo")).failed());
}

TEST(CampaignShrink, BudgetIsKept) {
    auto mpvo = make_sorter_source("mpvo");
    MpvoFailure f = mpvo_failure(*mpvo);
    ASSERT_TRUE(f.check.failed());
    ShrinkOptions so;
    so.max_tests = 3;
    ShrinkResult s = shrink_case(f.mesh, f.view, {}, f.check, {}, *mpvo, so);
    EXPECT_EQ(s.tests, 3);
    EXPECT_TRUE(s.budget_hit);
    EXPECT_EQ(s.check.kind, FailureKind::violations);
}

TEST(CampaignShrink, RoundedViews) {
    View v;
    v.eye = {1.23456, -9.87654, 0.000123456}, v.target = {0.5, 0.25, 3.14159}, v.up = {0, 0, 1};
    v.fovy_deg = 33.3333;
    View r = rounded_view(v, 2);
    EXPECT_EQ(r.eye, (Vec3{1.2, -9.9, 0.00012}));
    EXPECT_EQ(r.target, (Vec3{0.5, 0.25, 3.1}));
    EXPECT_EQ(r.fovy_deg, 33);
    Camera cam(r); // still valid
}

TEST(CampaignRepro, FolderReadsBackAndReplays) {
    auto mpvo = make_sorter_source("mpvo");
    MpvoFailure f = mpvo_failure(*mpvo);
    ASSERT_TRUE(f.check.failed());
    ReproInfo info;
    info.index = 12, info.campaign_seed = 5, info.family = "slabs", info.params = {{"nx", "3"}};
    info.family_seed = 3, info.view_name = "perspective", info.sorter = "mpvo",
    info.verify_option = "--sorter mpvo";
    info.kind = f.check.kind, info.message = f.check.message, info.cells_before = info.cells = 36;
    const std::string dir = test::scratch_dir() + "/case-12";
    write_repro(dir, info, f.mesh, f.view, f.check.order);
    for (const char* file : {"mesh.vtk", "view.json", "order.txt", "case.json", "README.txt",
                             "regression_test.cpp.txt"})
        EXPECT_TRUE(file_exists(dir + "/" + file)) << file;
    Repro r = read_repro(dir);
    EXPECT_EQ(r.mesh.points, f.mesh.points);
    EXPECT_EQ(r.mesh.connectivity, f.mesh.connectivity);
    EXPECT_EQ(r.view.eye, f.view.eye);
    EXPECT_EQ(r.info.kind, FailureKind::violations);
    EXPECT_EQ(r.info.params, info.params);
    EXPECT_EQ(run_check(r.mesh, r.view, {r.info.images, r.info.claim}, *mpvo).kind,
              FailureKind::violations);
    std::string readme = read_text(dir + "/README.txt");
    EXPECT_NE(readme.find("visorder fuzz --replay " + dir), std::string::npos) << readme;
    EXPECT_NE(readme.find("visorder verify mesh.vtk --view view.json --sorter mpvo"),
              std::string::npos);
    EXPECT_NE(readme.find("visorder gen slabs --seed 3 --nx 3"), std::string::npos);
    std::string test = read_text(dir + "/regression_test.cpp.txt");
    EXPECT_NE(test.find("TEST(FuzzRegression, Case12)"), std::string::npos);
    EXPECT_NE(test.find("vo::CellType::tetra"), std::string::npos);
    EXPECT_NE(test.find("0x1."), std::string::npos); // exact hexadecimal literals
    std::remove((dir + "/case.json").c_str());
    EXPECT_THROW(read_repro(dir), InputError);
}

#endif
