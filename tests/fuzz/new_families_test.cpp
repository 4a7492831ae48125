// The fuzzer's families (carved, disconnected, pixelgaps, cyclic, stiff, nonconvex): registry
// entries, validity for Topology at several seeds, determinism, pinned fingerprints, truths.
#include "core/error.h"
#include "families/registry.h"
#include "family_cases.h"
#include "mesh_checks.h"

#include <algorithm>
#include <gtest/gtest.h>

using namespace vo;
using namespace vo::families;

namespace {

const std::vector<std::string> kNewFamilies = {"carved", "disconnected", "pixelgaps", "cyclic",
                                               "stiff"};

bool has_family(const std::string& name) {
    return find_family(name) != nullptr;
}

} // namespace

TEST(NewFamilies, AreRegisteredWithDocumentedParameters) {
    for (const std::string& name : kNewFamilies) EXPECT_TRUE(has_family(name)) << name;
#if defined(VISORDER_HAVE_TETGEN) && defined(VISORDER_HAVE_OPENMESH)
    EXPECT_TRUE(has_family("nonconvex"));
#else
    EXPECT_FALSE(has_family("nonconvex"));
#endif
    for (const FamilyInfo& f : registry()) {
        if (std::find(kNewFamilies.begin(), kNewFamilies.end(), f.name) == kNewFamilies.end() &&
            f.name != "nonconvex")
            continue;
        EXPECT_TRUE(f.truth != nullptr) << f.name;
        std::string help = family_help(f);
        EXPECT_NE(help.find("Ground truth: " + f.truth_doc), std::string::npos) << help;
        for (const ParamSpec& s : f.params) EXPECT_FALSE(s.doc.empty()) << f.name << s.name;
    }
    std::string overview = families_overview();
    EXPECT_NE(overview.find("  disconnected  many components"), std::string::npos) << overview;
}

TEST(NewFamilies, EmbeddedCycleVariantOnlyWithTetgen) {
    const FamilyInfo* f = find_family("cyclic");
    ASSERT_TRUE(f);
    const ParamSpec& variant = f->params[0];
    ASSERT_EQ(variant.name, "variant");
#ifdef VISORDER_HAVE_TETGEN
    EXPECT_EQ(variant.choices, (std::vector<std::string>{"ring", "embedded"}));
    EXPECT_THROW(generate("cyclic", {{"variant", "embedded"}, {"cell", "hex"}}, 1), UsageError);
#else
    EXPECT_EQ(variant.choices, (std::vector<std::string>{"ring"}));
    EXPECT_THROW(generate("cyclic", {{"variant", "embedded"}}, 1), UsageError);
#endif
}

class SmallCases : public ::testing::TestWithParam<test::FamilyCase> {};

TEST_P(SmallCases, ValidForTopologyAtSeveralSeeds) {
    const test::FamilyCase& c = GetParam();
    for (uint64_t seed : {1, 2, 3}) {
        SCOPED_TRACE(c.label() + " seed " + std::to_string(seed));
        Mesh m = generate(c.family, c.params, seed);
        ASSERT_GT(m.num_cells(), 0u);
        test::check_family_topology(m);
        if (m.num_cells() <= 3000) {
            EXPECT_EQ(test::centroid_overlaps(m), 0);
        }
        auto [lo, hi] = std::minmax_element(m.point_scalars.begin(), m.point_scalars.end());
        EXPECT_GE(*lo, 0.0);
        EXPECT_LE(*hi, 1.0);
        EXPECT_LT(*lo, *hi);
        EXPECT_EQ(m.source, "gen " + c.family + " --seed " + std::to_string(seed));
    }
}

TEST_P(SmallCases, SameSeedSameArraysOtherSeedOtherMesh) {
    const test::FamilyCase& c = GetParam();
    Mesh a = generate(c.family, c.params, 21), b = generate(c.family, c.params, 21);
    EXPECT_TRUE(test::same_arrays(a, b));
    Mesh d = generate(c.family, c.params, 22);
    EXPECT_FALSE(test::same_arrays(a, d));
}

TEST_P(SmallCases, GroundTruthIsConsistent) {
    const test::FamilyCase& c = GetParam();
    GeneratedCase g = generate_case(c.family, c.params, 4);
    EXPECT_TRUE(test::same_arrays(g.mesh, generate(c.family, c.params, 4)));
    const GroundTruth& t = g.truth;
    if (t.kind == Acyclicity::cyclic) {
        EXPECT_FALSE(t.cyclic_views.empty());
    } else {
        EXPECT_TRUE(t.cyclic_views.empty());
    }
    if (t.kind != Acyclicity::unknown) {
        EXPECT_FALSE(t.reason.empty());
    }
    for (const auto* list : {&t.cyclic_views, &t.acyclic_views, &t.notable_views})
        for (const NamedView& v : *list) {
            EXPECT_FALSE(v.name.empty());
            EXPECT_FALSE(v.guarantee.empty());
            EXPECT_NO_THROW(Camera(v.view, v.name));
        }
}

