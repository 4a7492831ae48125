// Campaign cases: deterministic from (config, index), within the budget, every family and view
// kind drawn; exact lattice views; the campaign definition's JSON and option parsing.
#ifdef VISORDER_WITH_CAMPAIGN
#include "campaign/case_gen.h"
#include "campaign/config.h"
#include "campaign_test_util.h"
#include "core/error.h"
#include "families/registry.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>

using namespace vo;
using namespace vo::campaign;

namespace {

bool same_view(const View& a, const View& b) {
    return a.width == b.width && a.height == b.height && a.eye == b.eye && a.target == b.target &&
           a.up == b.up && a.projection == b.projection && a.fovy_deg == b.fovy_deg &&
           a.ortho_height == b.ortho_height;
}

} // namespace

TEST(CampaignGen, CasesAreAPureFunctionOfSeedAndIndex) {
    CampaignConfig c = test::tiny_config();
    for (int64_t k = 0; k < 12; ++k) {
        GeneratedCase a = generate_case(c, k), b = generate_case(c, k);
        EXPECT_EQ(a.spec.family, b.spec.family);
        EXPECT_EQ(a.spec.params, b.spec.params);
        EXPECT_EQ(a.spec.family_seed, b.spec.family_seed);
        EXPECT_EQ(a.mesh.points, b.mesh.points) << k;
        EXPECT_EQ(a.mesh.connectivity, b.mesh.connectivity) << k;
        EXPECT_TRUE(same_view(a.view, b.view)) << k;
        EXPECT_EQ(a.view_name, b.view_name);
    }
    // Another seed gives other cases.
    CampaignConfig d = test::tiny_config(8);
    int differ = 0;
    for (int64_t k = 0; k < 6; ++k)
        differ += generate_case(c, k).mesh.points != generate_case(d, k).mesh.points;
    EXPECT_GE(differ, 4);
}

TEST(CampaignGen, CoversEveryFamilyAndViewKindWithinTheBudget) {
    CampaignConfig c = test::tiny_config();
    std::set<std::string> families, views;
    std::set<int> sides;
    for (int64_t k = 0; k < 80; ++k) {
        GeneratedCase g = generate_case(c, k);
        ASSERT_TRUE(g.skip.empty()) << k << ": " << g.skip;
        EXPECT_LE(static_cast<int64_t>(g.mesh.num_cells()), c.max_cells) << k;
        EXPECT_GE(g.spec.cell_budget, c.min_cells);
        g.mesh.validate();
        Camera cam(g.view); // a valid view
        families.insert(g.spec.family);
        views.insert(g.view_name.substr(0, g.view_name.find(':')));
        if (g.spec.view.kind != ViewKind::lattice && g.special < 0) sides.insert(g.view.width);
    }
    EXPECT_EQ(families.size(), families::registry().size());
    for (const char* v : {"perspective", "orthographic", "inside", "box-point", "lattice"})
        EXPECT_TRUE(views.count(v)) << v;
    EXPECT_EQ(sides, (std::set<int>{12, 16, 24}));
}

TEST(CampaignGen, RestrictedFamiliesAndViewKinds) {
    CampaignConfig c = test::tiny_config();
    c.families = {"sticks"};
    c.view_kinds = {ViewKind::special};
    for (int64_t k = 0; k < 5; ++k) {
        GeneratedCase g = generate_case(c, k);
        EXPECT_EQ(g.spec.family, "sticks");
        EXPECT_GE(g.special, 0); // sticks offers special views along its cycle's axis
        EXPECT_EQ(g.view_name.rfind("special:", 0), 0u) << g.view_name;
    }
}

