// The `stiff` family: the dihedral angles, scales, offsets, ulp gaps and pixel coverage it claims.
#include "core/error.h"
#include "exact_insphere.h"
#include "families/registry.h"
#include "families/stiff.h"
#include "family_cases.h"
#include "predicates/predicates.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>

using namespace vo;
using namespace vo::families;

namespace {

std::vector<double> cell_angles(const Mesh& m, std::size_t c) {
    auto v = m.cell(c);
    return test::dihedral_angles_deg(m.points[v[0]], m.points[v[1]], m.points[v[2]],
                                     m.points[v[3]]);
}

StiffParams shape(StiffParams::Shape s, uint64_t seed) {
    StiffParams p;
    p.shape = s, p.seed = seed;
    return p;
}

} // namespace

TEST(Stiff, SliverDihedralAnglesAreAsRequested) {
    for (double angle : {1e-4, 1e-3, 0.1, 10.0}) {
        StiffParams p = shape(StiffParams::Shape::sliver, 3);
        p.angle = angle;
        StiffLayout l;
        Mesh m = make_stiff(p, default_limits(), &l);
        ASSERT_EQ(l.part_first_cell.size(), static_cast<std::size_t>(p.count) + 1);
        EXPECT_NEAR(sliver_angle_deg(sliver_height(angle)), angle, 3e-4 * angle);
        for (int k = 0; k < p.count; ++k) {
            // The first cell of each bipyramid is the sliver: four angles equal to `angle`,
            // two close to 180 degrees.
            std::vector<double> a = cell_angles(m, static_cast<std::size_t>(l.part_first_cell[k]));
            std::sort(a.begin(), a.end());
            for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], angle, 3e-4 * angle) << angle;
            EXPECT_GT(a[4], 180 - 2.01 * angle);
            // Every other angle of the bipyramid is larger.
            for (int64_t c = l.part_first_cell[k] + 1; c < l.part_first_cell[k + 1]; ++c)
                for (double b : cell_angles(m, static_cast<std::size_t>(c))) EXPECT_GT(b, angle);
        }
    }
}

TEST(Stiff, ScaleAndOffsetAreExact) {
    StiffParams unit = shape(StiffParams::Shape::sliver, 4);
    unit.angle = 1e-4;
    Mesh base = make_stiff(unit);
    for (auto [scale, o] : {std::pair{1e8, Vec3{1e6, -1e6, 1e6}}, std::pair{1e-8, Vec3{}},
                            std::pair{1e-8, Vec3{0x1.0p-10, 0, -0x1.0p-12}}}) {
        StiffParams p = unit;
        p.scale = scale, p.ox = o.x, p.oy = o.y, p.oz = o.z;
        Mesh m = make_stiff(p);
        const double s = scale > 1 ? 0x1.0p27 : 0x1.0p-27; // the nearest powers of two
        ASSERT_EQ(m.points.size(), base.points.size());
        for (std::size_t i = 0; i < m.points.size(); ++i)
            ASSERT_EQ(m.points[i], base.points[i] * s + o) << i;
        std::vector<double> a = cell_angles(m, 0), b = cell_angles(base, 0);
        for (int i = 0; i < 6; ++i) EXPECT_NEAR(a[i], b[i], 1e-9 * b[i] + 1e-12);
        test::check_family_topology(m);
    }
}

TEST(Stiff, RefusesScaleAndOffsetThatWouldRound) {
    try {
        generate("stiff", {{"angle", "1e-4"}, {"scale", "1e-8"}, {"ox", "1e6"}}, 1);
        FAIL() << "accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("would round"), std::string::npos) << e.what();
    }
    EXPECT_THROW(generate("stiff", {{"angle", "1e-5"}}, 1), UsageError);
    EXPECT_THROW(generate("stiff", {{"shape", "cube"}}, 1), UsageError);
}

TEST(Stiff, GridHasThinAndWideLayersOnEveryAxis) {
    for (double thin : {1e-12, 1e-6, 0.25}) {
        StiffParams p = shape(StiffParams::Shape::grid, 5);
        p.thin = thin, p.n = 4;
        Mesh m = make_stiff(p);
        const double t = std::ldexp(1.0, static_cast<int>(std::lround(std::log2(thin))));
        for (int axis = 0; axis < 3; ++axis) {
            std::set<double> c;
            for (const Vec3& q : m.points) c.insert(q[axis]);
            ASSERT_EQ(c.size(), 5u);
            std::set<double> sides;
            for (auto it = std::next(c.begin()); it != c.end(); ++it)
                sides.insert(*it - *std::prev(it));
            EXPECT_EQ(sides, (std::set<double>{t, 1.0})) << thin << " axis " << axis;
        }
        test::check_family_topology(m);
    }
}