std::string case_name(const ::testing::TestParamInfo<test::FamilyCase>& p) {
    return std::to_string(p.index) + "_" + p.param.family;
}
INSTANTIATE_TEST_SUITE_P(Families, SmallCases, ::testing::ValuesIn(test::small_family_cases()),
                         case_name);

TEST(NewFamilies, TruthKinds) {
    auto kind = [](const std::string& f, const std::map<std::string, std::string>& p) {
        return generate_case(f, p, 1).truth.kind;
    };
    EXPECT_EQ(kind("carved", {}), Acyclicity::acyclic);
    EXPECT_EQ(kind("pixelgaps", {}), Acyclicity::acyclic);
    EXPECT_EQ(kind("disconnected", {{"spheres", "0"}}), Acyclicity::acyclic);
    EXPECT_EQ(kind("disconnected", {{"spheres", "1"}}), Acyclicity::unknown);
    EXPECT_EQ(kind("cyclic", {}), Acyclicity::cyclic);
    EXPECT_EQ(kind("sticks", {}), Acyclicity::cyclic);
    EXPECT_EQ(kind("slabs", {{"nx", "2"}, {"ny", "2"}, {"nz", "4"}}), Acyclicity::unknown);
    for (const char* shape : {"grid", "sliver", "coplanar", "tiny"})
        EXPECT_EQ(kind("stiff", {{"shape", shape}}), Acyclicity::acyclic) << shape;
#if defined(VISORDER_HAVE_TETGEN) && defined(VISORDER_HAVE_OPENMESH)
    EXPECT_EQ(kind("nonconvex", {{"resolution", "4"}}), Acyclicity::acyclic);
    EXPECT_EQ(kind("nonconvex", {{"resolution", "4"}, {"mesher", "plc"}}), Acyclicity::unknown);
#endif
}

TEST(NewFamilies, EveryNewFamilyWithDefaultsAtSeveralSeeds) {
    std::vector<std::string> names = kNewFamilies;
    if (has_family("nonconvex")) names.push_back("nonconvex");
    for (const std::string& name : names)
        for (uint64_t seed : {7, 8}) {
            SCOPED_TRACE(name + " seed " + std::to_string(seed));
            test::check_family_topology(generate(name, {}, seed));
        }
}

TEST(NewFamilies, SizeBeyondLimitsIsResourceError) {
    Limits small;
    small.max_cells = 100;
    EXPECT_THROW(generate("carved", {}, 0, small), ResourceError);
    EXPECT_THROW(generate("pixelgaps", {}, 0, small), ResourceError);
    EXPECT_THROW(generate("disconnected", {}, 0, small), ResourceError);
    EXPECT_THROW(generate("stiff", {{"shape", "grid"}, {"n", "8"}}, 0, small), ResourceError);
}

// Pins the exact arrays of the lib/-only families (IEEE-exact constructions, portable RNG and
// sine): a change here means every stored seed now names a different mesh. TetGen-built
// meshes depend on TetGen's version and are checked for determinism only.
TEST(NewFamilies, FingerprintsArePinned) {
    const std::vector<std::pair<test::FamilyCase, uint64_t>> expected = {
        {{"carved", {{"nx", "4"}, {"ny", "3"}, {"nz", "3"}}}, 0x9a54ad187e63e22eull},
        {{"disconnected", {{"slots", "2"}, {"spheres", "1"}}}, 0x19ac6b7e195990feull},
        {{"pixelgaps", {{"nx", "3"}, {"ny", "2"}, {"slabs", "3"}}}, 0xe7d1772a5712b44aull},
        {{"cyclic", {{"count", "7"}, {"cell", "hex"}}}, 0x5e4ab40621c7eea5ull},
        {{"stiff", {{"shape", "grid"}, {"n", "3"}}}, 0xab4cfedd68e3d1f9ull},
        {{"stiff", {{"shape", "sliver"}, {"angle", "1e-4"}}},
         0x53290af0b9948a5dull}, // placement fixed
        {{"stiff", {{"shape", "coplanar"}, {"count", "2"}}}, 0x460afe3acf7a30b6ull},
        {{"stiff", {{"shape", "tiny"}, {"count", "9"}}}, 0x753fa5e078b47787ull},
    };
    for (const auto& [c, value] : expected) {
        uint64_t got = test::mesh_fingerprint(generate(c.family, c.params, 5));
        EXPECT_EQ(got, value) << c.label() << " 0x" << std::hex << got;
    }
}