// Every pixel ray of a lattice view runs along -z or +z exactly, from an origin whose x and y
// are (k + phase) p for integers k, p a power of two.
TEST(CampaignGen, LatticeViewsAreExact) {
    Bounds3 box;
    box.extend({-2.3, 0.7, -1}), box.extend({3.1, 2.9, 4.5});
    for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1})
            for (double phase : {0.0, 0.5}) {
                View v = lattice_view(box, axis, sign, 24, phase);
                EXPECT_EQ(v.width, 16);
                Camera cam(v);
                Vec3 f{};
                f[axis] = sign;
                EXPECT_EQ(cam.forward(), f);
                const double p = v.ortho_height / v.height;
                int e = 0;
                EXPECT_EQ(std::frexp(p, &e), 0.5) << "a power of two";
                for (int j = 0; j < v.height; j += 5)
                    for (int i = 0; i < v.width; i += 3) {
                        Ray r = cam.pixel_ray(i, j);
                        EXPECT_EQ(r.dir, f);
                        for (int b : {(axis + 1) % 3, (axis + 2) % 3}) {
                            double k = r.origin[b] / p - phase;
                            EXPECT_EQ(k, std::round(k)) << axis << " " << sign << " " << phase;
                        }
                    }
                // The box is inside the image.
                Vec2 lo = cam.project(box.lo), hi = cam.project(box.hi);
                for (double x : {lo.x, hi.x, lo.y, hi.y}) {
                    EXPECT_GE(x, 0);
                    EXPECT_LE(x, v.width);
                }
            }
}

TEST(CampaignConfig, JsonRoundTripAndSameCases) {
    CampaignConfig c = test::tiny_config(123456789012345ull);
    c.families = {"slabs", "sticks"};
    c.view_kinds = {ViewKind::lattice, ViewKind::inside};
    c.images = true, c.shard = 1, c.shards = 3;
    JsonWriter w;
    write_config(w, c);
    CampaignConfig d = config_from_json(Json::parse(w.str(), "t"), "t");
    EXPECT_EQ(d.seed, c.seed);
    EXPECT_EQ(d.families, c.families);
    EXPECT_EQ(d.sizes, c.sizes);
    EXPECT_EQ(d.view_kind_list(), c.view_kind_list());
    EXPECT_TRUE(d.same_cases(c));
    EXPECT_EQ(d.shard, 1);
    d.shard = 0;
    EXPECT_TRUE(d.same_cases(c)); // shards of one campaign
    d.seed = 1;
    EXPECT_FALSE(d.same_cases(c));
    EXPECT_THROW(config_from_json(Json::parse("{\"seed\": 3}", "t"), "t"), InputError);
}

TEST(CampaignConfig, BadOptionsAreUsageErrors) {
    int k = 0, n = 0;
    parse_shard("2/5", "s", k, n);
    EXPECT_EQ(k, 2);
    EXPECT_EQ(n, 5);
    for (const char* bad : {"5/5", "-1/2", "1", "a/b", "1/0", "1/2x"})
        EXPECT_THROW(parse_shard(bad, "s", k, n), UsageError) << bad;
    EXPECT_EQ(parse_sizes("16,32", "z"), (std::vector<int>{16, 32}));
    for (const char* bad : {"", "16,,32", "0", "5000", "x"})
        EXPECT_THROW(parse_sizes(bad, "z"), UsageError) << bad;
    EXPECT_THROW(parse_view_kind("sideways"), UsageError);
    CampaignConfig c;
    c.families = {"no-such-family"};
    EXPECT_THROW(c.validate(), UsageError);
    c = CampaignConfig{};
    c.sorter = "bogus";
    EXPECT_THROW(c.validate(), UsageError);
    c = CampaignConfig{};
    c.min_cells = 50, c.max_cells = 10;
    EXPECT_THROW(c.validate(), UsageError);
}

TEST(CampaignConfig, ShardsPartitionTheIndices) {
    CampaignConfig c;
    c.shards = 3;
    for (int64_t k = 0; k < 30; ++k) {
        int owners = 0;
        for (c.shard = 0; c.shard < 3; ++c.shard) owners += c.in_shard(k);
        EXPECT_EQ(owners, 1);
    }
}

#endif