TEST(Stiff, CoplanarFacesAreUlpsApart) {
    for (int ulps : {0, 1, 7}) {
        StiffParams p = shape(StiffParams::Shape::coplanar, 6);
        p.ulps = ulps, p.count = 3;
        StiffLayout l;
        Mesh m = make_stiff(p, default_limits(), &l);
        ASSERT_EQ(l.shears.size(), 3u);
        for (int k = 0; k < p.count; ++k) {
            const double s = l.shears[k];
            double top_a = -1, bottom_b = 3; // of z - s x, which undoes the shear exactly
            for (int block = 0; block < 2; ++block)
                for (int64_t c = l.part_first_cell[2 * k + block];
                     c < l.part_first_cell[2 * k + block + 1]; ++c)
                    for (int32_t id : m.cell(static_cast<std::size_t>(c))) {
                        const Vec3& q = m.points[id];
                        double z = q.z - s * q.x;
                        if (block == 0)
                            top_a = std::max(top_a, z);
                        else
                            bottom_b = std::min(bottom_b, z);
                    }
            EXPECT_EQ(top_a, 1.0);
            EXPECT_EQ(bottom_b, 1.0 + ulps * 0x1.0p-52);
            EXPECT_EQ(bottom_b - top_a, ulps * 0x1.0p-52);
        }
        TopologyReport r = test::check_family_topology(m);
        EXPECT_EQ(r.components, 2 * p.count);
    }
}

TEST(Stiff, CoplanarBlocksLieExactlyOnEitherSideOfTheTopPlane) {
    StiffParams p = shape(StiffParams::Shape::coplanar, 8);
    p.count = 2, p.ulps = 1;
    StiffLayout l;
    Mesh m = make_stiff(p, default_limits(), &l);
    ExactContext ctx;
    for (int k = 0; k < p.count; ++k) {
        const double s = l.shears[k], y0 = 2.0 * k;
        // Three points of the lower block's top plane z = 1 + s x (its corners).
        Vec3 a{0, y0, 1}, b{1, y0, 1 + s}, c{0, y0 + 1, 1};
        Sign up = orient3d(a, b, c, a + Vec3{0, 0, 1}, ctx);
        for (int block = 0; block < 2; ++block)
            for (int64_t cell = l.part_first_cell[2 * k + block];
                 cell < l.part_first_cell[2 * k + block + 1]; ++cell)
                for (int32_t id : m.cell(static_cast<std::size_t>(cell))) {
                    Sign side = orient3d(a, b, c, m.points[id], ctx);
                    if (block == 0) {
                        EXPECT_NE(side, up); // on the plane or below
                    } else {
                        EXPECT_EQ(side, up); // strictly above, by one ulp at least
                    }
                }
    }
}

TEST(Stiff, TinyCellsCoverNoPixelCentre) {
    for (double scale : {1.0, 1e-8}) {
        StiffParams p = shape(StiffParams::Shape::tiny, 9);
        p.count = 12, p.scale = scale;
        Mesh m = make_stiff(p);
        View v = stiff_tiny_view(p);
        Camera cam(v);
        const double px = v.ortho_height / v.height;
        EXPECT_EQ(px, 0.0625 * (scale == 1 ? 1 : 0x1.0p-27));
        int64_t in_block = 0;
        for (int j = 0; j < cam.height(); ++j)
            for (int i = 0; i < cam.width(); ++i) {
                Ray r = cam.pixel_ray(i, j);
                ASSERT_EQ(r.dir, (Vec3{0, 0, -1}));
                double kx = r.origin.x / px - 0.5, ky = r.origin.y / px - 0.5;
                ASSERT_EQ(kx, std::floor(kx)); // pixel centres at (k + 1/2) pixel
                ASSERT_EQ(ky, std::floor(ky));
                for (int c = 0; c < p.count; ++c) {
                    Bounds3 b;
                    for (int32_t id : m.cell(static_cast<std::size_t>(c))) b.extend(m.points[id]);
                    EXPECT_FALSE(r.origin.x >= b.lo.x && r.origin.x <= b.hi.x &&
                                 r.origin.y >= b.lo.y && r.origin.y <= b.hi.y)
                        << "cell " << c << " pixel " << i << " " << j;
                }
                in_block += r.origin.x < 0 && r.origin.x > -10 * px && r.origin.y > 0 &&
                            r.origin.y < 8 * px;
            }
        EXPECT_GT(in_block, 30); // the ordinary block does cover pixel centres
        GroundTruth t =
            generate_case(
                "stiff", {{"shape", "tiny"}, {"count", "12"}, {"scale", scale == 1 ? "1" : "1e-8"}},
                9)
                .truth;
        ASSERT_EQ(t.notable_views.size(), 1u);
        EXPECT_EQ(view_to_json(t.notable_views[0].view), view_to_json(v));
    }
}
